#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/internal/feature_curves.h"
#include "optimize/internal/poisson_system.h"
#include "optimize/internal/surface_band.h"
#include "optimize/internal/surface_oracle.h"
#include "optimize/panelization.h"
#include "optimize/rationalize.h"

namespace tessella::internal {

/// The input in the rationalize loop's frame: centred on its bounding box and scaled to unit
/// diagonal, so that the loop's weights and thresholds do not depend on the model's size or units.
struct UnitFrame {
  Mesh reference;                                    ///< the input, unit frame
  double diagonal = 1.0;                             ///< the input's bounding-box diagonal, model units
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< its bounding box's centre, model units
  double epsilon = 0.0;                              ///< ε, unit frame
  double surface_tolerance = 0.0;                    ///< unit frame; 0: none
};

/// The frame of `input` with ε and the surface tolerance of `options`.
UnitFrame unit_frame(const Mesh& input, const RationalizeOptions& options);

/// `mesh` (model units) in `frame`: centred and scaled as the frame's input was.
Mesh in_frame(const UnitFrame& frame, const Mesh& mesh);

/// What the loop holds its iterates to: the input's boundary and, with a surface tolerance, its
/// creases (feature_curves), closest points on the input, and the surface band of docs/design.md
/// §3.3 — or, given a design (HeldDesign, optimize/rationalize.h), closest points on the design and
/// its curves, the input's boundary and those of its creases that lie on the design's curves. Not
/// movable: the oracle and the band keep pointers to the curves, to `reference` and to the design,
/// which must outlive it.
struct HeldSurface {
  struct Design {
    const Mesh* mesh = nullptr;  ///< unit frame; nullptr: the reference is its own surface
    const Topology* topology = nullptr;
  };
  /// `crease_angle_deg` ≥ 180: no creases; `half_width` 0: no band; `fold_depth` as
  /// SurfaceBandOptions::fold_depth.
  HeldSurface(const Mesh& reference, const Topology& topology, const Design& design, double crease_angle_deg,
              double half_width, double fold_depth);
  HeldSurface(const HeldSurface&) = delete;
  HeldSurface& operator=(const HeldSurface&) = delete;

  bool held_to_design = false;  ///< the oracle answers for a design, not for the reference
  FeatureCurves surface_curves;  ///< the curves the oracle answers boundary queries for
  std::unique_ptr<SurfaceOracle> oracle;
  FeatureCurves curves;  ///< the reference's curves the band holds to them
  std::unique_ptr<SurfaceBand> band;
  std::vector<int> boundary_vertices;  ///< the band's
};

/// The loop's global step (docs/design.md §3.2): the fairness rotation of each placed panel towards
/// the input normal, the closest points of the face centroids (hinted by their last answers), and
/// one Poisson solve for the vertices. Keeps the solve's factors and the hints between steps.
class GlobalStep {
 public:
  struct Options {
    double fairness = 0.1;  ///< RationalizeOptions::fairness
    GradientWeights gradient_weights = GradientWeights::uniform;
  };
  /// `reference` (unit frame) and `surface` must outlive the step.
  GlobalStep(const Mesh& reference, const HeldSurface& surface, const Options& options);

  /// Moves `current` towards `panels` (#F placed panels) with proximity weights α and β; each
  /// face's edges weigh times `face_weight[f]` when given (Lawson's polish). Returns E at the
  /// iterate, before the solve: α's term plus `distance_sum` (Σ D of the classes), unit frame.
  double take(Mesh& current, const Panelization& panels, double alpha, double beta, double distance_sum,
              const std::vector<double>* face_weight, IterationTimings& timings);

  int solver_iterations() const { return system_.solver_iterations(); }
  /// Per face: the reference face of its centroid's last closest point (at first the face itself).
  const std::vector<int>& foot_faces() const { return foot_face_; }

 private:
  Eigen::MatrixX3d edge_weights(const Panelization& panels, const std::vector<double>* face_weight) const;
  Eigen::MatrixX3d base_edge_weights(const Panelization& panels) const;

  const HeldSurface& surface_;
  Options options_;
  PoissonSystem system_;
  std::vector<int> foot_face_;   // per face: the reference face of its last closest point
  Eigen::MatrixX3d foot_point_;  // …and that point (at first the face's own centroid)
};

/// Measures `result.panels` (unit frame) exactly — closest points of every vertex and panel
/// corner on the input (hinted by `foot_faces`), boundary vertices to the input boundary, joint
/// and corner deviations, folded faces — fills the result's deviations and verdicts in model
/// units, and moves the panels back to model units.
void measure_result(RationalizeResult& result, const UnitFrame& frame, const HeldSurface& surface,
                    const std::vector<int>& foot_faces, const Topology& topology);

}  // namespace tessella::internal
