#pragma once
// Test shapes for the skew energy and skew fairing: regular grids with known zero energy, jittered
// grids lifted onto a height field, a jittered closed torus, and rigid motions.
#include <Eigen/Core>
#include <functional>

#include "core/mesh.h"

namespace tessella::testing {

/// nx × ny cells spanned by the planar vectors a and b (z = 0), each cell cut along the same
/// diagonal: every triangle is a translate of one of two triangles, and each interior edge joins
/// a pair forming a parallelogram (zero skew energy under the rotation mapping).
Mesh lattice_grid(int nx, int ny, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// lattice_grid with unit equilateral triangles (zero energy under every mapping).
Mesh equilateral_grid(int nx, int ny);

struct HeightGridOptions {
  int cells = 8;  ///< cells per side of the square [−size/2, size/2]²
  double size = 2.0;
  double jitter = 0.3;          ///< interior vertices moved by up to this share of a cell
  bool jitter_boundary = true;  ///< boundary vertices slide along their side (corners stay)
  unsigned seed = 1;
  std::function<double(double, double)> height = [](double, double) { return 0.0; };
};

/// A square grid with jittered vertices, lifted onto z = height(x, y); faces oriented +z.
Mesh height_grid(const HeightGridOptions& options);

/// A closed torus (radii major, minor) of 2 × n_major × n_minor triangles with its grid vertices
/// jittered by up to `jitter` of a cell in parameter space; outward orientation.
Mesh jittered_torus(int n_major, int n_minor, double major, double minor, double jitter,
                    unsigned seed);

/// A proper rotation drawn from `seed` (deterministic).
Eigen::Matrix3d random_rotation(unsigned seed);

/// x ↦ scale · R x + t for every vertex (mirrored through the x = 0 plane first when `mirror`;
/// then the faces are reversed so the orientation stays consistent).
Mesh moved(const Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double scale,
           bool mirror = false);

/// Distance from x to the closest point of any face of mesh, by brute force over all faces.
double brute_force_distance(const Mesh& mesh, const Eigen::Vector3d& x);

}  // namespace tessella::testing
