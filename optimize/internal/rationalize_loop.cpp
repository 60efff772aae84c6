#include "optimize/internal/rationalize_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "optimize/cluster_triangles.h"
#include "optimize/internal/anderson.h"
#include "optimize/internal/design_classes.h"
#include "optimize/internal/lawson_weights.h"
#include "optimize/internal/loop_geometry.h"
#include "optimize/place_panels.h"

namespace tessella::internal {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// An iterate progresses when its progress measure is below this share of the best since the
// classes last changed: a 1 % gain (docs/design.md §3.2), so that a slow creep counts as a stall.
constexpr double kProgressShare = 0.99;
// An iterate outside the surface tolerance measures its progress this much above its largest joint
// deviation (unit frame, where every deviation is below 1): the band comes first.
constexpr double kOutsideSurfacePenalty = 1.0;
// At the caps (no class and no custom panel left to add) a stall does not end the run at once:
// the iterate gets this many stalls' worth of iterations without progress to settle at its count
// before the best iterate stands. Set with the first loop; no other value is recorded.
constexpr int kStallsAtCaps = 3;
// Adaptive k-means rounds per class while clustering the unmoved input to the starting count (as
// ClusterOptions::max_kmeans_iterations).
constexpr int kStartKmeansRounds = 50;
// k-means rounds after a class is added or removed: the assignment settles near the change, and
// every iteration assigns again anyway.
constexpr int kChangeKmeansRounds = 3;
// Procrustes steps of each iteration's refit: the canonicals move little from one iteration to
// the next, so a few steps from the last ones follow them. The refit that ranks merge candidates
// takes as many, so that a candidate is ranked by the fit the loop would give it.
constexpr int kRefitSteps = 4;
// A stall marks at most this share of the custom-panel budget (and at least one panel), so that
// custom panels go first where the fit is worst and the budget is not spent on one stall.
constexpr int kCustomBatchesPerBudget = 10;
// Each class added shrinks α and β by this factor, down to kMinWeightShare of the options' values:
// more classes can follow the surface more closely, and the pull to the input would hold them
// back. Both set with the first loop; no sweep of them is recorded (the options were dropped).
constexpr double kWeightDecay = 0.7;
constexpr double kMinWeightShare = 0.1;
// Residuals kept by the acceleration: Peng et al. 2018's default depth, m = 5.
constexpr int kAndersonDepth = 5;
// Merging may take options.merge_budget × the iterations growth took, and at least this many: each
// failed attempt costs a stall's worth of iterations, and most removable classes come early in
// that order.
constexpr int kMinMergeIterations = 50;
// A stalled attempt is polished when its best largest joint deviation is within this many ε: they
// stall at 1.0–1.1 ε (the membrane), and one far off would only spend the merge budget; a band of
// 1.1 ε moved the five converging inputs' total by ±4 classes (docs/design.md §3.2).
constexpr double kPolishBand = 1.5;
// The band's half-width: the surface tolerance less this many ε for the panel corners, which stand
// up to about a joint deviation off their vertices (docs/design.md §3.3)…
constexpr double kCornerMarginEpsilons = 1.5;
// …but at least this share of the tolerance, so that a coarse ε still leaves the vertices a band.
constexpr double kMinBandShare = 0.5;

// The band's half-width in the unit frame (0 without a surface tolerance).
double band_half_width(double surface_tolerance, double epsilon) {
  if (surface_tolerance <= 0) return 0.0;
  return std::max(kMinBandShare * surface_tolerance, surface_tolerance - kCornerMarginEpsilons * epsilon);
}

// How iterates rank: within the surface tolerance first, then by the largest joint deviation.
struct Rank {
  bool within_surface = false;
  double joint_max = kInfinity;
  bool better_than(const Rank& other) const {
    if (within_surface != other.within_surface) return within_surface;
    return joint_max < other.joint_max;
  }
};

// The local step at an iterate: classes assigned and refitted, panels placed, joints measured.
struct Evaluation {
  Panelization panels;
  JointDeviations joints;
  double merit = 0.0;           // Σ D + the band's excess: the energy the acceleration must not raise
  bool within_surface = true;   // every vertex and panel corner within the surface tolerance
};

// The best iterate of the current count (or of the whole run, when it is the one to beat) and how
// it ranks.
struct BestIterate {
  Panelization panels;
  int iteration = 0;
  Rank rank;
};

// Progress since the classes last changed: the least progress measure so far and the iterations
// since it last fell by 1 %.
struct StallCount {
  double best = kInfinity;
  int since_progress = 0;
};

// Panels that may stay unique (RationalizeOptions::custom_share): marked on growth's stalls before
// any class is added.
struct CustomPanels {
  std::vector<char> is_custom;  // per face
  int budget = 0, count = 0;
};

// Anderson acceleration of the loop's map with Peng et al.'s safeguard (docs/design.md §3.4). Its
// history starts afresh whenever the map changes (reset); `is_accelerated` says whether the current
// iterate was extrapolated, `plain_step` is the step it was extrapolated from.
struct Acceleration {
  explicit Acceleration(bool enabled) : is_enabled(enabled) {}

