#include "examples/internal/shape_builders.h"

namespace tessella::examples_internal {

Eigen::MatrixX3i ring_disk_faces(int sides, int rings) {
  Eigen::MatrixX3i F(sides * rings * rings, 3);
  int f = 0;
  for (int k = 1; k <= rings; ++k) {
    const auto outer = [&](int s, int t) { return ring_disk_offset(sides, k) + (s * k + t) % (sides * k); };
    const auto inner = [&](int s, int t) {
      return k == 1 ? 0 : ring_disk_offset(sides, k - 1) + (s * (k - 1) + t) % (sides * (k - 1));
    };
    for (int s = 0; s < sides; ++s) {
      // Per sector, ring k has k segments and ring k−1 has k−1: k triangles point inward, k−1 outward.
      for (int t = 0; t < k; ++t) F.row(f++) << outer(s, t), outer(s, t + 1), inner(s, t);
      for (int t = 0; t + 1 < k; ++t) F.row(f++) << inner(s, t), outer(s, t + 1), inner(s, t + 1);
    }
  }
  return F;
}

Mesh parametric_grid(const GridOptions& options, const std::function<Eigen::Vector3d(double u, double v)>& p) {
  const int columns = options.periodic_u ? options.nu : options.nu + 1;
  const int rows = options.periodic_v ? options.nv : options.nv + 1;
  Mesh mesh;
  mesh.V.resize(columns * rows, 3);
  for (int i = 0; i < columns; ++i)
    for (int j = 0; j < rows; ++j)
      mesh.V.row(i * rows + j) = p(static_cast<double>(i) / options.nu, static_cast<double>(j) / options.nv);
  const auto index = [&](int i, int j) { return (i % columns) * rows + (j % rows); };
  mesh.F.resize(2 * options.nu * options.nv, 3);
  int f = 0;
  for (int i = 0; i < options.nu; ++i)
    for (int j = 0; j < options.nv; ++j) {
      // Corners counter-clockwise in the (u, v) plane, so normals follow ∂p/∂u × ∂p/∂v.
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      if (options.alternate_diagonals && (i + j) % 2 == 1) {
        mesh.F.row(f++) << a, b, d;
        mesh.F.row(f++) << b, c, d;
      } else {
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << a, c, d;
      }
    }
  return mesh;
}

}  // namespace tessella::examples_internal
