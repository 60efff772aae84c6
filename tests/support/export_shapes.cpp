#include "tests/support/export_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "core/topology.h"

namespace tessella::testing {
namespace {

// A deterministic value in [−1, 1] per (i, j, axis): the classic shader hash, good enough to make
// every corner mismatch different.
double jitter(int i, int j, int axis) {
  const double s = std::sin(12.9898 * i + 78.233 * j + 37.719 * axis) * 43758.5453;
  return 2.0 * (s - std::floor(s)) - 1.0;
}

std::string numbered(const char* prefix, int width, int number) {
  char text[32];
  std::snprintf(text, sizeof text, "%s%0*d", prefix, width, number);
  return text;
}

// The proper rotation and translation that best carry `source` rows onto `target` rows (Kabsch,
// determinant fixed to +1 so a turned-over panel is a rotation, not a reflection).
void rigid_fit(const Eigen::Matrix3d& source, const Eigen::Matrix3d& target, Eigen::Matrix3d& R,
               Eigen::Vector3d& T) {
  const Eigen::Vector3d s_mean = source.colwise().mean().transpose();
  const Eigen::Vector3d t_mean = target.colwise().mean().transpose();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k)
    H += (source.row(k).transpose() - s_mean) * (target.row(k).transpose() - t_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  R = svd.matrixV() * D * svd.matrixU().transpose();
  T = t_mean - R * s_mean;
}

double percentile_nearest_rank(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(fraction * values.size()));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

}  // namespace

Package vault_package(const VaultPackageOptions& o) {
  const int nx = o.columns + 1;
  const int ny = o.rows + 1;
  const double w = o.cell_length;
  const double chords[3] = {0.8 * w, 1.0 * w, 0.9 * w};
  const double radius = 2.5 * w;

  std::vector<double> angle(ny, 0.0);
  for (int j = 0; j < o.rows; ++j)
    angle[j + 1] = angle[j] + 2.0 * std::asin(chords[j % 3] / (2.0 * radius));
  const double middle = 0.5 * angle.back();

  Mesh ideal;
  ideal.V.resize(nx * ny, 3);
  auto vertex = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      ideal.V.row(vertex(i, j)) << i * w, radius * std::sin(angle[j] - middle),
          radius * std::cos(angle[j] - middle);
  Mesh surface = ideal;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int c = 0; c < 3; ++c)
        surface.V(vertex(i, j), c) += o.noise * jitter(i, j, c) + o.site_offset[c];
  for (int v = 0; v < ideal.V.rows(); ++v) ideal.V.row(v) += o.site_offset.transpose();

  // Faces with alternating diagonals; for each, which canonical corner each face corner is and
  // whether the panel is turned over (see the right triangle c0 (0,0), c1 (w,0), c2 (w,h)).
  const int faces = 2 * o.columns * o.rows;
  surface.F.resize(faces, 3);
  std::vector<std::array<int, 3>> drawing_corner(faces);
  std::vector<char> is_back(faces, 0);
  std::vector<int> strip(faces), column(faces);
  int f = 0;
  for (int j = 0; j < o.rows; ++j)
    for (int i = 0; i < o.columns; ++i) {
      const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      if ((i + j) % 2 == 0) {
        surface.F.row(f) << a, b, c;
        surface.F.row(f + 1) << a, c, d;
        drawing_corner[f] = {0, 1, 2};
        drawing_corner[f + 1] = {2, 0, 1};
      } else {
        surface.F.row(f) << a, b, d;
        surface.F.row(f + 1) << b, c, d;
        drawing_corner[f] = {1, 0, 2};
        drawing_corner[f + 1] = {2, 1, 0};
        is_back[f] = is_back[f + 1] = 1;
      }
      strip[f] = strip[f + 1] = j;
      column[f] = column[f + 1] = i;
      f += 2;
    }
  ideal.F = surface.F;
  const Topology topology = build_topology(surface);

  Package package;
  package.job.input_path = "tests/data/vault.obj";
  package.job.input_sha256 = "9f2a1c7be04d5b6e8a3f0c1d2e4b6a8c0e2f4a6b8c0d2e4f6a8b0c2d4e6f8a0b";
  package.job.tool_version = TESSELLA_VERSION;
  package.job.project_name = "Test vault";
  package.job.units = o.units;
  const double mm = 1000.0 * metres_per_unit(o.units);

