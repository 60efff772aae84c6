#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// Boundary vertices where the boundary turns by more than `angle_deg` (the angle between the
/// incoming and the outgoing boundary edge): the corners of an outline, which skew fairing and the
/// surface band pin. Loops of fewer than three vertices have none. In loop order, loop by loop.
std::vector<int> boundary_corners(const Mesh& mesh, const Topology& topology, double angle_deg);

}  // namespace tessella::internal
