#include "tests/support/fab_shapes.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>

namespace tessella::testing {
namespace {

// Panels exactly on the faces; types and type_of_face are the caller's.
void place_on_faces(Panelization& p) {
  const long face_count = p.surface.F.rows();
  p.panel_corners.resize(face_count, 9);
  for (long f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k)
      p.panel_corners.block<1, 3>(f, 3 * k) = p.surface.V.row(p.surface.F(f, k));
  p.is_back.assign(face_count, 0);
}

Mesh from_lists(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& faces) {
  Mesh mesh;
  mesh.V.resize(static_cast<long>(vertices.size()), 3);
  mesh.F.resize(static_cast<long>(faces.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i) mesh.V.row(static_cast<long>(i)) = vertices[i].transpose();
  for (size_t i = 0; i < faces.size(); ++i) mesh.F.row(static_cast<long>(i)) = faces[i].transpose();
  return mesh;
}

}  // namespace

Panelization flat_equilateral_grid(int rows, int cols, double edge) {
  std::vector<Eigen::Vector3d> vertices;
  const Eigen::Vector3d a(edge, 0, 0), b(0.5 * edge, std::sqrt(3.0) / 2 * edge, 0);
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) vertices.push_back(i * a + j * b);
  const auto index = [cols](int i, int j) { return j * (cols + 1) + i; };
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      faces.emplace_back(index(i, j), index(i + 1, j), index(i, j + 1));
      faces.emplace_back(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
    }
  Panelization p;
  p.surface = from_lists(vertices, faces);
  p.types = {CanonicalTriangle{edge, 0.5 * edge, std::sqrt(3.0) / 2 * edge}};
  p.type_of_face.assign(faces.size(), 0);
  place_on_faces(p);
  return p;
}

Panelization flat_staircase(const std::vector<int>& quads_per_strip, const std::vector<double>& strip_height,
                            double width) {
  // Row line r has max(quads of the strips on either side) + 1 vertices, at x = i · width.
  const int strips = static_cast<int>(quads_per_strip.size());
  std::vector<int> line_start(strips + 2, 0);
  std::vector<int> line_count(strips + 1);
  std::vector<Eigen::Vector3d> vertices;
  double y = 0.0;
  for (int r = 0; r <= strips; ++r) {
    const int below = r > 0 ? quads_per_strip[r - 1] : 0;
    const int above = r < strips ? quads_per_strip[r] : 0;
    line_count[r] = std::max(below, above) + 1;
    line_start[r] = static_cast<int>(vertices.size());
    for (int i = 0; i < line_count[r]; ++i) vertices.emplace_back(i * width, y, 0.0);
    if (r < strips) y += strip_height[r];
  }
  std::vector<Eigen::Vector3i> faces;
  std::vector<double> face_height;
  for (int r = 0; r < strips; ++r)
    for (int i = 0; i < quads_per_strip[r]; ++i) {
      const int p00 = line_start[r] + i, p10 = p00 + 1;
      const int p01 = line_start[r + 1] + i, p11 = p01 + 1;
      faces.emplace_back(p00, p10, p11);
      faces.emplace_back(p00, p11, p01);
      face_height.push_back(strip_height[r]);
      face_height.push_back(strip_height[r]);
    }
  Panelization p;
  p.surface = from_lists(vertices, faces);
  std::vector<double> heights;
  for (size_t f = 0; f < faces.size(); ++f) {
    int t = 0;
    while (t < static_cast<int>(heights.size()) && heights[t] != face_height[f]) ++t;
    if (t == static_cast<int>(heights.size())) {
      heights.push_back(face_height[f]);
      // Face (p00, p10, p11): legs width along x then height along y.
      p.types.push_back(canonicalize(face_corners(p.surface, static_cast<int>(f))));
    }
    p.type_of_face.push_back(t);
  }
  place_on_faces(p);
  return p;
}

Panelization two_panel_square() {
  Panelization p;
  p.surface = from_lists({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  p.types = {canonicalize(face_corners(p.surface, 0))};
  p.type_of_face = {0, 0};
  place_on_faces(p);
  return p;
}

Eigen::Vector3d two_panel_across() { return Eigen::Vector3d(-1, 1, 0).normalized(); }

Panelization octahedron_panelization() {
  Panelization p;
  p.surface = from_lists({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                         {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
  p.types = {canonicalize(face_corners(p.surface, 0))};
  p.type_of_face.assign(8, 0);
  place_on_faces(p);
  return p;
}

Panelization one_type_per_face(const Mesh& mesh) {
  Panelization p;
  p.surface = mesh;
  for (int f = 0; f < static_cast<int>(mesh.F.rows()); ++f) {
    p.types.push_back(canonicalize(face_corners(mesh, f)));
    p.type_of_face.push_back(f);
  }
  place_on_faces(p);
  return p;
}

void make_custom_panel(Panelization& p, int face) {
  p.type_of_face[face] = static_cast<int>(p.types.size());
  p.types.push_back(canonicalize(face_corners(p.surface, face)));
  for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(face, 3 * k) = p.surface.V.row(p.surface.F(face, k));
  p.is_back[face] = 0;
}

void shift_panel(Panelization& p, int face, const Eigen::Vector3d& shift) {
  for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(face, 3 * k) += shift.transpose();
}

void jiggle_panels(Panelization& p, double distance, double angle_rad, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (long f = 0; f < p.panel_corners.rows(); ++f) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_rad * u(rng), axis).toRotationMatrix();
    const Eigen::Vector3d T(distance * u(rng), distance * u(rng), distance * u(rng));
    Eigen::Matrix3d corners = panel_corner_rows(p, static_cast<int>(f));
    const Eigen::RowVector3d c = corners.colwise().mean();
    for (int k = 0; k < 3; ++k)
      p.panel_corners.block<1, 3>(f, 3 * k) = ((R * (corners.row(k) - c).transpose()).transpose() + c + T.transpose());
  }
}

}  // namespace tessella::testing
