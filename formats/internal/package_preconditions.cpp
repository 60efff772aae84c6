#include "formats/internal/package_preconditions.h"

#include <string>

#include "core/errors.h"

namespace tessella::internal {

void check_tolerance_positive(const Package& package, std::string_view writer) {
  if (!(package.audit.tolerance_absolute > 0.0))
    throw InvalidInput(std::string(writer) + ": package tolerance is not positive");
}

void check_panel_types(const Package& package, std::string_view writer) {
  for (const Panel& panel : package.panels)
    if (panel.type < 0 || panel.type >= static_cast<int>(package.types.size()))
      throw InvalidInput(std::string(writer) + ": panel " + panel.id + " has type index " +
                         std::to_string(panel.type) + " out of range");
}

void check_joint_nodes(const Package& package, std::string_view writer) {
  const long vertices = package.panelization.surface.V.rows();
  for (const Joint& joint : package.joints)
    if (joint.node_u < 0 || joint.node_u >= vertices || joint.node_v < 0 ||
        joint.node_v >= vertices)
      throw InvalidInput(std::string(writer) + ": joint " + joint.id + " has a node out of range");
}

}  // namespace tessella::internal
