#include "fabricate/audit_joints.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "fabricate/decompose_joint.h"
#include "fabricate/numbered_id.h"
#include "fabricate/repeat_share.h"
#include "optimize/place_panels.h"

namespace tessella {
namespace {

Eigen::Vector3d corner_of(const Mesh& surface, const Panel& panel, int face, int vertex) {
  for (int k = 0; k < 3; ++k)
    if (surface.F(face, k) == vertex) return panel.corners.row(k).transpose();
  throw InvalidInput("face " + std::to_string(face) + " has no vertex " + std::to_string(vertex));
}

Eigen::Vector3d panel_normal(const Panel& panel) {
  const Eigen::Vector3d e1 = (panel.corners.row(1) - panel.corners.row(0)).transpose();
  const Eigen::Vector3d e2 = (panel.corners.row(2) - panel.corners.row(0)).transpose();
  return e1.cross(e2).normalized();
}

// Panel::type indexes Package::types, which the audit is not given: the largest index bounds them.
RepeatShare repeat_of_panels(const std::vector<Panel>& panels) {
  std::vector<int> type_of_panel;
  type_of_panel.reserve(panels.size());
  int type_count = 0;
  for (const Panel& panel : panels) {
    type_of_panel.push_back(panel.type);
    type_count = std::max(type_count, panel.type + 1);
  }
  return repeat_share(type_of_panel, type_count);
}

// How many of the worst joints the summary lists (see the header).
constexpr int kWorstJoints = 20;

struct EdgeJoint {
  int edge;
  int a, b;  // faces, a before b in the sequence
};

void check_panels_in_face_order(const Mesh& surface, const std::vector<Panel>& panels) {
  const int face_count = static_cast<int>(surface.F.rows());
  if (static_cast<int>(panels.size()) != face_count)
    throw InvalidInput("audit: " + std::to_string(panels.size()) + " panels for " +
                       std::to_string(face_count) + " faces");
  for (int f = 0; f < face_count; ++f)
    if (panels[f].face != f)
      throw InvalidInput("audit: panel " + panels[f].id + " at position " + std::to_string(f) + " stands for face " +
                         std::to_string(panels[f].face) + " (panels must be in face order)");
}

// The interior edges in joint order: by the sequence of the earlier panel, then of the later one,
// then by edge; each with its earlier panel first (the lower face on a tie).
std::vector<EdgeJoint> joints_in_sequence_order(const Topology& topology, const std::vector<Panel>& panels) {
  std::vector<EdgeJoint> order;
  for (int e = 0; e < topology.edge_count(); ++e) {
    if (topology.is_boundary_edge(e)) continue;
    int a = topology.edge_faces(e, 0), b = topology.edge_faces(e, 1);
    if (panels[b].sequence < panels[a].sequence || (panels[b].sequence == panels[a].sequence && b < a))
      std::swap(a, b);
    order.push_back({e, a, b});
  }
  std::sort(order.begin(), order.end(), [&](const EdgeJoint& x, const EdgeJoint& y) {
    const int xa = panels[x.a].sequence, ya = panels[y.a].sequence;
    const int xb = panels[x.b].sequence, yb = panels[y.b].sequence;
    if (xa != ya) return xa < ya;
    if (xb != yb) return xb < yb;
    return x.edge < y.edge;
  });
  return order;
}

// Each panel's normal and centroid, from its placed corners only (see the header).
struct PanelFrames {
  std::vector<Eigen::Vector3d> normals, centroids;
};

PanelFrames panel_frames(const std::vector<Panel>& panels) {
  PanelFrames frames;
  frames.normals.reserve(panels.size());
  frames.centroids.reserve(panels.size());
  for (const Panel& panel : panels) {
    frames.normals.push_back(panel_normal(panel));
    frames.centroids.push_back(panel.corners.colwise().mean().transpose());
  }
  return frames;
}

struct MeasuredJoint {
  Joint joint;
  JointDecomposition parts;  // both ends, for the summary's extremes
};

// The joint at edge `ej` with its dev at both ends and gap, slip and step at the worse end; `pass`
// is the ε test only.
MeasuredJoint measured_joint(const Mesh& surface, const Topology& topology, const std::vector<Panel>& panels,
                             const PanelFrames& frames, const EdgeJoint& ej, double epsilon) {
  Joint joint;
  joint.panel_a = ej.a;
  joint.panel_b = ej.b;
  joint.node_u = topology.edges(ej.edge, 0);
  joint.node_v = topology.edges(ej.edge, 1);
  joint.length = (surface.V.row(joint.node_u) - surface.V.row(joint.node_v)).norm();
  const JointDecomposition parts = decompose_joint({
      .a_u = corner_of(surface, panels[ej.a], ej.a, joint.node_u),
      .a_v = corner_of(surface, panels[ej.a], ej.a, joint.node_v),
      .b_u = corner_of(surface, panels[ej.b], ej.b, joint.node_u),
      .b_v = corner_of(surface, panels[ej.b], ej.b, joint.node_v),
      .normal_a = frames.normals[ej.a],
      .normal_b = frames.normals[ej.b],
      .centroid_a = frames.centroids[ej.a],
      .centroid_b = frames.centroids[ej.b],
  });
  joint.dev_u = parts.separation[0].norm();
  joint.dev_v = parts.separation[1].norm();
  joint.dev = std::max(joint.dev_u, joint.dev_v);
  const int end = joint.dev_v > joint.dev_u ? 1 : 0;
  joint.gap = parts.gap[end];
  joint.slip = parts.slip[end];
  joint.step = parts.step[end];
  joint.pass = joint.dev <= epsilon;
  return {std::move(joint), parts};
}

// The glass-to-glass width joint_width + gap at both ends: below zero a clash, outside
// [joint_min, joint_max] out of range (and the joint fails).
void check_joint_width(const JointDecomposition& parts, const JointAuditOptions& options, Joint& joint,
                       AuditSummary& s) {
  if (!(options.joint_width > 0)) return;  // no joint width: a cluster-only package
  const double narrowest = options.joint_width + std::min(parts.gap[0], parts.gap[1]);
  const double widest = options.joint_width + std::max(parts.gap[0], parts.gap[1]);
  if (narrowest < 0) ++s.clashes;
  if (narrowest < options.joint_min || widest > options.joint_max) {
    ++s.out_of_range;
    joint.pass = false;
  }
}

void widen_extremes(const JointDecomposition& parts, AuditSummary& s) {
  for (int x = 0; x < 2; ++x) {
    s.max_opening = std::max(s.max_opening, parts.gap[x]);
    s.max_overlap = std::max(s.max_overlap, -parts.gap[x]);
    s.max_slip = std::max(s.max_slip, std::abs(parts.slip[x]));
    s.max_step = std::max(s.max_step, std::abs(parts.step[x]));
  }
}

// Max, mean, RMS and p95 (nearest rank: the ⌈0.95 N⌉-th smallest) of the joints' dev, in joint
// order for the sums; all zero without joints.
void set_joint_deviation_figures(const std::vector<Joint>& joints, AuditSummary& s) {
  const int joint_count = static_cast<int>(joints.size());
  if (joint_count == 0) return;
  std::vector<double> sorted;
  sorted.reserve(joint_count);
  double dev_sum = 0.0, dev_sq_sum = 0.0;
  for (const Joint& joint : joints) {
    sorted.push_back(joint.dev);
    dev_sum += joint.dev;
    dev_sq_sum += joint.dev * joint.dev;
  }
  std::sort(sorted.begin(), sorted.end());
  s.dev_max = sorted.back();
  s.dev_mean = dev_sum / joint_count;
  s.dev_rms = std::sqrt(dev_sq_sum / joint_count);
  const long rank = static_cast<long>(std::ceil(0.95 * joint_count));
  s.dev_p95 = sorted[std::clamp<long>(rank, 1, joint_count) - 1];
}

// Placed corner to the surface vertex it stands for, over every corner.
CornerDeviations placed_corner_deviations(const Mesh& surface, const std::vector<Panel>& panels) {
  std::vector<double> corner_distances;
  corner_distances.reserve(3 * panels.size());
  for (int f = 0; f < static_cast<int>(panels.size()); ++f)
    for (int k = 0; k < 3; ++k)
      corner_distances.push_back((panels[f].corners.row(k) - surface.V.row(surface.F(f, k))).norm());
  return corner_deviation_statistics(corner_distances);
}

// The figures the audit is given rather than measures, and the tolerance it was held to.
void set_given_figures(const JointAuditOptions& options, double epsilon, AuditSummary& s) {
  s.tolerance_absolute = epsilon;
  s.diagonal = options.diagonal;
  s.tolerance_relative = options.diagonal > 0 ? epsilon / options.diagonal
                                              : (options.tolerance.is_relative ? options.tolerance.value : 0.0);
  s.surface_dev_max = options.surface_dev_max;
  s.surface_dev_mean = options.surface_dev_mean;
  s.joint_width = options.joint_width;
  s.joint_min = options.joint_min;
  s.joint_max = options.joint_max;
  s.surface_tolerance = options.surface_tolerance;
  s.surface_pass = options.surface_tolerance <= 0 || options.surface_dev_max <= options.surface_tolerance;
}

// Up to `count` joints, dev descending; joint IDs grow with the index, so the index breaks ties in
// ID order.
std::vector<JointRef> worst_joints(const std::vector<Joint>& joints, const std::vector<Panel>& panels, int count) {
  const int joint_count = static_cast<int>(joints.size());
  std::vector<int> worst(joint_count);
  for (int j = 0; j < joint_count; ++j) worst[j] = j;
  std::sort(worst.begin(), worst.end(), [&](int x, int y) {
    return joints[x].dev != joints[y].dev ? joints[x].dev > joints[y].dev : x < y;
  });
  worst.resize(std::min(joint_count, count));
  std::vector<JointRef> refs;
  refs.reserve(worst.size());
  for (int j : worst) {
    const Joint& joint = joints[j];
    refs.push_back({joint.id, panels[joint.panel_a].id, panels[joint.panel_b].id, joint.dev});
  }
  return refs;
}

int distinct_types(const std::vector<Panel>& panels) {
  std::set<int> types;
  for (const Panel& panel : panels) types.insert(panel.type);
  return static_cast<int>(types.size());
}

}  // namespace

JointAudit audit_joints(const Mesh& surface, const Topology& topology, const std::vector<Panel>& panels,
                        const JointAuditOptions& options) {
  check_panels_in_face_order(surface, panels);
  const double epsilon = options.tolerance.absolute(options.diagonal);
  const std::vector<EdgeJoint> order = joints_in_sequence_order(topology, panels);
  const PanelFrames frames = panel_frames(panels);

  JointAudit audit;
  AuditSummary& s = audit.summary;
  audit.panel_max_joint_dev.assign(panels.size(), 0.0);
  const int joint_count = static_cast<int>(order.size());
  audit.joints.reserve(joint_count);
  for (int j = 0; j < joint_count; ++j) {
    MeasuredJoint measured = measured_joint(surface, topology, panels, frames, order[j], epsilon);
    Joint& joint = measured.joint;
    joint.id = numbered_id("J", j + 1, 5, joint_count);
    check_joint_width(measured.parts, options, joint, s);
    widen_extremes(measured.parts, s);
    for (const int panel : {joint.panel_a, joint.panel_b})
      audit.panel_max_joint_dev[panel] = std::max(audit.panel_max_joint_dev[panel], joint.dev);
    if (joint.dev > epsilon) ++s.violations;
    audit.joints.push_back(std::move(joint));
  }

  set_given_figures(options, epsilon, s);
  s.panels = static_cast<int>(panels.size());
  s.types = distinct_types(panels);
  s.repeat = repeat_of_panels(panels);
  s.joints = joint_count;
  set_joint_deviation_figures(audit.joints, s);
  const CornerDeviations corners = placed_corner_deviations(surface, panels);
  s.corner_dev_max = corners.max;
  s.corner_dev_mean = corners.mean;
  s.corner_dev_rms = corners.rms;
  s.pass = s.violations == 0 && s.clashes == 0 && s.out_of_range == 0 && s.surface_pass;
  s.worst = worst_joints(audit.joints, panels, kWorstJoints);
  return audit;
}

}  // namespace tessella
