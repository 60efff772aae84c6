#include "formats/internal/package_preconditions.h"

#include <string>
#include <vector>

#include "core/errors.h"

namespace tessella::internal {
namespace {

bool in_range(long index, size_t size) { return index >= 0 && index < static_cast<long>(size); }

[[noreturn]] void out_of_range(std::string_view writer, const std::string& record, const char* what) {
  throw InvalidInput(std::string(writer) + ": " + record + " has " + what + " out of range");
}

void check_panel_references(const Package& package, std::string_view writer) {
  for (const Panel& panel : package.panels) {
    if (!in_range(panel.type, package.types.size()))
      out_of_range(writer, "panel " + panel.id, ("type index " + std::to_string(panel.type)).c_str());
    for (int n : panel.neighbours)
      if (!in_range(n, package.panels.size())) out_of_range(writer, "panel " + panel.id, "a neighbour");
  }
}

void check_joint_references(const Package& package, std::string_view writer) {
  const size_t vertices = static_cast<size_t>(package.panelization.surface.V.rows());
  for (const Joint& joint : package.joints) {
    if (!in_range(joint.panel_a, package.panels.size()) || !in_range(joint.panel_b, package.panels.size()))
      out_of_range(writer, "joint " + joint.id, "a panel");
    if (!in_range(joint.node_u, vertices) || !in_range(joint.node_v, vertices))
      out_of_range(writer, "joint " + joint.id, "a node");
  }
}

void check_node_references(const Package& package, std::string_view writer) {
  for (const Member& member : package.members)
    if (!in_range(member.node_u, package.nodes.size()) || !in_range(member.node_v, package.nodes.size()))
      out_of_range(writer, "member " + member.id, "a node");
  for (const Node& node : package.nodes) {
    const std::string name = "node " + std::to_string(node.index);
    for (int p : node.panels)
      if (!in_range(p, package.panels.size())) out_of_range(writer, name, "a panel");
    for (int m : node.members)
      if (!in_range(m, package.members.size())) out_of_range(writer, name, "a member");
  }
}

}  // namespace

void check_tolerance_positive(const Package& package, std::string_view writer) {
  if (!(package.audit.tolerance_absolute > 0.0))
    throw InvalidInput(std::string(writer) + ": package tolerance is not positive");
}

void check_package_references(const Package& package, std::string_view writer) {
  check_panel_references(package, writer);
  check_joint_references(package, writer);
  check_node_references(package, writer);
}

}  // namespace tessella::internal
