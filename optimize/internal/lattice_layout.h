#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "optimize/internal/feature_samples.h"
#include "optimize/internal/surface_oracle.h"

namespace tessella::internal {

/// A regular triangle lattice in the flattening: nodes origin + (i + offset.x) a + (j + offset.y) b
/// with |a| = |b| = spacing, a at `direction_rad` and b 60° from it.
struct LatticeFrame {
  double spacing = 1.0;                          ///< flat edge length, model units
  double direction_rad = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< in lattice steps, [0, 1)²
};

struct LatticeLayout {
  Mesh mesh;                         ///< on the design surface, oriented as the design
  std::vector<char> is_lattice_face; ///< #F: 1 for a whole lattice triangle, 0 for the strip along the curves
  std::vector<char> is_curve_vertex; ///< #V: 1 for a sample of a boundary or crease curve
  std::vector<int> input_vertex;     ///< #V: the design vertex a node is (curve corners), −1 otherwise
  Eigen::MatrixX2d uv;               ///< #V × 2: the nodes in the flattening
};

/// Lays the lattice over the flattened design and triangulates it with the feature curves
/// (docs/design.md §3.8): lattice nodes inside the design and at least `snap` × spacing from every
/// curve are kept; a node nearer to a curve (inside or out) moves onto it, at its closest point,
/// as a curve sample (samples half an edge apart at least, longer gaps split, corners kept). A
/// constrained Delaunay triangulation (CGAL) of the nodes, the samples' segments as constraints,
/// keeps the lattice's triangles whole away from the curves and the snapped rows in the lattice's
/// pattern along them. Faces inside the boundary (crossing creases) are kept; nodes are lifted onto
/// the design by their barycentric coordinates in the flat face that holds them, so they lie
/// exactly on it. `flat` is the flattened design (z = 0) and `flat_oracle` its closest points;
/// `edge_length` the 3D target edge the curves are sampled at; `links` pairs of curves sampled
/// alike. Throws InvalidInput when curve segments cross in the flattening.
LatticeLayout lay_out_lattice(const Mesh& design, const Mesh& flat, const SurfaceOracle& flat_oracle,
                              const std::vector<FeaturePolyline>& lines, const std::vector<LinkedLines>& links,
                              const LatticeFrame& frame, double edge_length, double snap);

}  // namespace tessella::internal