  void reset() {
    anderson.reset();
    last_merit = kInfinity;
  }

  // After the plain step from `before` to `current`: extrapolates `current` from the history, and
  // keeps the plain result for the safeguard.
  void extrapolate(const Eigen::MatrixX3d& before, Mesh& current) {
    is_accelerated = false;
    if (!is_enabled) return;
    plain_step = current.V;
    const Eigen::Index n = current.V.size();
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(before.data(), n);
    const Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(current.V.data(), n);
    const Eigen::VectorXd next = anderson.next(x, g);
    if (anderson.history_size() == 0) return;
    current.V = Eigen::Map<const Eigen::MatrixX3d>(next.data(), current.V.rows(), 3);
    is_accelerated = true;
  }

  bool is_enabled = false;
  AndersonAcceleration anderson{kAndersonDepth};
  Eigen::MatrixX3d plain_step;     // the last global step's own result, before acceleration
  bool is_accelerated = false;     // the current iterate came from the acceleration
  double last_merit = kInfinity;   // the merit of the last iterate accepted
};

// The last state that met ε while merging classes: where a failed attempt returns.
struct MergePoint {
  Panelization met;             // the panels that met ε
  int met_iteration = 0;        // …and the iteration that placed them
  // The classes and vertices then. α and β need no saving: no class is added once merging has
  // begun (a stalled attempt returns here instead), so they no longer decay.
  CongruenceClasses classes;
  Eigen::MatrixX3d vertices;
  std::vector<int> candidates;  // classes to try removing, least misfit first
  int tried = 0;                // how many of them have been tried from this point
};

// The loop's phase. after_met and after_not_met are the one place that moves it:
//   growing   ─ε met──────────▶ merging: this state saved, its first candidate class removed
//                               (finished when merging is off, or nothing is left to remove)
//   growing   ─stall──────────▶ growing: custom panels, else a class, added at the worst joint
//                               (finished kStallsAtCaps stalls after the caps were reached)
//   merging   ─ε met──────────▶ merging: this state saved instead, its first candidate removed
//   merging   ─stall near ε───▶ polishing: Lawson's weights on the faces, once per attempt
//   merging   ─stall──────────▶ merging: the next candidate, from the saved state
//                               (finished when the candidates or the budget run out: the saved
//                               state stands)
//   polishing ─ε met / stall──▶ as from merging, but never polishing twice
// The iteration cap or a stop request during an attempt: the saved state stands.
enum class Phase { growing, merging, polishing, finished };

// What follows an evaluated iterate: a global step; a global step after the classes changed (the
// acceleration and the stall count start afresh, the best iterate stays the one to beat); a new
// merge attempt from the saved state, evaluated before any step; or the end of the run.
enum class Next { step, step_after_change, new_attempt, finish };

// Marks `worst` and then the faces fitting their class worst as custom panels: at most `batch`
// more, never more than `room` in all. Returns how many were marked.
int mark_custom_faces(const std::vector<double>& distance, int worst, int batch, int room, std::vector<char>& is_custom) {
  const int face_count = static_cast<int>(distance.size());
  if (room <= 0) return 0;
  std::vector<int> order(face_count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return distance[x] > distance[y]; });
  int marked = 0;
  if (!is_custom[worst] && marked < room) is_custom[worst] = 1, ++marked;
  for (int i = 0; i < face_count && marked < room && i < batch; ++i)
    if (!is_custom[order[i]]) is_custom[order[i]] = 1, ++marked;
  return marked;
}

