#include "fabricate/build_nodes_and_members.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fabricate/group_member_lengths.h"
#include "fabricate/numbered_id.h"

namespace tessella {

NodesAndMembers build_nodes_and_members(const Mesh& surface, const Topology& topology,
                                        const std::vector<Panel>& panels, double member_tolerance) {
  NodesAndMembers result;
  const int vertex_count = static_cast<int>(surface.V.rows());
  const int edge_count = topology.edge_count();

  result.nodes.resize(vertex_count);
  for (int v = 0; v < vertex_count; ++v) {
    Node& node = result.nodes[v];
    node.index = v;
    node.position = surface.V.row(v).transpose();
    node.valence = topology.valence(v);
    node.is_boundary = topology.is_boundary_vertex(v);
    // One allocation each: a vertex has `valence` edges and at most as many faces.
    node.panels.reserve(node.valence);
    node.members.reserve(node.valence);
  }
  for (int f = 0; f < static_cast<int>(surface.F.rows()); ++f)
    for (int k = 0; k < 3; ++k) result.nodes[surface.F(f, k)].panels.push_back(f);

  std::vector<double> lengths(edge_count);
  result.members.resize(edge_count);
  for (int e = 0; e < edge_count; ++e) {
    Member& member = result.members[e];
    member.id = numbered_id("M", e + 1, 5, edge_count);
    member.node_u = topology.edges(e, 0);
    member.node_v = topology.edges(e, 1);
    member.length = (surface.V.row(member.node_u) - surface.V.row(member.node_v)).norm();
    member.is_boundary = topology.is_boundary_edge(e);
    if (!member.is_boundary) {
      const double c = panels[topology.edge_faces(e, 0)].normal.dot(panels[topology.edge_faces(e, 1)].normal);
      member.dihedral_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    }
    lengths[e] = member.length;
    result.nodes[member.node_u].members.push_back(e);
    result.nodes[member.node_v].members.push_back(e);
  }

  const std::vector<int> group = group_member_lengths(lengths, member_tolerance);
  const int group_count = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  for (int e = 0; e < edge_count; ++e)
    result.members[e].member_type = numbered_id("L", group[e] + 1, 2, group_count);
  return result;
}

}  // namespace tessella
