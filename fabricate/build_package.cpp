#include "fabricate/build_package.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.h"
#include "core/topology.h"
#include "fabricate/audit_joints.h"
#include "fabricate/build_nodes_and_members.h"
#include "fabricate/number_panels.h"
#include "fabricate/place_panel.h"

namespace tessella {
namespace {

void check_panelization(const Panelization& p, bool allow_mirror) {
  const long face_count = p.surface.F.rows();
  if (face_count == 0) throw InvalidInput("panelization has no faces");
  if (static_cast<long>(p.type_of_face.size()) != face_count || p.panel_corners.rows() != face_count ||
      p.panel_corners.cols() != 9 || static_cast<long>(p.is_back.size()) != face_count)
    throw InvalidInput("panelization: type_of_face, panel_corners and is_back must have one row per face (" +
                       std::to_string(face_count) + ")");
  for (long f = 0; f < face_count; ++f) {
    const int t = p.type_of_face[f];
    if (t < 0 || t >= static_cast<int>(p.types.size()))
      throw InvalidInput("panelization: face " + std::to_string(f) + " has type index " + std::to_string(t) +
                         " out of range (" + std::to_string(p.types.size()) + " types)");
    if (!allow_mirror && p.is_back[f])
      throw InvalidInput("panelization: face " + std::to_string(f) +
                         " is turned over (back) but mirrored panels are not allowed");
  }
}

PanelType describe_type(const CanonicalTriangle& shape) {
  PanelType type;
  type.shape = shape;
  type.area = canonical_area(shape);
  const Eigen::Matrix3d c = canonical_corners(shape);
  for (int k = 0; k < 3; ++k) {
    type.edge_lengths[k] = (c.row((k + 1) % 3) - c.row(k)).norm();
    const Eigen::Vector3d to_next = (c.row((k + 1) % 3) - c.row(k)).transpose();
    const Eigen::Vector3d to_prev = (c.row((k + 2) % 3) - c.row(k)).transpose();
    const double cosine = to_next.dot(to_prev) / (to_next.norm() * to_prev.norm());
    type.angles_deg[k] = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  }
  return type;
}

// The input with its types in rank order (numbering.type_order) and each face naming its type's rank.
Panelization ranked_panelization(const Panelization& input, const PanelNumbering& numbering) {
  Panelization p = input;
  for (int rank = 0; rank < static_cast<int>(input.types.size()); ++rank)
    p.types[rank] = input.types[numbering.type_order[rank]];
  for (int f = 0; f < static_cast<int>(input.surface.F.rows()); ++f)
    p.type_of_face[f] = numbering.type_rank[input.type_of_face[f]];
  return p;
}

// Panel f of the ranked panelization, numbered and placed; counts it in `type` and widens the
// type's template deviation by its corners.
Panel placed_panel(const Panelization& p, const Topology& topology, const PanelNumbering& numbering, int f,
                   PanelType& type) {
  Panel panel;
  panel.id = numbering.panel_id[f];
  panel.face = f;
  panel.type = p.type_of_face[f];
  panel.is_back = p.is_back[f] != 0;
  panel.zone = numbering.zone[f];
  panel.sequence = numbering.sequence[f];
  panel.is_closing = numbering.is_closing[f] != 0;
  panel.corners = panel_corner_rows(p, f);
  const PanelPlacement placement = place_panel(panel.corners, type.shape, panel.is_back);
  panel.drawing_corner = placement.drawing_corner;
  panel.centroid = placement.centroid;
  panel.normal = placement.normal;
  panel.rotation = placement.rotation;
  panel.quaternion_wxyz = placement.quaternion_wxyz;
  panel.translation = placement.translation;
  panel.area = type.area;
  panel.neighbours.reserve(3);
  for (int k = 0; k < 3; ++k) {
    panel.nodes[k] = p.surface.F(f, k);
    const int g = topology.face_neighbours(f, k);
    if (g >= 0) panel.neighbours.push_back(g);
    const double corner_dev = (panel.corners.row(k) - p.surface.V.row(panel.nodes[k])).norm();
    type.template_deviation = std::max(type.template_deviation, corner_dev);
  }
  ++type.count;
  ++(panel.is_back ? type.back_count : type.front_count);
  return panel;
}

// The package's types described and its panels placed, each type listing its panels in
// installation order.
void add_types_and_panels(Package& package, const Topology& topology, const PanelNumbering& numbering) {
  const Panelization& p = package.panelization;
  const int type_count = static_cast<int>(p.types.size());
  const int face_count = static_cast<int>(p.surface.F.rows());
  package.types.resize(type_count);
  for (int rank = 0; rank < type_count; ++rank) {
    package.types[rank] = describe_type(p.types[rank]);
    package.types[rank].id = numbering.type_id[numbering.type_order[rank]];
  }
  package.panels.reserve(face_count);
  for (int f = 0; f < face_count; ++f)
    package.panels.push_back(placed_panel(p, topology, numbering, f, package.types[p.type_of_face[f]]));
  std::vector<int> by_sequence(face_count);
  for (int f = 0; f < face_count; ++f) by_sequence[numbering.sequence[f] - 1] = f;
  for (int f : by_sequence) package.types[p.type_of_face[f]].panels.push_back(f);
}

// The joint checks in model units: the joint range defaults to half to one and a half times the
// nominal width.
JointAuditOptions joint_audit_options(const Mesh& surface, const PackageOptions& options) {
  const double diagonal = options.diagonal > 0 ? options.diagonal : bounding_box_diagonal(surface);
  const double model_per_mm = 0.001 / metres_per_unit(options.job.units);
  const double joint_width = options.job.joint_width_mm * model_per_mm;
  // In model units, each given bound converted first (the order of the arithmetic fixes the bytes).
  const auto [joint_min, joint_max] =
      allowed_joint_range(joint_width, options.joint_min_mm >= 0 ? options.joint_min_mm * model_per_mm : -1.0,
                          options.joint_max_mm >= 0 ? options.joint_max_mm * model_per_mm : -1.0);
  return {.tolerance = options.tolerance,
          .diagonal = diagonal,
          .surface_dev_max = options.surface_dev_max,
          .surface_dev_mean = options.surface_dev_mean,
          .joint_width = joint_width,
          .joint_min = joint_min,
          .joint_max = joint_max,
          .surface_tolerance = options.surface_tolerance};
}

}  // namespace

Package build_package(const Panelization& input, const PackageOptions& options) {
  check_panelization(input, options.allow_mirror);
  const Topology topology = build_topology(input.surface);
  const PanelNumbering numbering = number_panels(input, topology, {.max_zone_panels = options.max_zone_panels});

  Package package;
  package.job = options.job;
  package.options = options;
  package.options.job = {};
  package.panelization = ranked_panelization(input, numbering);
  add_types_and_panels(package, topology, numbering);
  const Mesh& surface = package.panelization.surface;

  JointAudit audit = audit_joints(surface, topology, package.panels, joint_audit_options(surface, options));
  for (std::size_t f = 0; f < package.panels.size(); ++f)
    package.panels[f].max_joint_dev = audit.panel_max_joint_dev[f];
  package.joints = std::move(audit.joints);
  package.audit = std::move(audit.summary);

  const double member_tolerance =
      options.member_tolerance_mm * 0.001 / metres_per_unit(options.job.units);
  NodesAndMembers frame = build_nodes_and_members(surface, topology, package.panels, member_tolerance);
  package.nodes = std::move(frame.nodes);
  package.members = std::move(frame.members);
  return package;
}

}  // namespace tessella