// One run of the loop at a fixed configuration; class_count_search runs it for its starts.
class Loop {
 public:
  Loop(const Mesh& input, const Topology& topology, const RationalizeOptions& options, const LoopTuning& tuning,
       const HeldDesign* design)
      : options_(options),
        tuning_(tuning),
        topology_(topology),
        frame_(unit_frame(input, options)),
        design_(design ? in_frame(frame_, design->mesh) : Mesh{}),
        // Creases are held only with a surface tolerance: without one the surface moves freely, as in the seed.
        surface_(frame_.reference, topology, design ? HeldSurface::Design{&design_, &design->topology} : HeldSurface::Design{},
                 frame_.surface_tolerance > 0 ? options.crease_angle_deg : 180.0,
                 band_half_width(frame_.surface_tolerance, frame_.epsilon), frame_.epsilon),
        step_(frame_.reference, surface_, {.fairness = options.fairness, .gradient_weights = options.gradient_weights}),
        classes_(options.allow_mirror),
        acceleration_(options.accelerate) {}

  // Starts run() from the unmoved input's own classes when they meet ε with at most `max_classes`;
  // merging then removes what moving the surface allows. Returns that count, or 0 (no change).
  int start_from_design(int max_classes) {
    CongruenceClasses probe(options_.allow_mirror);
    const int count = cluster_unmoved_to_tolerance(probe, frame_.reference, topology_, frame_.epsilon, max_classes);
    if (count == 0) return 0;
    classes_ = std::move(probe);
    started_from_design_ = true;
    // Merging's budget: the iterations growth would have spent reaching this count, a class per
    // stall, each at least stall_iterations + 1 iterations after the last.
    merge_budget_base_ = count * (options_.stall_iterations + 1);
    return count;
  }

  RationalizeResult run() {
    const auto start = Clock::now();
    const int face_count = static_cast<int>(frame_.reference.F.rows());
    Mesh current = frame_.reference;
    classes_.set_surface(current);
    if (!started_from_design_) classes_.grow_to(options_.types, kStartKmeansRounds);
    custom_.is_custom.assign(face_count, 0);
    custom_.budget = static_cast<int>(std::floor(options_.custom_share * face_count));
    alpha_ = options_.alpha;
    beta_ = options_.beta;
    RationalizeResult result;

    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
      if (iteration > 1 && options_.stop_requested && options_.stop_requested()) {
        result.stopped = true;
        break;
      }
      const auto iteration_start = Clock::now();
      IterationStats stats;
      stats.iteration = iteration;
      stats.merging = in_merge_attempt();
      Evaluation now = evaluate_safeguarded(current, stats);
      if (phase_ == Phase::polishing) update_polish_weights(now.joints);
      const bool met = now.joints.max <= frame_.epsilon && now.within_surface;
      Panelization panels = std::move(now.panels);
      const Panelization& placed = keep_if_best(panels, Rank{now.within_surface, now.joints.max}, iteration);

      const double distance_here = classes_.total_distance();  // before a merge attempt changes the classes
      const Next next = met ? after_met(current, iteration) : after_not_met(now, current, iteration);
      if (next == Next::finish || next == Next::new_attempt) {
        stats.energy = distance_here;
        finish_iteration(stats, iteration_start, result);
        if (next == Next::finish) break;
        start_attempt_afresh();
        continue;  // the classes and the vertices were reset: evaluate again before stepping
      }
      if (next == Next::step_after_change) forget_progress();
      const Eigen::MatrixX3d before = current.V;
      stats.polishing = phase_ == Phase::polishing;
      const std::vector<double>* face_weight = phase_ == Phase::polishing ? &polish_weight_ : nullptr;
      stats.energy = step_.take(current, placed, alpha_, beta_, classes_.total_distance(), face_weight, stats.timings);
      stats.solver_iterations = step_.solver_iterations();
      acceleration_.extrapolate(before, current);
      surface_.band->project(current.V);
      finish_iteration(stats, iteration_start, result);
    }

