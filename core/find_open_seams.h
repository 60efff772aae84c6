#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

struct OpenSeams {
  std::vector<int> edges;  ///< boundary edges (topology edge indices) that lie along another one
  double widest_gap = 0.0; ///< model units: the largest end-to-edge distance among them
  int edge_count() const { return static_cast<int>(edges.size()); }
};

/// Open seams (cracks): boundary edges lying along another boundary edge, so that the surface is
/// meant to continue across them but does not. A boundary edge e = (a, b) is on a seam when some
/// boundary edge sharing no vertex with it has both a and b within `gap` (model units; at most
/// half of e's length, so that the opposite sides of a thin strip do not count) — two coincident
/// copies of an edge (a soup that was not welded) as well as a T-junction or a sliver of a gap.
/// The joints such a seam should carry are not joints of the mesh, and no check sees them.
OpenSeams find_open_seams(const Mesh& mesh, const Topology& topology, double gap);

}  // namespace tessella
