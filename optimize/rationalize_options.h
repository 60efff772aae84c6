#pragma once
#include <functional>

#include "core/units.h"

namespace tessella {

enum class RationalizeMode {
  incremental,  ///< start with `types` classes, add one where the worst joints are whenever progress stalls
  fixed,        ///< cluster into `types` classes once and never add
};

/// How the edges of each triangle weigh in the gradient-matching term (docs/design.md §3.2).
enum class GradientWeights {
  cotangent,  ///< ½ cot of the opposite angle of the target triangle: A|∇P − ∇Ĉ|², the seed's form
  uniform,    ///< ⅓ per edge: the term then equals the summed squared corner deviation Σ D
};

/// Timings of one iteration, seconds.
struct IterationTimings {
  double assignment = 0, canonical_fit = 0, placement = 0, closest_points = 0, assembly = 0, factorisation = 0,
         solve = 0;
};

/// One iteration of the loop as the progress callback (RationalizeOptions::on_iteration) and
/// RationalizeResult::history see it.
struct IterationStats {
  int iteration = 0;
  int types = 0;
  double max_joint_dev = 0.0;   ///< model units
  double mean_joint_dev = 0.0;  ///< model units
  double energy = 0.0;          ///< E of docs/design.md §3.2 at the iterate, in the unit-diagonal frame
  double seconds = 0.0;         ///< this iteration's wall time
  int solver_iterations = 0;    ///< conjugate-gradient steps of the global solve (0 when none)
  bool merging = false;         ///< an attempt with one class fewer than the last count that met ε
  double surface_dev_max = 0.0; ///< vertices' largest distance to the input (model units), measured each iteration
  bool accelerated = false;     ///< the iterate came from Anderson acceleration (and was kept)
  bool polishing = false;       ///< a stalled merge attempt: this iteration's step had Lawson's weights
  IterationTimings timings;
};

/// What rationalize() does. The defaults are the ones users get: the CLI, the Python binding and
/// the stubs read them from `RationalizeOptions{}`; check_rationalize_options gives the ranges.
struct RationalizeOptions {
  Tolerance tolerance = {};               ///< ε on the max joint deviation (default 0.05 % of the diagonal)
  RationalizeMode mode = RationalizeMode::incremental;
  int types = 1;                          ///< fixed: the class count; incremental: the starting count
  int max_types = 64;                     ///< incremental never goes past this
  bool allow_mirror = true;               ///< false: panels keep their front face outward
  double fairness = 0.1;                  ///< share of the normal-alignment rotation (docs/design.md §3.2); 0 turns it off
  double alpha = 0.001;                   ///< surface proximity weight (unit-diagonal frame)
  double beta = 0.01;                     ///< boundary proximity weight
  GradientWeights gradient_weights = GradientWeights::uniform;
  int max_iterations = 10000;
  int stall_iterations = 6;               ///< iterations without 1 % gain before a class is added
  double custom_share = 0.0;              ///< up to this share of panels may stay unique (custom panels)
  bool minimize_types = false;            ///< search for the least class count that meets ε
  /// Incremental mode: once ε is met, remove the cheapest class and iterate on; repeat while ε is
  /// met again before progress stalls (the last count that met it is returned).
  bool merge_types = true;
  /// Merging may take this many times the iterations growth took (and at least 50): more finds
  /// fewer classes, slowly (the same attempts in the same order, continued).
  double merge_budget = 1.0;
  /// The surface tolerance: every vertex and panel corner within this distance of the input
  /// surface, every boundary vertex within it of the input boundary curve, the boundary's corners
  /// where they are; sliding along the surface is free. A constraint of the global solve (a band
  /// held by an active set, docs/design.md §3.3), and part of `met_tolerance`'s test. value 0: none,
  /// the surface moves as the proximity weights let it (the seed's behaviour).
  Tolerance surface_tolerance = {0.0, false};
  /// With a surface tolerance: interior edges whose faces meet at more than this angle are creases,
  /// held like the boundary (vertices stay on them, their ends and turns stay put), so that no
  /// vertex slides over a fold of the design. ≥ 180: none.
  double crease_angle_deg = 30.0;
  /// Anderson acceleration of the loop's fixed-point iteration (Peng et al. 2018), safeguarded by
  /// the loop's energy. Off by default: measured on the roofs and shells it ended with more classes
  /// and more time than the plain alternation (README, Real tolerances; docs/design.md §3.4).
  bool accelerate = false;
  /// Incremental runs from one class: when the input's own triangles repeat (a design drawn with
  /// symmetry or repeated bays), first cluster the unmoved input; if that meets ε with few classes,
  /// merge from there, and keep the plain loop's result only when it needs fewer classes; then
  /// grow from k-means starts below the design's count, keeping whichever run meets both
  /// tolerances with the fewest classes (docs/design.md §3.2).
  bool start_from_design_classes = true;
  std::function<void(const IterationStats&)> on_iteration = {};  ///< progress; called once per iteration
  /// Asked once per iteration, after the first: true ends the run there with the best iterate so far
  /// (RationalizeResult::stopped), e.g. when a user interrupts it from a progress callback.
  std::function<bool()> stop_requested = {};
};

/// The ranges check_rationalize_options accepts, for front ends that check their own flags first.
/// Counts are also bounded above by the input's face count.
struct RationalizeLimits {
  static constexpr int min_types = 1;                 ///< types and max_types: at least this, at most #F
  static constexpr double min_fairness = 0.0;         ///< fairness in [min_fairness, max_fairness]
  static constexpr double max_fairness = 1.0;
  static constexpr double min_custom_share = 0.0;     ///< custom_share in [min_custom_share, max_custom_share)
  static constexpr double max_custom_share = 1.0;
  static constexpr double min_weight = 0.0;           ///< alpha and beta: finite and at least this
  static constexpr double min_merge_budget = 0.0;     ///< merge_budget: finite and at least this
  static constexpr double min_surface_tolerance = 0.0;  ///< surface_tolerance.value: finite and at least this
  static constexpr double min_crease_angle_deg = 0.0;   ///< crease_angle_deg: above this (exclusive)
};

/// Checks `options` for an input of `face_count` faces, in the order of the fields; the message
/// names the field (RationalizeOptions::types …). Throws InvalidInput for types or max_types
/// outside [1, face_count], max_types below types (incremental), a tolerance that is not
/// positive, and any other field outside RationalizeLimits (NaN included).
void check_rationalize_options(const RationalizeOptions& options, int face_count);

}  // namespace tessella
