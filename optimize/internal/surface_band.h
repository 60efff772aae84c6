#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/internal/feature_curves.h"
#include "optimize/internal/poisson_system.h"
#include "optimize/internal/surface_oracle.h"

namespace tessella::internal {

/// The surface tolerance as a constraint of the global solve (an active set, as in projected
/// local/global solvers): every vertex must stay within `half_width` of the input surface, every
/// vertex of a feature curve (the boundary and the creases, feature_curves.h) within it of the
/// input curves, and the curves' corners where they are. Sliding along the surface or along a
/// curve is free: only the distance to the closest point (for a curve, the offset across it) is
/// bounded. A vertex whose distance reaches
/// `hold_share` × half_width is held at that distance by a stiff spring along the direction to its
/// closest point (the surface normal there, except at creases and edges) for the next solve;
/// once the solve pulls it back inside it is free again. The margin between the held offset and
/// the tolerance absorbs what one step can overshoot. With half_width = 0 (no surface tolerance)
/// nothing is held and curve vertices keep the common β of today's loop.
struct SurfaceBandOptions {
  double half_width = 0.0;        ///< unit-diagonal frame; 0: no band
  double hold_share = 0.9;        ///< offsets are held at this share of the half-width
  double hold_weight = 100.0;     ///< γ of a held vertex (the Laplacian's diagonal is ~4)
  double pin_weight = 1e4;        ///< κ of a curve corner
  /// Sliding along the surface is free until some face, seen along its input normal, keeps less
  /// than `fold_share` of its input area (it is folding over); from then on every vertex stays
  /// within `slide_share` × the mean length of its input edges of its input position (0: never
  /// limited). Measured: the groined vault of Xochimilco folded 9 panels without the limit and
  /// meets ε with it; shells that never fold are unchanged.
  double fold_share = 0.1;
  double slide_share = 0.5;
  /// A face counts as turned over when a corner has crossed its opposite edge by more than this
  /// (unit frame; the loop passes ε: less overlaps within the joint tolerance). Faces no taller
  /// than ten of it (slivers, panels hardly larger than ε) do not trigger the limit: they turn
  /// over at moves within the tolerance.
  double fold_depth = 0.0;
};

class SurfaceBand {
 public:
  /// `curves` are those the oracle answers boundary queries for (its curve_edges); their vertices
  /// are held across them and, with a band, their corners pinned. `oracle_on_other_surface`: the
  /// oracle answers for a design other than `reference` (HeldSurface), so the first closest-point
  /// hints are found on it rather than taken from the reference's own faces.
  SurfaceBand(const Mesh& reference, const FeatureCurves& curves, const SurfaceOracle& oracle,
              const SurfaceBandOptions& options, bool oracle_on_other_surface = false);

  bool enabled() const { return options_.half_width > 0; }
  /// Closest points of every vertex of V (#V × 3, unit frame) on the input and, for boundary
  /// vertices, on the input boundary; hints from the last call keep it cheap and deterministic.
  void measure(const Eigen::MatrixX3d& V);

  /// Moves every vertex farther than the half-width from the input (or from the input boundary,
  /// for boundary vertices) back onto the band's edge, and pins the corners: a solve may overshoot
  /// the band with vertices that were free when it began. Measures V first (as measure()).
  void project(Eigen::MatrixX3d& V);

  /// Per vertex: distance to the input surface at the last measure(); for boundary vertices the
  /// larger of that and the distance to the input boundary curve.
  const std::vector<double>& vertex_distance() const { return distance_; }
  double max_vertex_distance() const;
  /// Faces of V turned over against their input orientation by more than the fold depth (a corner
  /// past its opposite edge by more); 0 without a band.
  int folded_faces(const Eigen::MatrixX3d& V) const;
  /// Σ γ (offset beyond the held share)² over vertices and boundary vertices: the band's share of
  /// the loop's energy.
  double excess_energy() const;

  /// The solve's terms for the band: holds (held vertices, pinned corners) and, per boundary
  /// vertex, its target point, curve direction and β (`beta` where it is inside the band).
  void terms(double beta, std::vector<PoissonSystem::Terms::Hold>& holds, Eigen::MatrixX3d& boundary_points,
             Eigen::MatrixX3d& boundary_directions, std::vector<double>& boundary_weights) const;

  const std::vector<int>& boundary_vertices() const { return boundary_vertices_; }
  const std::vector<int>& corners() const { return corners_; }

 private:
  void limit_slides(Eigen::MatrixX3d& V);
  bool is_folding(const Eigen::MatrixX3d& V) const;
  double crossing(const Eigen::MatrixX3d& V, int f) const;
  void measure_vertex(const Eigen::MatrixX3d& V, int v);
  void measure_boundary_vertex(const Eigen::MatrixX3d& V, int i);

  const Mesh& reference_;
  const SurfaceOracle& oracle_;
  SurfaceBandOptions options_;
  std::vector<int> boundary_vertices_, corners_;
  std::vector<int> foot_face_;
  std::vector<char> is_used_;     // referenced by a face (isolated vertices are never measured)
  Eigen::MatrixX3d foot_point_, foot_normal_;  // x, and the unit direction from x to p (the hold's)
  std::vector<double> slide_limit_;  // per vertex: how far it may move from its input position; empty: free
  Eigen::MatrixX3d input_area_normal_;  // per face: (p1 − p0) × (p2 − p0) of the input
  std::vector<char> is_small_;           // per face: input altitude within ten fold depths
  std::vector<double> offset_;    // distance |p − x| to the closest point x
  std::vector<double> distance_;  // as vertex_distance()
  Eigen::MatrixX3d boundary_point_, boundary_direction_, boundary_offset_;  // per boundary vertex
  Eigen::MatrixX3d measured_;     // the positions project() left measured (empty: none)
};

}  // namespace tessella::internal
