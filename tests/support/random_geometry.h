#pragma once
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/mesh.h"

namespace tessella::testing {

/// A uniformly random rotation from a fixed seed (quaternion from three uniforms, Shoemake).
inline Eigen::Matrix3d random_rotation(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2), b * std::sin(2 * M_PI * u3),
                             b * std::cos(2 * M_PI * u3));
  return q.normalized().toRotationMatrix();
}

/// A random non-degenerate triangle (corner rows) with corners in [-1,1]³.
inline Eigen::Matrix3d random_triangle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Eigen::Matrix3d t;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t(i, j) = u(rng);
    const double area = 0.5 * (t.row(1) - t.row(0)).cross(t.row(2) - t.row(0)).norm();
    if (area > 0.05) return t;
  }
}

/// Corner rows moved rigidly (rows · Rᵀ + T) and reordered: result.row(l) = moved.row(order[l]).
inline Eigen::Matrix3d rigidly_moved(const Eigen::Matrix3d& t, const Eigen::Matrix3d& R, const Eigen::Vector3d& T,
                                     const std::array<int, 3>& order = {0, 1, 2}) {
  Eigen::Matrix3d moved;
  for (int l = 0; l < 3; ++l) moved.row(l) = (R * t.row(order[l]).transpose() + T).transpose();
  return moved;
}

/// Mirror image (x → −x).
inline Eigen::Matrix3d mirrored(const Eigen::Matrix3d& t) {
  Eigen::Matrix3d m = t;
  m.col(0) *= -1.0;
  return m;
}

/// A flat regular grid of nx × ny squares, each split into two right triangles along the same
/// diagonal: exactly 2 congruent shapes (1 with mirroring allowed? no: the two halves are
/// congruent by a half-turn, so 1 class). Spacing h, in the z = 0 plane, normals +z.
inline Mesh square_grid(int nx, int ny, double h) {
  Mesh mesh;
  mesh.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.V.row(j * (nx + 1) + i) << i * h, j * h, 0.0;
  mesh.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      mesh.F.row(f++) << a, b, d;
      mesh.F.row(f++) << a, d, c;
    }
  return mesh;
}

}  // namespace tessella::testing