  // Types: one per distinct chord, ordered by count (descending), then area (descending).
  const int distinct = std::min(o.rows, 3);
  std::vector<int> count_of_chord(distinct, 0);
  for (int g = 0; g < faces; ++g) ++count_of_chord[strip[g] % 3];
  std::vector<int> chord_order(distinct);
  std::iota(chord_order.begin(), chord_order.end(), 0);
  std::stable_sort(chord_order.begin(), chord_order.end(), [&](int a, int b) {
    if (count_of_chord[a] != count_of_chord[b]) return count_of_chord[a] > count_of_chord[b];
    return chords[a] > chords[b];
  });
  std::vector<int> type_of_chord(distinct);
  for (int t = 0; t < distinct; ++t) type_of_chord[chord_order[t]] = t;
  for (int t = 0; t < distinct; ++t) {
    const double h = chords[chord_order[t]];
    PanelType type;
    type.id = numbered("T", 2, t + 1);
    type.shape = {w, w, h};
    type.area = canonical_area(type.shape);
    type.edge_lengths = {w, h, std::hypot(w, h)};
    const double a0 = std::atan2(h, w) * 180.0 / M_PI;
    type.angles_deg = {a0, 90.0, 90.0 - a0};
    package.types.push_back(type);
  }

  // Installation order: zone = strips from the nearer springing line (the support), then along it.
  std::vector<int> zone(faces), order(faces);
  for (int g = 0; g < faces; ++g) zone[g] = std::min(strip[g], o.rows - 1 - strip[g]);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (zone[a] != zone[b]) return zone[a] < zone[b];
    if (strip[a] != strip[b]) return strip[a] < strip[b];
    return column[a] < column[b];
  });

  package.panels.resize(faces);
  std::vector<int> number_in_type(distinct, 0);
  for (int s = 0; s < faces; ++s) {
    const int g = order[s];
    Panel& panel = package.panels[g];
    panel.face = g;
    panel.type = type_of_chord[strip[g] % 3];
    panel.is_back = is_back[g] != 0;
    panel.zone = zone[g];
    panel.sequence = s + 1;
    panel.id = package.types[panel.type].id + "-" + numbered("", 4, ++number_in_type[panel.type]);
    package.types[panel.type].panels.push_back(g);
  }
  for (int g = 0; g < faces; ++g) {
    Panel& panel = package.panels[g];
    PanelType& type = package.types[panel.type];
    const Eigen::Matrix3d canonical = canonical_corners(type.shape);
    Eigen::Matrix3d source, target;
    for (int k = 0; k < 3; ++k) {
      panel.nodes[k] = surface.F(g, k);
      source.row(k) = canonical.row(drawing_corner[g][k]);
      target.row(k) = surface.V.row(surface.F(g, k));
    }
    panel.drawing_corner = drawing_corner[g];
    rigid_fit(source, target, panel.rotation, panel.translation);
    for (int k = 0; k < 3; ++k)
      panel.corners.row(k) = (panel.rotation * source.row(k).transpose() + panel.translation).transpose();
    Eigen::Quaterniond q(panel.rotation);
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    panel.quaternion_wxyz = {q.w(), q.x(), q.y(), q.z()};
    panel.centroid = panel.corners.colwise().mean().transpose();
    panel.normal = (panel.corners.row(1) - panel.corners.row(0))
                       .cross(panel.corners.row(2) - panel.corners.row(0))
                       .normalized()
                       .transpose();
    panel.area = type.area;
    ++type.count;
    ++(panel.is_back ? type.back_count : type.front_count);
    for (int k = 0; k < 3; ++k) {
      type.template_deviation =
          std::max(type.template_deviation, (panel.corners.row(k) - target.row(k)).norm());
      if (topology.face_neighbours(g, k) >= 0) panel.neighbours.push_back(topology.face_neighbours(g, k));
    }
  }
  for (PanelType& type : package.types)
    std::sort(type.panels.begin(), type.panels.end(), [&](int a, int b) {
      return package.panels[a].sequence < package.panels[b].sequence;
    });

  auto corner_at = [&](const Panel& panel, int v) -> Eigen::Vector3d {
    for (int k = 0; k < 3; ++k)
      if (panel.nodes[k] == v) return panel.corners.row(k).transpose();
    return Eigen::Vector3d::Constant(NAN);
  };
  const double epsilon = o.tolerance_absolute;
  std::vector<int> interior;
  for (int e = 0; e < topology.edge_count(); ++e)
    if (!topology.is_boundary_edge(e)) interior.push_back(e);
  auto by_sequence = [&](int e) {
    const int s0 = package.panels[topology.edge_faces(e, 0)].sequence;
    const int s1 = package.panels[topology.edge_faces(e, 1)].sequence;
    return std::make_pair(std::min(s0, s1), std::max(s0, s1));
  };
  std::stable_sort(interior.begin(), interior.end(),
                   [&](int a, int b) { return by_sequence(a) < by_sequence(b); });
  for (int e : interior) {
    int a = topology.edge_faces(e, 0), b = topology.edge_faces(e, 1);
    if (package.panels[a].sequence > package.panels[b].sequence) std::swap(a, b);
    const Panel& A = package.panels[a];
    const Panel& B = package.panels[b];
    Joint joint;
    joint.id = numbered("J", 5, static_cast<int>(package.joints.size()) + 1);
    joint.panel_a = a;
    joint.panel_b = b;
    joint.node_u = topology.edges(e, 0);
    joint.node_v = topology.edges(e, 1);
    const Eigen::Vector3d pu = surface.V.row(joint.node_u).transpose();
    const Eigen::Vector3d pv = surface.V.row(joint.node_v).transpose();
    joint.length = (pv - pu).norm();
    const Eigen::Vector3d along = (pv - pu).normalized();
    const Eigen::Vector3d normal = (A.normal + B.normal).normalized();
    Eigen::Vector3d across = normal.cross(along);
    if (across.dot(B.centroid - A.centroid) < 0) across = -across;
    const Eigen::Vector3d du = corner_at(B, joint.node_u) - corner_at(A, joint.node_u);
    const Eigen::Vector3d dv = corner_at(B, joint.node_v) - corner_at(A, joint.node_v);
    joint.dev_u = du.norm();
    joint.dev_v = dv.norm();
    joint.dev = std::max(joint.dev_u, joint.dev_v);
    const Eigen::Vector3d& d = joint.dev_u >= joint.dev_v ? du : dv;
    joint.gap = d.dot(across);
    joint.slip = d.dot(along);
    joint.step = d.dot(normal);
    joint.pass = joint.dev <= epsilon;
    package.joints.push_back(joint);
    package.panels[a].max_joint_dev = std::max(package.panels[a].max_joint_dev, joint.dev);
    package.panels[b].max_joint_dev = std::max(package.panels[b].max_joint_dev, joint.dev);
  }

  // Members (every edge) and nodes.
  std::map<long, std::string> member_type_of_mm;
  for (int e = 0; e < topology.edge_count(); ++e) {
    const double length = (surface.V.row(topology.edges(e, 1)) - surface.V.row(topology.edges(e, 0))).norm();
    member_type_of_mm[std::lround(length * mm)] = "";
  }
  int member_type_number = 0;
  for (auto& [length_mm, name] : member_type_of_mm) name = numbered("L", 2, ++member_type_number);
  package.nodes.resize(surface.V.rows());
  for (int v = 0; v < surface.V.rows(); ++v) {
    Node& node = package.nodes[v];
    node.index = v;
    node.position = surface.V.row(v).transpose();
    node.valence = topology.valence(v);
    node.is_boundary = topology.is_boundary_vertex(v);
  }
  for (int g = 0; g < faces; ++g)
    for (int k = 0; k < 3; ++k) package.nodes[surface.F(g, k)].panels.push_back(g);
  for (int e = 0; e < topology.edge_count(); ++e) {
    Member member;
    member.id = numbered("M", 5, e + 1);
    member.node_u = topology.edges(e, 0);
    member.node_v = topology.edges(e, 1);
    member.length = (surface.V.row(member.node_v) - surface.V.row(member.node_u)).norm();
    member.is_boundary = topology.is_boundary_edge(e);
    if (!member.is_boundary) {
      const double c = package.panels[topology.edge_faces(e, 0)].normal.dot(
          package.panels[topology.edge_faces(e, 1)].normal);
      member.dihedral_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
    }
    member.member_type = member_type_of_mm[std::lround(member.length * mm)];
    package.nodes[member.node_u].members.push_back(e);
    package.nodes[member.node_v].members.push_back(e);
    package.members.push_back(member);
  }

  package.panelization.surface = surface;
  for (const PanelType& type : package.types) package.panelization.types.push_back(type.shape);
  package.panelization.type_of_face.resize(faces);
  package.panelization.panel_corners.resize(faces, 9);
  package.panelization.is_back.resize(faces);
  for (int g = 0; g < faces; ++g) {
    const Panel& panel = package.panels[g];
    package.panelization.type_of_face[g] = panel.type;
    package.panelization.is_back[g] = panel.is_back ? 1 : 0;
    for (int k = 0; k < 3; ++k) package.panelization.panel_corners.block<1, 3>(g, 3 * k) = panel.corners.row(k);
  }

  AuditSummary& audit = package.audit;
  audit.diagonal = bounding_box_diagonal(surface);
  audit.tolerance_absolute = epsilon;
  audit.tolerance_relative = epsilon / audit.diagonal;
  audit.panels = faces;
  audit.types = distinct;
  audit.joints = static_cast<int>(package.joints.size());
  std::vector<double> devs;
  double sum = 0.0, sum_squares = 0.0;
  for (const Joint& joint : package.joints) {
    devs.push_back(joint.dev);
    sum += joint.dev;
    sum_squares += joint.dev * joint.dev;
    audit.dev_max = std::max(audit.dev_max, joint.dev);
    audit.max_opening = std::max(audit.max_opening, joint.gap);
    audit.max_overlap = std::max(audit.max_overlap, -joint.gap);
    audit.max_slip = std::max(audit.max_slip, std::fabs(joint.slip));
    audit.max_step = std::max(audit.max_step, std::fabs(joint.step));
    audit.violations += joint.pass ? 0 : 1;
  }
  if (!devs.empty()) {
    audit.dev_mean = sum / devs.size();
    audit.dev_rms = std::sqrt(sum_squares / devs.size());
    audit.dev_p95 = percentile_nearest_rank(devs, 0.95);
  }
  double corner_sum = 0.0, corner_squares = 0.0;
  for (const Panel& panel : package.panels)
    for (int k = 0; k < 3; ++k) {
      const double dev = (panel.corners.row(k) - surface.V.row(panel.nodes[k])).norm();
      audit.corner_dev_max = std::max(audit.corner_dev_max, dev);
      corner_sum += dev;
      corner_squares += dev * dev;
    }
  audit.corner_dev_mean = corner_sum / (3.0 * faces);
  audit.corner_dev_rms = std::sqrt(corner_squares / (3.0 * faces));
  double surface_sum = 0.0;
  for (int v = 0; v < surface.V.rows(); ++v) {
    const double dev = (surface.V.row(v) - ideal.V.row(v)).norm();
    audit.surface_dev_max = std::max(audit.surface_dev_max, dev);
    surface_sum += dev;
  }
  audit.surface_dev_mean = surface_sum / surface.V.rows();
  audit.pass = audit.violations == 0;
  std::vector<int> worst(package.joints.size());
  std::iota(worst.begin(), worst.end(), 0);
  std::stable_sort(worst.begin(), worst.end(),
                   [&](int a, int b) { return package.joints[a].dev > package.joints[b].dev; });
  for (int i = 0; i < std::min<int>(20, worst.size()); ++i) {
    const Joint& joint = package.joints[worst[i]];
    audit.worst.push_back({joint.id, package.panels[joint.panel_a].id,
                           package.panels[joint.panel_b].id, joint.dev});
  }

  // A rationalize history that converges onto the final figures, as the optimizer's would.
  for (int it = 0; it <= 6; ++it) {
    const double factor = 1.0 + 30.0 * std::pow(0.35, it);
    package.history.push_back({.iteration = it,
                               .types = it == 0 ? faces : std::max(distinct, faces >> it),
                               .max_joint_dev = audit.dev_max * factor,
                               .mean_joint_dev = audit.dev_mean * factor,
                               .energy = audit.dev_rms * audit.dev_rms * factor * factor,
                               .seconds = 0.25 * (it + 1)});
  }
  return package;
}

}  // namespace tessella::testing
