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

struct EdgeJoint {
  int edge;
  int a, b;  // faces, a before b in the sequence
};

}  // namespace

JointAudit audit_joints(const Mesh& surface, const Topology& topology, const std::vector<Panel>& panels,
                        const JointAuditOptions& options) {
  const int face_count = static_cast<int>(surface.F.rows());
  if (static_cast<int>(panels.size()) != face_count)
    throw InvalidInput("audit: " + std::to_string(panels.size()) + " panels for " +
                       std::to_string(face_count) + " faces");
  for (int f = 0; f < face_count; ++f)
    if (panels[f].face != f)
      throw InvalidInput("audit: panel " + panels[f].id + " at position " + std::to_string(f) + " stands for face " +
                         std::to_string(panels[f].face) + " (panels must be in face order)");
  const double epsilon = options.tolerance.absolute(options.diagonal);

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

  std::vector<Eigen::Vector3d> normals(face_count), centroids(face_count);
  for (int f = 0; f < face_count; ++f) {
    normals[f] = panel_normal(panels[f]);
    centroids[f] = panels[f].corners.colwise().mean().transpose();
  }

  JointAudit audit;
  AuditSummary& s = audit.summary;
  audit.panel_max_joint_dev.assign(face_count, 0.0);
  const int joint_count = static_cast<int>(order.size());
  audit.joints.reserve(joint_count);
  std::vector<double> devs;
  devs.reserve(joint_count);
  double dev_sum = 0.0, dev_sq_sum = 0.0;
  for (int j = 0; j < joint_count; ++j) {
    const EdgeJoint& ej = order[j];
    Joint joint;
    joint.id = numbered_id("J", j + 1, 5, joint_count);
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
        .normal_a = normals[ej.a],
        .normal_b = normals[ej.b],
        .centroid_a = centroids[ej.a],
        .centroid_b = centroids[ej.b],
    });
    joint.dev_u = parts.separation[0].norm();
    joint.dev_v = parts.separation[1].norm();
    joint.dev = std::max(joint.dev_u, joint.dev_v);
    const int end = joint.dev_v > joint.dev_u ? 1 : 0;
    joint.gap = parts.gap[end];
    joint.slip = parts.slip[end];
    joint.step = parts.step[end];
    joint.pass = joint.dev <= epsilon;
    if (options.joint_width > 0) {
      const double narrowest = options.joint_width + std::min(parts.gap[0], parts.gap[1]);
      const double widest = options.joint_width + std::max(parts.gap[0], parts.gap[1]);
      if (narrowest < 0) ++s.clashes;
      if (narrowest < options.joint_min || widest > options.joint_max) {
        ++s.out_of_range;
        joint.pass = false;
      }
    }
    for (int x = 0; x < 2; ++x) {
      s.max_opening = std::max(s.max_opening, parts.gap[x]);
      s.max_overlap = std::max(s.max_overlap, -parts.gap[x]);
      s.max_slip = std::max(s.max_slip, std::abs(parts.slip[x]));
      s.max_step = std::max(s.max_step, std::abs(parts.step[x]));
    }
    audit.panel_max_joint_dev[ej.a] = std::max(audit.panel_max_joint_dev[ej.a], joint.dev);
    audit.panel_max_joint_dev[ej.b] = std::max(audit.panel_max_joint_dev[ej.b], joint.dev);
    devs.push_back(joint.dev);
    dev_sum += joint.dev;
    dev_sq_sum += joint.dev * joint.dev;
    if (joint.dev > epsilon) ++s.violations;
    audit.joints.push_back(std::move(joint));
  }

  s.tolerance_absolute = epsilon;
  s.diagonal = options.diagonal;
  s.tolerance_relative = options.diagonal > 0 ? epsilon / options.diagonal
                                              : (options.tolerance.is_relative ? options.tolerance.value : 0.0);
  s.panels = face_count;
  std::set<int> types;
  for (const Panel& panel : panels) types.insert(panel.type);
  s.types = static_cast<int>(types.size());
  s.repeat = repeat_of_panels(panels);
  s.joints = joint_count;
  if (joint_count > 0) {
    std::vector<double> sorted = devs;
    std::sort(sorted.begin(), sorted.end());
    s.dev_max = sorted.back();
    s.dev_mean = dev_sum / joint_count;
    s.dev_rms = std::sqrt(dev_sq_sum / joint_count);
    const long rank = static_cast<long>(std::ceil(0.95 * joint_count));
    s.dev_p95 = sorted[std::clamp<long>(rank, 1, joint_count) - 1];
  }

  std::vector<double> corner_distances;
  corner_distances.reserve(3 * face_count);
  for (int f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k)
      corner_distances.push_back((panels[f].corners.row(k) - surface.V.row(surface.F(f, k))).norm());
  const CornerDeviations corners = corner_deviation_statistics(corner_distances);
  s.corner_dev_max = corners.max;
  s.corner_dev_mean = corners.mean;
  s.corner_dev_rms = corners.rms;
  s.surface_dev_max = options.surface_dev_max;
  s.surface_dev_mean = options.surface_dev_mean;
  s.joint_width = options.joint_width;
  s.joint_min = options.joint_min;
  s.joint_max = options.joint_max;
  s.surface_tolerance = options.surface_tolerance;
  s.surface_pass = options.surface_tolerance <= 0 || options.surface_dev_max <= options.surface_tolerance;
  s.pass = s.violations == 0 && s.clashes == 0 && s.out_of_range == 0 && s.surface_pass;

  std::vector<int> worst(joint_count);
  for (int j = 0; j < joint_count; ++j) worst[j] = j;
  // Joint IDs grow with the index, so the index breaks ties in ID order.
  std::sort(worst.begin(), worst.end(), [&](int x, int y) {
    return devs[x] != devs[y] ? devs[x] > devs[y] : x < y;
  });
  worst.resize(std::min(joint_count, 20));
  for (int j : worst) {
    const Joint& joint = audit.joints[j];
    s.worst.push_back({joint.id, panels[joint.panel_a].id, panels[joint.panel_b].id, joint.dev});
  }
  return audit;
}

}  // namespace tessella