    // The iteration budget ran out (or a stop was requested) during a merge attempt: the last count
    // that met ε stands.
    if (in_merge_attempt()) best_.panels = std::move(merge_->met), best_.iteration = merge_->met_iteration;
    result.panels = std::move(best_.panels);
    result.result_iteration = best_.iteration;
    result.seconds_total = seconds_since(start);
    result.custom_panels = custom_.count;
    result.class_types = static_cast<int>(result.panels.types.size()) - custom_.count;
    measure_result(result, frame_, surface_, step_.foot_faces(), topology_);
    return result;
  }

 private:
  // The local step, with the acceleration's safeguard: an accelerated iterate that raised the
  // energy, or left the surface tolerance (an extrapolated step may turn a face over), is replaced
  // by the plain step's. Fills the iteration's figures.
  Evaluation evaluate_safeguarded(Mesh& current, IterationStats& stats) {
    Evaluation now = evaluate(current, stats.timings);
    if (acceleration_.is_accelerated && (now.merit > acceleration_.last_merit || !now.within_surface)) {
      current.V = acceleration_.plain_step;
      now = evaluate(current, stats.timings);
      acceleration_.is_accelerated = false;
    }
    stats.accelerated = acceleration_.is_accelerated;
    acceleration_.last_merit = now.merit;
    stats.types = static_cast<int>(now.panels.types.size());
    stats.max_joint_dev = now.joints.max * frame_.diagonal;
    stats.mean_joint_dev = now.joints.mean * frame_.diagonal;
    stats.surface_dev_max = surface_.band->max_vertex_distance() * frame_.diagonal;
    return now;
  }

  Evaluation evaluate(const Mesh& current, IterationTimings& timings) {
    auto t = Clock::now();
    surface_.band->measure(current.V);
    timings.closest_points = seconds_since(t);
    t = Clock::now();
    classes_.set_surface(current, false);  // assign() recomputes the distances
    classes_.assign();
    timings.assignment = seconds_since(t);
    t = Clock::now();
    classes_.refit(kRefitSteps);
    timings.canonical_fit = seconds_since(t);
    t = Clock::now();
    Evaluation e;
    e.panels = place_panels(current, classes_);
    e.joints = joint_deviations(e.panels, topology_);
    timings.placement = seconds_since(t);
    e.merit = classes_.total_distance() + surface_.band->excess_energy();
    e.within_surface = surface_bound(current, e.panels) <= frame_.surface_tolerance || frame_.surface_tolerance <= 0;
    // A face turned over fails the surface tolerance at the end (measure_result): so it does here.
    if (e.within_surface) e.within_surface = surface_.band->folded_faces(current.V) == 0;  // 0 without a band
    return e;
  }

  // An upper bound of the largest distance of a vertex or panel corner to the input: each corner
  // is at most its distance to its vertex farther than that vertex (unit frame).
  double surface_bound(const Mesh& current, const Panelization& panels) const {
    if (frame_.surface_tolerance <= 0) return 0.0;
    const std::vector<double>& distance = surface_.band->vertex_distance();
    double bound = 0.0;
    for (int f = 0; f < current.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = current.F(f, k);
        const double corner = (panels.panel_corners.block<1, 3>(f, 3 * k) - current.V.row(v)).norm();
        bound = std::max(bound, distance[v] + corner);
      }
    return bound;
  }

  // Keeps `panels` as the best iterate when they rank better (moved, not copied: #F × 9 corners per
  // iteration); returns the panels the global step should target.
  const Panelization& keep_if_best(Panelization& panels, const Rank& rank, int iteration) {
    if (!rank.better_than(best_.rank) && !best_.panels.types.empty()) return panels;
    best_.rank = rank;
    best_.panels = std::move(panels);
    best_.iteration = iteration;
    return best_.panels;
  }

  // ε holds, in any phase. Merging: try one class fewer, from here. The classes grew one at a time
  // where joints stalled, and the surface has moved since: some are no longer needed.
  Next after_met(Mesh& current, int iteration) {
    if (!may_merge()) return finish();  // this iterate, the best, stands
    if (growth_iterations_ == 0) growth_iterations_ = iteration;
    if (merge_budget_base_ == 0) merge_budget_base_ = iteration;
    save_merge_point(current);
    if (try_next_merge(current, iteration)) return Next::new_attempt;
    best_.panels = std::move(merge_->met);
    return finish();
  }

  // ε does not hold: step on while the iterates progress by 1 %. On a stall, growth adds custom
  // panels or a class where the worst joint is; a merge attempt is polished once if it stalled
  // near ε, and otherwise gives way to the next candidate.
  Next after_not_met(const Evaluation& now, Mesh& current, int iteration) {
    const double progress = now.within_surface ? now.joints.max : now.joints.max + kOutsideSurfacePenalty;
    if (progress < stall_.best * kProgressShare) {
      stall_.best = progress;
      stall_.since_progress = 0;
      return Next::step;
    }
    if (++stall_.since_progress < options_.stall_iterations) return Next::step;
    if (phase_ == Phase::growing) return grow_after_stall(now.joints);
    if (phase_ == Phase::merging && start_polish(now)) return Next::step;
    // The attempt with one class fewer stalled short of ε: back to the last count that met it, and
    // try removing the next class in line, until the candidates or the budget run out.
    if (try_next_merge(current, iteration)) return Next::new_attempt;
    best_.panels = std::move(merge_->met);
    best_.iteration = merge_->met_iteration;
    return finish();
  }

  Next finish() {
    phase_ = Phase::finished;
    return Next::finish;
  }

  // Growth stalled: custom panels first (each spares the classes its misfit and costs only
  // itself), then a class at the worst joint's worse face; at the caps, a while longer before the
  // best iterate stands. One class per stall: adding 10 % or 25 % of the count at once took 3–6×
  // fewer iterations but left 25–40 % more classes than merging removes (docs/design.md §3.5).
  Next grow_after_stall(const JointDeviations& joints) {
    const int e = joints.worst_edge;
    const int a = topology_.edge_faces(e, 0), b = topology_.edge_faces(e, 1);
    const auto& distance = classes_.distance_of_face();
    const int worst = (b >= 0 && distance[b] > distance[a]) ? b : a;
    if (custom_.count < custom_.budget) {
      custom_.count += mark_custom_faces(distance, worst, std::max(1, custom_.budget / kCustomBatchesPerBudget),
                                         custom_.budget - custom_.count, custom_.is_custom);
      classes_.set_custom_faces(custom_.is_custom);
      return Next::step_after_change;
    }
    if (options_.mode == RationalizeMode::incremental && classes_.type_count() < options_.max_types) {
      classes_.add_class_from_face(worst);
      classes_.run_kmeans(kChangeKmeansRounds);
      alpha_ = std::max(alpha_ * kWeightDecay, options_.alpha * kMinWeightShare);
      beta_ = std::max(beta_ * kWeightDecay, options_.beta * kMinWeightShare);
      return Next::step_after_change;
    }
    if (stall_.since_progress >= kStallsAtCaps * options_.stall_iterations) return finish();
    return Next::step;
  }

  // A merge attempt stalled close to ε (within kPolishBand ε, inside the surface tolerance): once
  // per attempt, the loop goes on with Lawson's weights on the faces, which move the least-squares
  // fit towards the one whose worst joint is least — the one ε bounds (docs/design.md §3.2).
  bool start_polish(const Evaluation& now) {
    if (!tuning_.polish_stalled_attempts || !now.within_surface) return false;
    if (stall_.best > kPolishBand * frame_.epsilon) return false;
    phase_ = Phase::polishing;
    polish_weight_.assign(frame_.reference.F.rows(), 1.0);
    update_polish_weights(now.joints);
    stall_.since_progress = 0;
    return true;
  }

  // Lawson's update with each face's residual: the largest deviation of its joints, relative to ε.
  void update_polish_weights(const JointDeviations& joints) {
    std::vector<double> residual(polish_weight_.size(), 0.0);
    for (size_t f = 0; f < residual.size(); ++f)
      for (int k = 0; k < 3; ++k)
        residual[f] = std::max(residual[f], joints.of_edge[topology_.face_edges(static_cast<int>(f), k)]);
    update_lawson_weights(residual, frame_.epsilon, polish_weight_);
  }

  // The classes changed (a class or custom panels added): the stall count and the acceleration's
  // history start afresh; the best iterate so far stays the one to beat.
  void forget_progress() {
    stall_ = StallCount{};
    acceleration_.reset();
  }

  // A new merge attempt: besides forget_progress, the attempt's best iterate is its own.
  void start_attempt_afresh() {
    forget_progress();
    best_.rank = Rank{};
    polish_weight_.clear();
  }

  bool may_merge() const {
    return options_.merge_types && options_.mode == RationalizeMode::incremental && custom_.budget == 0 &&
           classes_.type_count() >= 2;
  }

  bool in_merge_attempt() const { return phase_ == Phase::merging || phase_ == Phase::polishing; }

  // ε holds: this state (the best iterate's panels, the classes and vertices) becomes the fallback,
  // with its classes ordered by the worst fit their removal would leave: ε bounds the worst joint,
  // not the summed distance (docs/design.md §3.2 gives what the order changed).
  void save_merge_point(const Mesh& current) {
    const std::vector<double> misfit = classes_.removal_misfits(kRefitSteps);
    std::vector<int> order(misfit.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return misfit[a] < misfit[b]; });
    merge_ = std::make_unique<MergePoint>(
        MergePoint{std::move(best_.panels), best_.iteration, classes_.copy(), current.V, std::move(order), 0});
    best_.panels = Panelization{};
  }

  // From the saved point, removes the next candidate class and enters Phase::merging; false when
  // none is left to try or the merge budget is spent.
  bool try_next_merge(Mesh& current, int iteration) {
    MergePoint& m = *merge_;
    if (m.tried >= static_cast<int>(m.candidates.size())) return false;
    const double budget = std::max<double>(kMinMergeIterations, options_.merge_budget * merge_budget_base_);
    if (iteration - growth_iterations_ >= budget) return false;
    const int k = m.candidates[m.tried++];
    classes_ = m.classes.copy();
    current.V = m.vertices;
    classes_.remove_class(k);  // the copy already holds that surface's faces
    classes_.run_kmeans(kChangeKmeansRounds);
    phase_ = Phase::merging;
    return true;
  }

  void finish_iteration(IterationStats& stats, Clock::time_point start, RationalizeResult& result) {
    stats.seconds = seconds_since(start);
    result.history.push_back(stats);
    result.iterations = stats.iteration;
    if (options_.on_iteration) options_.on_iteration(stats);
  }

  const RationalizeOptions& options_;
  const LoopTuning tuning_;
  const Topology& topology_;
  const UnitFrame frame_;
  const Mesh design_;  // the design the run is held to, unit frame (empty: the input is)
  const HeldSurface surface_;
  GlobalStep step_;
  CongruenceClasses classes_;
  bool started_from_design_ = false;  // classes_ came from the unmoved input (start_from_design)
  Phase phase_ = Phase::growing;
  BestIterate best_;
  StallCount stall_;
  Acceleration acceleration_;
  CustomPanels custom_;
  double alpha_ = 0.0, beta_ = 0.0;   // the proximity weights as they decay with growth
  std::vector<double> polish_weight_;  // per face, in Phase::polishing
  std::unique_ptr<MergePoint> merge_;  // set once ε has been met and classes are being merged
  int growth_iterations_ = 0;          // the iteration that first met ε
  int merge_budget_base_ = 0;          // merging may take merge_budget × this many iterations
};

}  // namespace

RationalizeResult run_loop(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                           const LoopTuning& tuning, const HeldDesign* design) {
  return Loop(input, topology, options, tuning, design).run();
}

std::optional<RationalizeResult> run_loop_from_design(const Mesh& input, const Topology& topology,
                                                      const RationalizeOptions& options, int max_classes,
                                                      const LoopTuning& tuning, const HeldDesign* design) {
  Loop loop(input, topology, options, tuning, design);
  const int design_classes = loop.start_from_design(max_classes);
  if (design_classes == 0) return std::nullopt;
  RationalizeResult result = loop.run();
  result.design_classes = design_classes;
  return result;
}

}  // namespace tessella::internal
