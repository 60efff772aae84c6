#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "fabricate/package.h"

namespace tessella {

struct NodesAndMembers {
  std::vector<Node> nodes;      ///< one per surface vertex, in vertex order
  std::vector<Member> members;  ///< one per surface edge, in topology edge order, IDs M00001 …
};

/// Nodes (surface vertices: position, valence, boundary flag, the panels and members around) and
/// members (surface edges: node-to-node length, boundary flag, dihedral angle in degrees between
/// the two placed panels' normals, 0 on the boundary). Member types L01 … by ascending length group
/// the lengths with group_member_lengths at `member_tolerance` (model units).
/// Preconditions: topology built from surface; panels[f] is face f with its normal set.
NodesAndMembers build_nodes_and_members(const Mesh& surface, const Topology& topology,
                                        const std::vector<Panel>& panels, double member_tolerance);

}  // namespace tessella
