#pragma once
#include <functional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "core/mesh.h"

// Private to examples/: the shape makers behind example_shapes() and the small builders they share.
namespace tessella::examples_internal {

Mesh make_dome();
Mesh make_barrel_vault();
Mesh make_hypar();
Mesh make_bump();
Mesh make_saddle();
Mesh make_wavy();
Mesh make_paraboloid();
Mesh algebraic_patch_draw(const std::string& name, unsigned seed);  // examples.h
Mesh make_torus();
Mesh make_genus3();

/// Faces of a polar "ring disk": an apex (vertex 0) and rings k = 1..rings, ring k holding
/// sides·k vertices numbered counter-clockwise from 1 + sides·k(k−1)/2. Each of the `sides`
/// sectors is a triangle subdivided at frequency `rings`, so there are sides·rings² faces, all
/// counter-clockwise seen from where the rings run counter-clockwise (outside / above).
Eigen::MatrixX3i ring_disk_faces(int sides, int rings);

/// First vertex index of ring k in a ring disk with `sides` sides (ring 0 is the apex).
inline int ring_disk_offset(int sides, int k) { return k == 0 ? 0 : 1 + sides * k * (k - 1) / 2; }

/// Quad grid p(u_i, v_j), i = 0..nu, j = 0..nv, each quad split into two triangles. Faces are
/// oriented so that their normal follows ∂p/∂u × ∂p/∂v. `periodic_u/v` identify the last column/row
/// with the first (no duplicate vertices); `alternate_diagonals` flips the diagonal in a checkerboard.
struct GridOptions {
  int nu = 1;
  int nv = 1;
  bool periodic_u = false;
  bool periodic_v = false;
  bool alternate_diagonals = false;
};
Mesh parametric_grid(const GridOptions& options, const std::function<Eigen::Vector3d(double u, double v)>& p);

/// A uniform draw in [0, 1) from the top 53 bits of one mt19937_64 output: unlike
/// std::uniform_real_distribution this is the same on every standard library.
inline double uniform01(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

}  // namespace tessella::examples_internal
