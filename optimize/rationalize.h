#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "optimize/panelization.h"
#include "optimize/place_panels.h"

namespace tessella {

enum class RationalizeMode {
  incremental,  ///< start with `types` classes, add one where the worst joints are whenever progress stalls
  fixed,        ///< cluster into `types` classes once and never add
};

/// How the edges of each triangle weigh in the gradient-matching term (docs/design.md (first design §3.4)).
enum class GradientWeights {
  cotangent,  ///< ½ cot of the opposite angle of the target triangle: A|∇P − ∇Ĉ|², the seed's form
  uniform,    ///< ⅓ per edge: the term then equals the summed squared corner deviation Σ D
};

/// Timings of one iteration, seconds.
struct IterationTimings {
  double assignment = 0, canonical_fit = 0, placement = 0, closest_points = 0, assembly = 0, factorisation = 0,
         solve = 0;
};

struct IterationStats {
  int iteration = 0;
  int types = 0;
  double max_joint_dev = 0.0;   ///< model units
  double mean_joint_dev = 0.0;  ///< model units
  double energy = 0.0;          ///< E of §3.4 at the iterate, in the unit-diagonal frame
  double seconds = 0.0;         ///< this iteration's wall time
  int solver_iterations = 0;    ///< conjugate-gradient steps of the global solve (0 when none)
  bool merging = false;         ///< an attempt with one class fewer than the last count that met ε
  double surface_dev_max = 0.0; ///< vertices' largest distance to the input (model units), measured each iteration
  bool accelerated = false;     ///< the iterate came from Anderson acceleration (and was kept)
  bool polishing = false;       ///< a stalled merge attempt: this iteration's step had Lawson's weights
  IterationTimings timings;
};

struct RationalizeOptions {
  Tolerance tolerance = {};               ///< ε on the max joint deviation (default 0.05 % of the diagonal)
  RationalizeMode mode = RationalizeMode::incremental;
  int types = 1;                          ///< fixed: the class count; incremental: the starting count
  int max_types = 64;                     ///< incremental never goes past this
  bool allow_mirror = true;               ///< false: panels keep their front face outward
  double fairness = 0.1;                  ///< share of the normal-alignment rotation (§3.4); 0 turns it off
  double alpha = 0.001;                   ///< surface proximity weight (unit-diagonal frame)
  double beta = 0.01;                     ///< boundary proximity weight
  double weight_decay = 0.7;              ///< α, β shrink by this each time a class is added…
  double min_weight_share = 0.1;          ///< …down to this share of their start
  GradientWeights gradient_weights = GradientWeights::uniform;
  int max_iterations = 2000;
  int stall_iterations = 6;               ///< iterations without 1 % gain before a class is added
  /// A stall adds this share of the current class count at once (at least one), at the worst
  /// joints away from each other: fewer iterations, usually more classes left for merging.
  double growth_share = 0.0;
  double custom_share = 0.0;              ///< up to this share of panels may stay unique (custom panels)
  bool minimize_types = false;            ///< search for the least class count that meets ε
  /// Incremental mode: once ε is met, remove the cheapest class and iterate on; repeat while ε is
  /// met again before progress stalls (the last count that met it is returned).
  bool merge_types = true;
  /// Merging may take this many times the iterations growth took (and at least 50): more finds
  /// fewer classes, slowly (the same attempts in the same order, continued).
  double merge_budget = 1.0;
  /// A merge attempt that stalls within 1.5 ε goes on, once, with Lawson's minimax weights on the
  /// faces before the next candidate is tried: least squares does not minimise the worst joint, and
  /// the attempts stall just above ε (docs/design.md §3.2). false: the next candidate at once.
  bool polish_stalled_attempts = true;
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
  /// merge from there, and keep the plain loop's result only when it needs fewer classes
  /// (docs/design.md §3.2).
  bool start_from_design_classes = true;
  /// …and, on such a design, also grow from this many k-means starts of the unmoved input below
  /// its count (0.4, 0.5, 0.6 of it), keeping whichever run meets both tolerances with the fewest
  /// classes: the loop's class count is chaotic in its start, and the design path's merging
  /// saturates (docs/design.md §3.2). 0 turns the restarts off.
  int design_restarts = 3;
  int anderson_depth = 5;                 ///< residuals kept by the acceleration
  std::function<void(const IterationStats&)> on_iteration = {};  ///< progress; called once per iteration
  /// Asked once per iteration, after the first: true ends the run there with the best iterate so far
  /// (RationalizeResult::stopped), e.g. when a user interrupts it from a progress callback.
  std::function<bool()> stop_requested = {};
};

struct RationalizeResult {
  Panelization panels;                 ///< the best iterate (within the surface tolerance first, then the lowest max joint deviation)
  std::vector<IterationStats> history;
  bool met_tolerance = false;          ///< every joint within ε (and, with a surface tolerance, the surface within it)
  bool met_joint_tolerance = false;    ///< every joint within ε
  bool met_surface_tolerance = true;   ///< the surface within its tolerance (true when there is none)
  double surface_tolerance_absolute = 0.0;  ///< model units; 0: none
  int iterations = 0;
  double seconds_total = 0.0;
  double tolerance_absolute = 0.0;     ///< ε in model units
  double diagonal = 0.0;               ///< input bounding-box diagonal, model units
  double max_joint_dev = 0.0, mean_joint_dev = 0.0;  ///< of the result, model units
  CornerDeviations corner_dev;         ///< of the result, model units
  double surface_dev_max = 0.0, surface_dev_mean = 0.0;  ///< result vertices and panel corners to the input
  double boundary_dev_max = 0.0;       ///< result boundary vertices to the input boundary curve
  std::vector<double> vertex_surface_dev;  ///< #V: each result vertex's distance to the input, model units
  /// With a surface tolerance: faces turned over against their input orientation by more than ε
  /// (a corner past its opposite edge by more: the panels overlap their neighbours beyond the joint
  /// tolerance); any makes met_surface_tolerance false.
  int folded_faces = 0;
  int custom_panels = 0;
  /// The iteration whose panels are returned: with merge_types, later iterations may be attempts
  /// with fewer classes that did not meet ε, and the history lists them too.
  int result_iteration = 0;
  double alpha_used = 0.0, beta_used = 0.0;  ///< the proximity weights of the returned run
  int class_types = 0;                 ///< types that are congruence classes (the rest are custom)
  /// The class count at which the unmoved input already met ε, when the returned run started from
  /// those classes; 0 when it grew from one class.
  int design_classes = 0;
  /// The k-means start (classes of the unmoved input) the returned run grew from, when a restart
  /// below the design's count won (design_restarts); 0 otherwise.
  int start_classes = 0;
  bool stopped = false;                ///< stop_requested ended the run early (the verdicts hold for the iterate returned)
  /// The caps the run had (its options' max_types and max_iterations), so that a caller can say
  /// which one ended a run that did not meet ε.
  int max_types = 0, max_iterations = 0;
  std::vector<std::string> warnings;
  /// Set by the front ends when the input was a new layout of the design (package/remeshed_run.h):
  /// "layout: remeshed at 1.5 m from INPUT", what their summaries say first. Empty otherwise.
  std::string layout_note;
};

/// The rationalize loop of docs/design.md (first design §3.5) (seed §III.C–D): recluster → refit canonicals → place →
/// fairness rotation → global Poisson solve, until every joint deviation ≤ ε or the caps are hit;
/// returns the best iterate either way. Works in a frame scaled to unit bounding-box diagonal;
/// reports in model units. The surface keeps the input's vertex and face order. Deterministic.
/// Throws InvalidInput for options out of range (types < 1 or > #F, max_types < types, …).
RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& options = {});

}  // namespace tessella
