#pragma once
// The four corners each interior edge's skew residual reads, resolved once from the topology.
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// Edge (u,v) with apex p of face edge_faces(e,0) and apex q of face edge_faces(e,1); p = q = −1 on
/// a boundary edge.
struct SkewEdgeCorners {
  int u = -1, v = -1, p = -1, q = -1;
};

/// One entry per edge of topology, in edge order.
std::vector<SkewEdgeCorners> skew_edge_corners(const Mesh& mesh, const Topology& topology);

/// Mean length of the mesh's edges (model units); 0 for a mesh without edges.
double mean_edge_length(const Mesh& mesh, const Topology& topology);

}  // namespace tessella::internal
