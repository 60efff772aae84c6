#include "tests/support/export_shapes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "fabricate/build_package.h"

namespace tessella::testing {
namespace {

// A deterministic value in [−1, 1] per (i, j, axis): the classic shader hash, good enough to make
// every corner mismatch different.
double jitter(int i, int j, int axis) {
  const double s = std::sin(12.9898 * i + 78.233 * j + 37.719 * axis) * 43758.5453;
  return 2.0 * (s - std::floor(s)) - 1.0;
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
  std::vector<int> strip(faces);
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
      f += 2;
    }
  ideal.F = surface.F;

  // Types: one per distinct chord (build_package orders and names them).
  const int distinct = std::min(o.rows, 3);
  Panelization panelization;
  panelization.surface = surface;
  for (int t = 0; t < distinct; ++t) panelization.types.push_back({w, w, chords[t]});
  panelization.type_of_face.resize(faces);
  panelization.panel_corners.resize(faces, 9);
  panelization.is_back = is_back;
  for (int g = 0; g < faces; ++g) {
    const int type = strip[g] % 3;
    panelization.type_of_face[g] = type;
    const Eigen::Matrix3d canonical = canonical_corners(panelization.types[type]);
    Eigen::Matrix3d source, target;
    for (int k = 0; k < 3; ++k) {
      source.row(k) = canonical.row(drawing_corner[g][k]);
      target.row(k) = surface.V.row(surface.F(g, k));
    }
    Eigen::Matrix3d R;
    Eigen::Vector3d T;
    rigid_fit(source, target, R, T);
    for (int k = 0; k < 3; ++k)
      panelization.panel_corners.block<1, 3>(g, 3 * k) = (R * source.row(k).transpose() + T).transpose();
  }

  double surface_dev_max = 0.0, surface_dev_sum = 0.0;
  for (int v = 0; v < surface.V.rows(); ++v) {
    const double dev = (surface.V.row(v) - ideal.V.row(v)).norm();
    surface_dev_max = std::max(surface_dev_max, dev);
    surface_dev_sum += dev;
  }
  PackageOptions options;
  options.tolerance = {.value = o.tolerance_absolute, .is_relative = false};
  options.diagonal = bounding_box_diagonal(ideal);
  options.surface_dev_max = surface_dev_max;
  options.surface_dev_mean = surface_dev_sum / surface.V.rows();
  options.job.input_path = "tests/data/vault.obj";
  options.job.input_sha256 = "9f2a1c7be04d5b6e8a3f0c1d2e4b6a8c0e2f4a6b8c0d2e4f6a8b0c2d4e6f8a0b";
  options.job.tool_version = TESSELLA_VERSION;
  options.job.project_name = "Test vault";
  options.job.units = o.units;
  Package package = build_package(panelization, options);

  // A rationalize history that converges onto the final figures, as the optimizer's would.
  const AuditSummary& audit = package.audit;
  for (int it = 0; it <= 6; ++it) {
    const double factor = 1.0 + 30.0 * std::pow(0.35, it);
    package.run.history.push_back({.iteration = it,
                               .types = it == 0 ? faces : std::max(distinct, faces >> it),
                               .max_joint_dev = audit.dev_max * factor,
                               .mean_joint_dev = audit.dev_mean * factor,
                               .energy = audit.dev_rms * audit.dev_rms * factor * factor,
                               .seconds = 0.25 * (it + 1)});
  }
  return package;
}

LayoutRecord remeshed_layout_record(int panels, bool compared) {
  LayoutRecord record{.note = "layout: remeshed at 1.2 m from tests/data/vault.obj",
                      .edge_length = 1.2,
                      .flattening = "as-rigid-as-possible (ARAP)",
                      .symmetry_order = 8,
                      .mirror_symmetric = true,
                      .direction_deg = 50.0,
                      .offset = 0.25,
                      .estimated_classes = 11,
                      .flattening_area_ratio = {0.981, 1.017},
                      .remesh_seconds = 0.29,
                      .remeshed = {},
                      .architect = std::nullopt};
  record.remeshed = {.quality = {.faces = panels,
                                 .vertices = panels / 2 + 4,
                                 .strip_faces = 10,
                                 .min_angle_inside_deg = 59.1,
                                 .min_angle_strip_deg = 23.7,
                                 .max_angle_deg = 117.9,
                                 .edge_min = 0.41,
                                 .edge_mean = 0.749,
                                 .edge_max = 1.18,
                                 .area_min = 0.105,
                                 .area_max = 0.404,
                                 .surface_dev_max = 0.0195,
                                 .boundary_dev_max = 2e-15},
                     .types = 4,
                     .repeat = {.types_repeated = 3, .unique_panels = 1, .repeat_share = 1.0 - 1.0 / panels},
                     .met_tolerance = true,
                     .max_joint_dev = 0.00299,
                     .surface_dev_max = 0.0485,
                     .iterations = 1441,
                     .seconds = 3.88};
  if (compared)
    record.architect = LayoutOutcome{.quality = {.faces = panels + 6,
                                                 .vertices = panels / 2 + 7,
                                                 .strip_faces = 14,
                                                 .min_angle_inside_deg = 39.87,
                                                 .min_angle_strip_deg = 32.37,
                                                 .max_angle_deg = 101.82,
                                                 .edge_min = 0.388,
                                                 .edge_mean = 0.7397,
                                                 .edge_max = 1.4386,
                                                 .area_min = 0.0722,
                                                 .area_max = 0.4084,
                                                 .surface_dev_max = 2e-15,
                                                 .boundary_dev_max = 0.0},
                                     .types = 9,
                                     .repeat = {.types_repeated = 6, .unique_panels = 3, .repeat_share = 1.0 - 3.0 / (panels + 6)},
                                     .met_tolerance = false,
                                     .max_joint_dev = 0.00315,
                                     .surface_dev_max = 0.0426,
                                     .iterations = 2455,
                                     .seconds = 20.01};
  return record;
}

}  // namespace tessella::testing

