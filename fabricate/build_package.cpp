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

}  // namespace

Package build_package(const Panelization& input, const PackageOptions& options) {
  check_panelization(input, options.allow_mirror);
  const Topology topology = build_topology(input.surface);
  const PanelNumbering numbering = number_panels(input, topology, {.max_zone_panels = options.max_zone_panels});
  const int type_count = static_cast<int>(input.types.size());
  const int face_count = static_cast<int>(input.surface.F.rows());

  Package package;
  package.job = options.job;
  package.options = options;
  package.options.job = {};
  Panelization& p = package.panelization;
  p = input;
  for (int rank = 0; rank < type_count; ++rank) p.types[rank] = input.types[numbering.type_order[rank]];
  for (int f = 0; f < face_count; ++f) p.type_of_face[f] = numbering.type_rank[input.type_of_face[f]];

  package.types.resize(type_count);
  for (int rank = 0; rank < type_count; ++rank) {
    package.types[rank] = describe_type(p.types[rank]);
    package.types[rank].id = numbering.type_id[numbering.type_order[rank]];
  }

  package.panels.resize(face_count);
  for (int f = 0; f < face_count; ++f) {
    Panel& panel = package.panels[f];
    PanelType& type = package.types[p.type_of_face[f]];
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
  }
  std::vector<int> by_sequence(face_count);
  for (int f = 0; f < face_count; ++f) by_sequence[numbering.sequence[f] - 1] = f;
  for (int f : by_sequence) package.types[p.type_of_face[f]].panels.push_back(f);

  const double diagonal = options.diagonal > 0 ? options.diagonal : bounding_box_diagonal(p.surface);
  const double model_per_mm = 0.001 / metres_per_unit(options.job.units);
  const double joint_width = options.job.joint_width_mm * model_per_mm;
  JointAudit audit = audit_joints(
      p.surface, topology, package.panels,
      {.tolerance = options.tolerance,
       .diagonal = diagonal,
       .surface_dev_max = options.surface_dev_max,
       .surface_dev_mean = options.surface_dev_mean,
       .joint_width = joint_width,
       .joint_min = options.joint_min_mm >= 0 ? options.joint_min_mm * model_per_mm : 0.5 * joint_width,
       .joint_max = options.joint_max_mm >= 0 ? options.joint_max_mm * model_per_mm : 1.5 * joint_width,
       .surface_tolerance = options.surface_tolerance});
  for (int f = 0; f < face_count; ++f) package.panels[f].max_joint_dev = audit.panel_max_joint_dev[f];
  package.joints = std::move(audit.joints);
  package.audit = std::move(audit.summary);

  const double member_tolerance =
      options.member_tolerance_mm * 0.001 / metres_per_unit(options.job.units);
  NodesAndMembers frame = build_nodes_and_members(p.surface, topology, package.panels, member_tolerance);
  package.nodes = std::move(frame.nodes);
  package.members = std::move(frame.members);
  return package;
}

}  // namespace tessella
