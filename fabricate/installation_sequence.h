#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

/// Installation order of the panels (DESIGN.md §5).
struct InstallationSequence {
  std::vector<int> zone;      ///< #F, breadth-first layer from the support (0 = on the support)
  std::vector<int> sequence;  ///< #F, 1-based installation order over all faces
  std::vector<int> order;     ///< #F, the faces in installation order (order[sequence − 1] = face)
};

/// Breadth-first layers over face adjacency (faces sharing an edge). The support is the boundary
/// loop with the lowest mean z (ties: the earlier loop); layer 0 holds every face with a corner on
/// it. A closed component starts from its lowest face (least centroid z, ties by index). Within a
/// layer faces go by index. Components not reached are sequenced afterwards, each from its own
/// support, their zones restarting at 0. Deterministic. Precondition: topology built from mesh.
InstallationSequence installation_sequence(const Mesh& mesh, const Topology& topology);

}  // namespace tessella
