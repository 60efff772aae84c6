#include <cmath>
#include <numbers>

#include "examples/internal/shape_builders.h"

namespace tessella::examples_internal {
namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

Mesh make_dome() {
  // A hemisphere of radius 10 m on the ground plane, triangulated in 12 rings of 4k vertices
  // (the upper half of an octahedral geodesic sphere, frequency 12: 4 · 12² = 576 faces, seed
  // Fig. 11). Rings are equally spaced in polar angle and their vertices in azimuth, so at the
  // base ring the triangles are close to equilateral.
  constexpr int sides = 4, rings = 12;
  constexpr double radius_m = 10.0;
  Mesh mesh;
  mesh.V.resize(ring_disk_offset(sides, rings + 1), 3);
  mesh.V.row(0) << 0.0, 0.0, radius_m;
  for (int k = 1; k <= rings; ++k) {
    const double polar = 0.5 * pi * k / rings;
    for (int t = 0; t < sides * k; ++t) {
      const double azimuth = 2.0 * pi * t / (sides * k);
      mesh.V.row(ring_disk_offset(sides, k) + t) << radius_m * std::sin(polar) * std::cos(azimuth),
          radius_m * std::sin(polar) * std::sin(azimuth), radius_m * std::cos(polar);
    }
  }
  // The base ring lies exactly on z = 0 (cos(π/2) is 6e-17, not 0).
  mesh.V.bottomRows(sides * rings).col(2).setZero();
  mesh.F = ring_disk_faces(sides, rings);
  return mesh;
}

Mesh make_barrel_vault() {
  // A semicircular barrel vault, span 12 m (radius 6 m), length 20 m along x: 20 × 20 quads of
  // about 1 m × 0.94 m, each split along the same diagonal (800 faces).
  constexpr double radius_m = 6.0, length_m = 20.0;
  return parametric_grid({.nu = 20, .nv = 20}, [&](double u, double v) {
    // v runs from the −y springing over the crown to +y so that ∂p/∂u × ∂p/∂v points away from the axis.
    const double angle = pi * v;
    return Eigen::Vector3d(length_m * (u - 0.5), -radius_m * std::cos(angle), radius_m * std::sin(angle));
  });
}

Mesh make_hypar() {
  // A hyperbolic-paraboloid shell z = 3 m · (1 + xy / a²) on a 16 m × 16 m square plan (a = 8 m):
  // two opposite corners on the ground, the other two at 6 m. The grid lines are the straight
  // rulings of the surface; 22 × 22 quads with alternating diagonals (968 faces).
  constexpr double half_side_m = 8.0, rise_m = 3.0;
  return parametric_grid({.nu = 22, .nv = 22, .alternate_diagonals = true}, [&](double u, double v) {
    const double x = half_side_m * (2.0 * u - 1.0), y = half_side_m * (2.0 * v - 1.0);
    return Eigen::Vector3d(x, y, rise_m * (1.0 + x * y / (half_side_m * half_side_m)));
  });
}

Mesh make_torus() {
  // A closed torus lying on the ground: major radius 5 m, tube radius 2 m, 52 × 24 quads
  // (2,496 faces, close to the 2,492-face high-genus row of the seed's Table II).
  constexpr double major_m = 5.0, minor_m = 2.0;
  return parametric_grid({.nu = 52, .nv = 24, .periodic_u = true, .periodic_v = true}, [&](double u, double v) {
    const double around = 2.0 * pi * u, tube = 2.0 * pi * v;
    const double ring_m = major_m + minor_m * std::cos(tube);
    return Eigen::Vector3d(ring_m * std::cos(around), ring_m * std::sin(around), minor_m * (1.0 + std::sin(tube)));
  });
}

}  // namespace tessella::examples_internal
