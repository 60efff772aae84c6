#include "tests/support/skew_shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace tessella::testing {
namespace {

// Grid of (nx+1) × (ny+1) vertices at positions `at(i, j)`, cells cut along the (i,j)–(i+1,j+1)
// diagonal, counter-clockwise when the map is orientation preserving.
template <typename At>
Mesh grid_mesh(int nx, int ny, At at) {
  Mesh mesh;
  mesh.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.V.row(j * (nx + 1) + i) = at(i, j).transpose();
  mesh.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      mesh.F.row(f++) << a, b, c;
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

// Closest point on triangle abc to x (Ericson, Real-Time Collision Detection, §5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

}  // namespace

Mesh lattice_grid(int nx, int ny, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return grid_mesh(nx, ny, [&](int i, int j) {
    const Eigen::Vector2d xy = i * a + j * b;
    return Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  });
}

Mesh equilateral_grid(int nx, int ny) {
  // With b at 120° to a, the cut diagonal a + b has unit length too.
  return lattice_grid(nx, ny, {1.0, 0.0}, {-0.5, std::sqrt(3.0) / 2.0});
}

Mesh height_grid(const HeightGridOptions& options) {
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = options.cells;
  const double cell = options.size / n;
  return grid_mesh(n, n, [&](int i, int j) {
    double x = -0.5 * options.size + i * cell, y = -0.5 * options.size + j * cell;
    const bool on_x_side = i == 0 || i == n, on_y_side = j == 0 || j == n;
    const double dx = options.jitter * cell * unit(random),
                 dy = options.jitter * cell * unit(random);
    if (!on_x_side && !on_y_side) {
      x += dx;
      y += dy;
    } else if (options.jitter_boundary && on_x_side != on_y_side) {
      if (on_x_side)
        y += dy;
      else
        x += dx;
    }
    return Eigen::Vector3d(x, y, options.height(x, y));
  });
}

Mesh jittered_torus(int n_major, int n_minor, double major, double minor, double jitter,
                    unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Mesh mesh;
  mesh.V.resize(n_major * n_minor, 3);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double u = 2 * M_PI * (i + jitter * unit(random)) / n_major;
      const double v = 2 * M_PI * (j + jitter * unit(random)) / n_minor;
      mesh.V.row(i * n_minor + j) << (major + minor * std::cos(v)) * std::cos(u),
          (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v);
    }
  mesh.F.resize(2 * n_major * n_minor, 3);
  int f = 0;
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const int a = i * n_minor + j, b = ((i + 1) % n_major) * n_minor + j;
      const int c = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor,
                d = i * n_minor + (j + 1) % n_minor;
      // d(position)/du × d(position)/dv points outward for this parametrisation.
      mesh.F.row(f++) << a, b, c;
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

Eigen::Matrix3d random_rotation(unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  return q.normalized().toRotationMatrix();
}

Mesh moved(const Mesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double scale,
           bool mirror) {
  Mesh result = mesh;
  for (int v = 0; v < mesh.V.rows(); ++v) {
    Eigen::Vector3d x = mesh.V.row(v).transpose();
    if (mirror) x.x() = -x.x();
    result.V.row(v) = (scale * (R * x) + t).transpose();
  }
  if (mirror) result.F.col(1).swap(result.F.col(2));
  return result;
}

double brute_force_distance(const Mesh& mesh, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d closest = closest_on_triangle(
        x, mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)));
    best = std::min(best, (closest - x).squaredNorm());
  }
  return std::sqrt(best);
}

}  // namespace tessella::testing
