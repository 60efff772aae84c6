#include "optimize/rationalize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <numeric>

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "optimize/cluster_triangles.h"
#include "optimize/internal/anderson.h"
#include "optimize/internal/design_classes.h"
#include "optimize/internal/lawson_weights.h"
#include "optimize/internal/poisson_system.h"
#include "optimize/internal/feature_curves.h"
#include "optimize/internal/surface_band.h"
#include "optimize/internal/surface_oracle.h"

namespace tessella {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Messages name the options' fields: the CLI checks its flags (and names them) before calling.
void check_options(const Mesh& input, const RationalizeOptions& o) {
  const int faces = static_cast<int>(input.F.rows());
  if (o.types < 1 || o.types > faces)
    throw InvalidInput("RationalizeOptions::types " + std::to_string(o.types) + " must be between 1 and the face count " + std::to_string(faces));
  if (o.max_types < 1 || o.max_types > faces)
    throw InvalidInput("RationalizeOptions::max_types " + std::to_string(o.max_types) + " must be between 1 and the face count " +
                       std::to_string(faces));
  if (o.mode == RationalizeMode::incremental && o.max_types < o.types)
    throw InvalidInput("RationalizeOptions::max_types " + std::to_string(o.max_types) + " is below types " + std::to_string(o.types));
  if (!(o.tolerance.value > 0)) throw InvalidInput("the tolerance must be positive");
  // Written so that NaN fails every test.
  if (!(o.fairness >= 0 && o.fairness <= 1)) throw InvalidInput("RationalizeOptions::fairness must be between 0 and 1");
  if (!(o.custom_share >= 0 && o.custom_share < 1)) throw InvalidInput("RationalizeOptions::custom_share must be in [0, 1)");
  if (!(o.alpha >= 0) || !(o.beta >= 0) || !std::isfinite(o.alpha) || !std::isfinite(o.beta))
    throw InvalidInput("RationalizeOptions::alpha and beta must be finite numbers >= 0");
  if (!(o.merge_budget >= 0) || !std::isfinite(o.merge_budget))
    throw InvalidInput("RationalizeOptions::merge_budget must be a finite number >= 0");
  if (!(o.surface_tolerance.value >= 0) || !std::isfinite(o.surface_tolerance.value))
    throw InvalidInput("the surface tolerance must be a finite length >= 0");
  if (o.anderson_depth < 0 || o.anderson_depth > 50) throw InvalidInput("the Anderson depth must be between 0 and 50");
  if (!(o.growth_share >= 0 && o.growth_share <= 1)) throw InvalidInput("the growth share must be between 0 and 1");
  if (!(o.crease_angle_deg > 0)) throw InvalidInput("the crease angle must be positive");
  if (o.design_restarts < 0 || o.design_restarts > 3) throw InvalidInput("the design restarts must be between 0 and 3");
}

// The band's half-width: the surface tolerance less a margin for the panel corners, which stand
// up to about a joint deviation off their vertices (unit frame; 0 without a surface tolerance).
double band_half_width(double surface_tolerance, double epsilon) {
  if (surface_tolerance <= 0) return 0.0;
  return std::max(0.5 * surface_tolerance, surface_tolerance - 1.5 * epsilon);
}

// Rotation by `angle` about unit `axis` (Rodrigues).
Eigen::Matrix3d axis_angle(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// One run of the loop at a fixed configuration; `rationalize` wraps it for the type search.
class Loop {
 public:
  Loop(const Mesh& input, const Topology& topology, const RationalizeOptions& options)
      : options_(options), topology_(topology), classes_(options.allow_mirror) {
    diagonal_ = bounding_box_diagonal(input);
    center_ = 0.5 * (input.V.colwise().maxCoeff() + input.V.colwise().minCoeff()).transpose();
    reference_.F = input.F;
    reference_.V = (input.V.rowwise() - center_.transpose()) / diagonal_;
    epsilon_ = options.tolerance.absolute(diagonal_) / diagonal_;
    surface_tolerance_ = options.surface_tolerance.value > 0 ? options.surface_tolerance.absolute(diagonal_) / diagonal_ : 0.0;
    // Creases are held only with a surface tolerance: without one the surface moves freely, as in the seed.
    curves_ = internal::feature_curves(
        reference_, topology, {.crease_angle_deg = surface_tolerance_ > 0 ? options.crease_angle_deg : 180.0});
    oracle_ = std::make_unique<internal::SurfaceOracle>(reference_, topology, &curves_.edges);
    system_ = std::make_unique<internal::PoissonSystem>(reference_.F, static_cast<int>(reference_.V.rows()));
    band_ = std::make_unique<internal::SurfaceBand>(reference_, curves_, *oracle_,
                                                    internal::SurfaceBandOptions{.half_width = band_half_width(surface_tolerance_, epsilon_),
                                                                                 .fold_depth = epsilon_});
    boundary_vertices_ = band_->boundary_vertices();
    // Closest-point hints: each face's last answer; at first the face itself and its centroid.
    foot_face_.resize(reference_.F.rows());
    std::iota(foot_face_.begin(), foot_face_.end(), 0);
    foot_point_.resize(reference_.F.rows(), 3);
    for (int f = 0; f < reference_.F.rows(); ++f)
      foot_point_.row(f) = face_corners(reference_, f).colwise().mean();
  }

  // Starts run() from the unmoved input's own classes when they meet ε with at most `max_classes`;
  // merging then removes what moving the surface allows. Returns that count, or 0 (no change).
  int start_from_design(int max_classes) {
    CongruenceClasses probe(options_.allow_mirror);
    const int count = internal::cluster_unmoved_to_tolerance(probe, reference_, topology_, epsilon_, max_classes);
    if (count == 0) return 0;
    classes_ = std::move(probe);
    started_from_design_ = true;
    // Merging's budget: the iterations growth would have spent reaching this count.
    merge_budget_base_ = count * (options_.stall_iterations + 1);
    return count;
  }

  RationalizeResult run() {
    const auto start = Clock::now();
    const int face_count = static_cast<int>(reference_.F.rows());
    Mesh current = reference_;
    classes_.set_surface(current);
    if (!started_from_design_) classes_.grow_to(options_.types, 50);
    is_custom_.assign(face_count, 0);
    custom_budget_ = static_cast<int>(std::floor(options_.custom_share * face_count));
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
      stats.merging = attempt_open();
      Evaluation now = evaluate_safeguarded(current, stats);
      if (!polish_weight_.empty()) update_polish_weights(now.joints);
      const bool met = now.joints.max <= epsilon_ && now.within_surface;
      Panelization panels = std::move(now.panels);
      const Panelization& placed = keep_if_best(panels, Rank{now.within_surface, now.joints.max}, iteration);

      const double distance_here = classes_.total_distance();  // before a merge attempt changes the classes
      const Next next = met ? after_met(current, iteration) : after_not_met(now, current, iteration);
      if (next == Next::stop || next == Next::restart) {
        stats.energy = distance_here;
        finish_iteration(stats, iteration_start, result);
        if (next == Next::stop) break;
        restart();
        continue;  // the classes or the vertices were reset: evaluate again before stepping
      }
      if (next == Next::step_after_change) restart_keeping_best();
      const Eigen::MatrixX3d before = current.V;
      stats.polishing = !polish_weight_.empty();
      stats.energy = global_step(current, placed, alpha_, beta_, stats.timings);
      stats.solver_iterations = system_->solver_iterations();
      accelerate(before, current);
      band_->project(current.V);
      finish_iteration(stats, iteration_start, result);
    }

    // The iteration budget ran out during a merge attempt: the last count that met ε stands.
    if (attempt_open()) best_ = std::move(merge_->met), best_iteration_ = merge_->met_iteration;
    result.panels = std::move(best_);
    result.result_iteration = best_iteration_;
    result.seconds_total = seconds_since(start);
    result.custom_panels = custom_count_;
    result.class_types = static_cast<int>(result.panels.types.size()) - custom_count_;
    finish_result(result);
    return result;
  }

 private:
  // How iterates rank: within the surface tolerance first, then by the largest joint deviation.
  struct Rank {
    bool within_surface = false;
    double joint_max = std::numeric_limits<double>::infinity();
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

  // What follows an evaluated iterate: a global step; a global step after the classes changed (the
  // acceleration and the stall count start afresh, the best iterate stays the one to beat); a new
  // start from a saved state without a step (a merge attempt); or the end of the run.
  enum class Next { step, step_after_change, restart, stop };

  // The local step, with the acceleration's safeguard: an accelerated iterate that raised the
  // energy, or left the surface tolerance (an extrapolated step may turn a face over), is replaced
  // by the plain step's. Fills the iteration's figures.
  Evaluation evaluate_safeguarded(Mesh& current, IterationStats& stats) {
    Evaluation now = evaluate(current, stats.timings);
    if (was_accelerated_ && (now.merit > last_merit_ || !now.within_surface)) {
      current.V = plain_step_;
      now = evaluate(current, stats.timings);
      was_accelerated_ = false;
    }
    stats.accelerated = was_accelerated_;
    last_merit_ = now.merit;
    stats.types = static_cast<int>(now.panels.types.size());
    stats.max_joint_dev = now.joints.max * diagonal_;
    stats.mean_joint_dev = now.joints.mean * diagonal_;
    stats.surface_dev_max = band_->max_vertex_distance() * diagonal_;
    return now;
  }

  // Keeps `panels` as the best iterate when they rank better (moved, not copied: #F × 9 corners per
  // iteration); returns the panels the global step should target.
  const Panelization& keep_if_best(Panelization& panels, const Rank& rank, int iteration) {
    if (!rank.better_than(best_rank_) && !best_.types.empty()) return panels;
    best_rank_ = rank;
    best_ = std::move(panels);
    best_iteration_ = iteration;
    return best_;
  }

  // ε holds. Merging: try one class fewer, from here. The classes grew one at a time where joints
  // stalled, and the surface has moved since: some are no longer needed.
  Next after_met(Mesh& current, int iteration) {
    if (merge_) merge_->attempt_open = false;
    if (!may_merge()) return Next::stop;
    if (growth_iterations_ == 0) growth_iterations_ = iteration;
    if (merge_budget_base_ == 0) merge_budget_base_ = iteration;
    save_merge_point(current, best_, best_iteration_);
    if (!try_next_merge(current, iteration)) {
      best_ = std::move(merge_->met);
      return Next::stop;
    }
    return Next::restart;
  }

  // ε does not hold: step on while the iterates progress by 1 %; on a stall, a merge attempt gives
  // way to the next candidate and growth adds a custom panel or a class where the worst joint is.
  Next after_not_met(const Evaluation& now, Mesh& current, int iteration) {
    const double progress = now.within_surface ? now.joints.max : now.joints.max + 1.0;  // the band comes first
    if (progress < best_since_change_ * 0.99) {
      best_since_change_ = progress;
      since_progress_ = 0;
      return Next::step;
    }
    if (++since_progress_ < options_.stall_iterations) return Next::step;
    if (start_polish(now)) return Next::step;
    polish_weight_.clear();
    if (!attempt_open()) return grow_after_stall(now.joints);
    // The attempt with one class fewer stalled short of ε: back to the last count that met it, and
    // try removing the next class in line, until the candidates or the budget run out.
    if (try_next_merge(current, iteration)) return Next::restart;
    best_ = std::move(merge_->met);
    best_iteration_ = merge_->met_iteration;
    merge_->attempt_open = false;
    return Next::stop;
  }

  // A merge attempt stalled close to ε (within kPolishBand ε, inside the surface tolerance): once
  // per attempt, the loop goes on with Lawson's weights on the faces, which move the least-squares
  // fit towards the one whose worst joint is least — the one ε bounds (docs/design.md §3.2).
  bool start_polish(const Evaluation& now) {
    if (!options_.polish_stalled_attempts || !attempt_open() || polish_started_ || !now.within_surface) return false;
    if (best_since_change_ > kPolishBand * epsilon_) return false;
    polish_started_ = true;
    polish_weight_.assign(reference_.F.rows(), 1.0);
    update_polish_weights(now.joints);
    since_progress_ = 0;
    return true;
  }

  // Lawson's update with each face's residual: the largest deviation of its joints, relative to ε.
  void update_polish_weights(const JointDeviations& joints) {
    std::vector<double> residual(polish_weight_.size(), 0.0);
    for (size_t f = 0; f < residual.size(); ++f)
      for (int k = 0; k < 3; ++k)
        residual[f] = std::max(residual[f], joints.of_edge[topology_.face_edges(static_cast<int>(f), k)]);
    internal::update_lawson_weights(residual, epsilon_, polish_weight_);
  }

  // Growth stalled: custom panels first (each spares the classes its misfit and costs only
  // itself), then a class; at the caps, a while longer before the best iterate stands.
  Next grow_after_stall(const JointDeviations& joints) {
    const int e = joints.worst_edge;
    const int a = topology_.edge_faces(e, 0), b = topology_.edge_faces(e, 1);
    const auto& distance = classes_.distance_of_face();
    const int worst = (b >= 0 && distance[b] > distance[a]) ? b : a;
    if (custom_count_ < custom_budget_) {
      custom_count_ += mark_custom_faces(worst, std::max(1, custom_budget_ / 10), custom_budget_ - custom_count_, is_custom_);
      classes_.set_custom_faces(is_custom_);
      return Next::step_after_change;
    }
    if (options_.mode == RationalizeMode::incremental && classes_.type_count() < options_.max_types) {
      add_classes(worst, joints);
      classes_.run_kmeans(3);
      alpha_ = std::max(alpha_ * options_.weight_decay, options_.alpha * options_.min_weight_share);
      beta_ = std::max(beta_ * options_.weight_decay, options_.beta * options_.min_weight_share);
      return Next::step_after_change;
    }
    return since_progress_ >= 3 * options_.stall_iterations ? Next::stop : Next::step;
  }

  // After a change of classes the loop's map changes: the acceleration starts afresh.
  void restart() {
    polish_weight_.clear();
    polish_started_ = false;
    best_rank_ = Rank{};
    best_since_change_ = std::numeric_limits<double>::infinity();
    since_progress_ = 0;
    anderson_.reset();
    last_merit_ = std::numeric_limits<double>::infinity();
  }
  void restart_keeping_best() {
    const Rank kept = best_rank_;
    restart();
    best_rank_ = kept;
  }

  Evaluation evaluate(const Mesh& current, IterationTimings& timings) {
    auto t = Clock::now();
    band_->measure(current.V);
    timings.closest_points = seconds_since(t);
    t = Clock::now();
    classes_.set_surface(current, false);  // assign() recomputes the distances
    classes_.assign();
    timings.assignment = seconds_since(t);
    t = Clock::now();
    classes_.refit(4);
    timings.canonical_fit = seconds_since(t);
    t = Clock::now();
    Evaluation e;
    e.panels = place_panels(current, classes_);
    e.joints = joint_deviations(e.panels, topology_);
    timings.placement = seconds_since(t);
    e.merit = classes_.total_distance() + band_->excess_energy();
    e.within_surface = surface_bound(current, e.panels) <= surface_tolerance_ || surface_tolerance_ <= 0;
    // A face turned over fails the surface tolerance at the end (finish_result): so it does here.
    if (e.within_surface) e.within_surface = band_->folded_faces(current.V) == 0;  // 0 without a band
    return e;
  }

  // An upper bound of the largest distance of a vertex or panel corner to the input: each corner
  // is at most its distance to its vertex farther than that vertex (unit frame).
  double surface_bound(const Mesh& current, const Panelization& panels) const {
    if (surface_tolerance_ <= 0) return 0.0;
    const std::vector<double>& distance = band_->vertex_distance();
    double bound = 0.0;
    for (int f = 0; f < current.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = current.F(f, k);
        const double corner = (panels.panel_corners.block<1, 3>(f, 3 * k) - current.V.row(v)).norm();
        bound = std::max(bound, distance[v] + corner);
      }
    return bound;
  }

  // Anderson acceleration of the step just taken from `before` to `current`; the plain result is
  // kept for the safeguard.
  void accelerate(const Eigen::MatrixX3d& before, Mesh& current) {
    was_accelerated_ = false;
    if (!options_.accelerate || options_.anderson_depth == 0) return;
    plain_step_ = current.V;
    const Eigen::Index n = current.V.size();
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(before.data(), n);
    const Eigen::VectorXd g = Eigen::Map<const Eigen::VectorXd>(current.V.data(), n);
    const Eigen::VectorXd next = anderson_.next(x, g);
    if (anderson_.history_size() == 0) return;
    current.V = Eigen::Map<const Eigen::MatrixX3d>(next.data(), current.V.rows(), 3);
    was_accelerated_ = true;
  }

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
    bool attempt_open = false;    // a class was removed since, and ε is not met again yet
  };

  // Merging may take options_.merge_budget × the iterations growth took, and at least
  // kMinMergeIterations: each failed attempt costs a stall's worth of iterations, and most removable
  // classes come early in that order.
  static constexpr int kMinMergeIterations = 50;
  // Procrustes steps of the refit that ranks merge candidates (as many as the loop's own refit).
  static constexpr int kMergeRefitSteps = 4;
  // A stalled attempt is polished when its best largest joint deviation is within this many ε: they
  // stall at 1.0–1.1 ε (the membrane), and one far off would only spend the merge budget.
  static constexpr double kPolishBand = 1.5;

  bool may_merge() const {
    return options_.merge_types && options_.mode == RationalizeMode::incremental && custom_budget_ == 0 &&
           classes_.type_count() >= 2;
  }

  // ε holds: this state becomes the fallback, with its classes ordered by the worst fit their
  // removal would leave: ε bounds the worst joint, not the summed distance (docs/design.md §3.2
  // gives what the order changed).
  void save_merge_point(const Mesh& current, Panelization& met, int met_iteration) {
    const std::vector<double> misfit = classes_.removal_misfits(kMergeRefitSteps);
    std::vector<int> order(misfit.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return misfit[a] < misfit[b]; });
    merge_ = std::make_unique<MergePoint>(
        MergePoint{std::move(met), met_iteration, classes_.copy(), current.V, std::move(order), 0, false});
    met = Panelization{};
  }

  // From the saved point, removes the next candidate class; false when none is left to try or
  // the merge budget is spent.
  bool try_next_merge(Mesh& current, int iteration) {
    MergePoint& m = *merge_;
    if (m.tried >= static_cast<int>(m.candidates.size())) return false;
    const double budget = std::max<double>(kMinMergeIterations, options_.merge_budget * merge_budget_base_);
    if (iteration - growth_iterations_ >= budget) return false;
    const int k = m.candidates[m.tried++];
    classes_ = m.classes.copy();
    current.V = m.vertices;
    classes_.remove_class(k);  // the copy already holds that surface's faces
    classes_.run_kmeans(3);
    m.attempt_open = true;
    return true;
  }

  // A merge attempt is under way: it has not met ε yet.
  bool attempt_open() const { return merge_ && merge_->attempt_open; }

  // Marks `worst` and then the faces fitting their class worst as custom panels: at most `batch`
  // more, never more than `room` in all. Returns how many were marked.
  int mark_custom_faces(int worst, int batch, int room, std::vector<char>& is_custom) const {
    const auto& distance = classes_.distance_of_face();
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

  void finish_iteration(IterationStats& stats, Clock::time_point start, RationalizeResult& result) {
    stats.seconds = seconds_since(start);
    result.history.push_back(stats);
    result.iterations = stats.iteration;
    if (options_.on_iteration) options_.on_iteration(stats);
  }

  // Fairness rotation, closest points, and the Poisson solve; moves `current`. Returns E at the
  // iterate (before the solve), unit-diagonal frame.
  double global_step(Mesh& current, const Panelization& panels, double alpha, double beta, IterationTimings& timings) {
    const int face_count = static_cast<int>(current.F.rows());
    auto t = Clock::now();
    Eigen::MatrixX3d normals(face_count, 3);
    Eigen::MatrixX3d& feet = foot_point_;  // last iteration's feet: each query's hint
    Eigen::MatrixXd targets = panels.panel_corners;
    tbb::parallel_for(tbb::blocked_range<int>(0, face_count, 512), [&](const tbb::blocked_range<int>& r) {
      for (int f = r.begin(); f < r.end(); ++f) {
        const Eigen::Matrix3d corners = face_corners(current, f);
        const Eigen::Vector3d centroid = corners.colwise().mean().transpose();
        const Eigen::Vector3d m =
            (corners.row(1) - corners.row(0)).cross(corners.row(2) - corners.row(0)).normalized().transpose();
        const Eigen::Vector3d hint = feet.row(f).transpose();
        const internal::SurfaceOracle::SurfacePoint foot = oracle_->closest_point(centroid, foot_face_[f], &hint);
        foot_face_[f] = foot.face;
        normals.row(f) = foot.normal.transpose();
        feet.row(f) = foot.point.transpose();
        if (options_.fairness > 0) {
          const Eigen::Vector3d axis = m.cross(foot.normal);
          const double s = axis.norm();
          if (s > 1e-12) {
            const double angle = std::atan2(s, m.dot(foot.normal)) * options_.fairness;
            const Eigen::Matrix3d R = axis_angle(axis / s, angle);
            Eigen::Vector3d c = Eigen::Vector3d::Zero();
            for (int k = 0; k < 3; ++k) c += targets.block<1, 3>(f, 3 * k).transpose() / 3.0;
            for (int k = 0; k < 3; ++k)
              targets.block<1, 3>(f, 3 * k) = (c + R * (targets.block<1, 3>(f, 3 * k).transpose() - c)).transpose();
          }
        }
      }
    });
    Eigen::MatrixX3d boundary_points, boundary_directions;
    std::vector<double> boundary_weights;
    std::vector<internal::PoissonSystem::Terms::Hold> holds;
    band_->terms(oracle_->has_boundary() ? beta : 0.0, holds, boundary_points, boundary_directions, boundary_weights);
    timings.closest_points += seconds_since(t);

    const Eigen::MatrixX3d weights = edge_weights(panels);
    // E at the iterate: gradient term from the unrotated placement equals Σ D for uniform weights.
    double energy = 0.0;
    for (int f = 0; f < face_count; ++f) {
      const Eigen::Vector3d c = face_corners(current, f).colwise().mean().transpose();
      const double off = normals.row(f).dot(c - feet.row(f).transpose());
      energy += alpha * off * off;
    }
    energy += classes_.total_distance();

    internal::PoissonSystem::Terms terms;
    terms.targets = &targets;
    terms.edge_weights = weights.rows() > 0 ? &weights : nullptr;  // none: uniform ⅓
    terms.edge_weights_vary = !polish_weight_.empty();
    terms.face_normals = &normals;
    terms.face_feet = &feet;
    terms.alpha = alpha;
    terms.boundary_vertices = &boundary_vertices_;
    terms.boundary_points = &boundary_points;
    terms.boundary_directions = &boundary_directions;
    terms.beta = oracle_->has_boundary() ? beta : 0.0;
    terms.boundary_weights = oracle_->has_boundary() ? &boundary_weights : nullptr;
    terms.holds = &holds;
    terms.anchor = &current.V;
    current.V = system_->solve(terms);
    timings.assembly = system_->assembly_seconds();
    timings.factorisation = system_->factor_seconds();
    timings.solve = system_->solve_seconds();
    return energy;
  }

  // Adds classes where the joints are worst: the face at the worst joint, and, growing with the
  // count, more faces among the worst-fitting ones, each away from the others' vertices.
  void add_classes(int worst, const JointDeviations& joints) {
    const int room = options_.max_types - classes_.type_count();
    const int batch = std::clamp(static_cast<int>(std::floor(options_.growth_share * classes_.type_count())), 1, room);
    classes_.add_class_from_face(worst);
    if (batch == 1) return;
    const int face_count = static_cast<int>(reference_.F.rows());
    std::vector<double> residual(face_count, 0.0);
    for (int f = 0; f < face_count; ++f)
      for (int k = 0; k < 3; ++k) residual[f] = std::max(residual[f], joints.of_edge[topology_.face_edges(f, k)]);
    std::vector<int> order(face_count);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return residual[a] > residual[b]; });
    std::vector<char> near(reference_.V.rows(), 0);
    auto mark = [&](int f) { for (int k = 0; k < 3; ++k) near[reference_.F(f, k)] = 1; };
    mark(worst);
    int added = 1;
    for (int f : order) {
      if (added >= batch || residual[f] <= epsilon_) break;
      if (near[reference_.F(f, 0)] || near[reference_.F(f, 1)] || near[reference_.F(f, 2)]) continue;
      classes_.add_class_from_face(f);
      mark(f);
      ++added;
    }
  }

  // The gradient term's weight of each face's edges: uniform (⅓, none returned) or cotangent, and
  // while a stalled attempt is polished, times the face's Lawson weight.
  Eigen::MatrixX3d edge_weights(const Panelization& panels) const {
    const int face_count = static_cast<int>(panels.panel_corners.rows());
    Eigen::MatrixX3d weights = base_edge_weights(panels);
    if (polish_weight_.empty()) return weights;
    if (weights.rows() == 0) weights.setConstant(face_count, 3, 1.0 / 3.0);
    for (int f = 0; f < face_count; ++f) weights.row(f) *= polish_weight_[f];
    return weights;
  }

  Eigen::MatrixX3d base_edge_weights(const Panelization& panels) const {
    const int face_count = static_cast<int>(panels.panel_corners.rows());
    if (options_.gradient_weights == GradientWeights::uniform) return {};  // the solve's default, ⅓
    Eigen::MatrixX3d weights(face_count, 3);
    for (int f = 0; f < face_count; ++f) {
      const Eigen::Matrix3d c = panel_corner_rows(panels, f);
      for (int k = 0; k < 3; ++k) {
        // Edge k → k+1 faces the corner k+2.
        const Eigen::Vector3d u = (c.row(k) - c.row((k + 2) % 3)).transpose();
        const Eigen::Vector3d v = (c.row((k + 1) % 3) - c.row((k + 2) % 3)).transpose();
        weights(f, k) = 0.5 * u.dot(v) / std::max(u.cross(v).norm(), 1e-300);
      }
    }
    return weights;
  }

  void finish_result(RationalizeResult& result) {
    Panelization& p = result.panels;
    const JointDeviations joints = joint_deviations(p, topology_);
    const CornerDeviations corners = corner_deviations(p);
    std::vector<int> vertex_hint(p.surface.V.rows(), 0), corner_hint(3 * p.panel_corners.rows());
    for (int f = 0; f < p.surface.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) vertex_hint[p.surface.F(f, k)] = foot_face_[f], corner_hint[3 * f + k] = foot_face_[f];
    std::vector<double> vertex_dev = oracle_->distances(p.surface.V, &vertex_hint);
    std::vector<char> is_used(vertex_dev.size(), 0);
    for (int f = 0; f < p.surface.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) is_used[p.surface.F(f, k)] = 1;
    for (size_t v = 0; v < vertex_dev.size(); ++v)
      if (!is_used[v]) vertex_dev[v] = 0.0;  // isolated vertices are no part of the surface
    Eigen::MatrixX3d corner_points(3 * p.panel_corners.rows(), 3);
    for (int f = 0; f < p.panel_corners.rows(); ++f)
      for (int k = 0; k < 3; ++k) corner_points.row(3 * f + k) = p.panel_corners.block<1, 3>(f, 3 * k);
    const std::vector<double> corner_dev = oracle_->distances(corner_points, &corner_hint);
    double max = 0.0, sum = 0.0;
    for (double d : vertex_dev) max = std::max(max, d), sum += d;
    for (double d : corner_dev) max = std::max(max, d);
    double boundary_max = 0.0;
    for (int v : boundary_vertices_)
      boundary_max = std::max(boundary_max, oracle_->boundary_distance(p.surface.V.row(v).transpose()));
    result.boundary_dev_max = boundary_max * diagonal_;
    result.vertex_surface_dev.resize(vertex_dev.size());
    for (size_t v = 0; v < vertex_dev.size(); ++v) result.vertex_surface_dev[v] = vertex_dev[v] * diagonal_;
    result.surface_dev_max = max * diagonal_;
    const long used = std::count(is_used.begin(), is_used.end(), 1);
    result.surface_dev_mean = used == 0 ? 0.0 : sum / used * diagonal_;
    result.max_joint_dev = joints.max * diagonal_;
    result.mean_joint_dev = joints.mean * diagonal_;
    result.corner_dev = {corners.max * diagonal_, corners.mean * diagonal_, corners.rms * diagonal_};
    result.tolerance_absolute = epsilon_ * diagonal_;
    result.diagonal = diagonal_;
    result.surface_tolerance_absolute = surface_tolerance_ * diagonal_;
    result.met_joint_tolerance = joints.max <= epsilon_;
    result.folded_faces = band_->enabled() ? band_->folded_faces(p.surface.V) : 0;
    result.met_surface_tolerance =
        surface_tolerance_ <= 0 || (std::max(max, boundary_max) <= surface_tolerance_ && result.folded_faces == 0);
    result.met_tolerance = result.met_joint_tolerance && result.met_surface_tolerance;
    // Back to model units: surface and panels scaled and moved; canonicals scaled.
    p.surface.V = (p.surface.V * diagonal_).rowwise() + center_.transpose();
    for (int f = 0; f < p.panel_corners.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        p.panel_corners.block<1, 3>(f, 3 * k) = p.panel_corners.block<1, 3>(f, 3 * k) * diagonal_ + center_.transpose();
    for (auto& type : p.types) type = {type.x1 * diagonal_, type.x2 * diagonal_, type.y2 * diagonal_};
  }

  const RationalizeOptions& options_;
  const Topology& topology_;
  CongruenceClasses classes_;
  Mesh reference_;
  double diagonal_ = 1.0;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double epsilon_ = 0.0;
  internal::FeatureCurves curves_;     // the boundary and, with a surface tolerance, the creases
  std::unique_ptr<internal::SurfaceOracle> oracle_;
  std::unique_ptr<internal::PoissonSystem> system_;
  std::unique_ptr<internal::SurfaceBand> band_;
  double surface_tolerance_ = 0.0;     // unit frame; 0: none
  internal::AndersonAcceleration anderson_{options_.anderson_depth};
  Eigen::MatrixX3d plain_step_;        // the last global step's own result, before acceleration
  bool was_accelerated_ = false;       // the current iterate came from the acceleration
  double last_merit_ = std::numeric_limits<double>::infinity();
  std::unique_ptr<MergePoint> merge_;  // set once ε has been met and classes are being merged
  int growth_iterations_ = 0;          // the iteration that first met ε
  int merge_budget_base_ = 0;          // merging may take merge_budget × this many iterations
  bool started_from_design_ = false;   // classes_ came from the unmoved input (start_from_design)
  // The run's progress: the best iterate and how it ranks, the stall count, the weights as they decay
  // with growth, and the custom panels.
  Panelization best_;
  int best_iteration_ = 0;
  Rank best_rank_;
  double best_since_change_ = std::numeric_limits<double>::infinity();
  int since_progress_ = 0;
  std::vector<double> polish_weight_;  // per face, while a stalled attempt is polished; else empty
  bool polish_started_ = false;        // the current attempt has been polished
  double alpha_ = 0.0, beta_ = 0.0;
  std::vector<char> is_custom_;
  int custom_budget_ = 0, custom_count_ = 0;
  std::vector<int> boundary_vertices_;
  std::vector<int> foot_face_;         // per face: the reference face of its last closest point
  Eigen::MatrixX3d foot_point_;        // …and that point (at first the face's own centroid)
};

}  // namespace

namespace {

// Growth from k-means starts of the unmoved input below the design's own count, each capped one
// class below the best so far; a run that meets both tolerances with fewer classes is kept. On the
// repetitive inputs the count is chaotic in the start (Xochimilco from 38, 48, 58 classes: 64, 80,
// 77; the design path: 83) and the design path's merging is saturated, so the best of a few starts
// is the better answer; each start costs about one plain run.
RationalizeResult restart_below_design(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                                       int design_classes, RationalizeResult best) {
  static constexpr double kStartShares[] = {0.4, 0.5, 0.6};
  const int restarts = std::min<int>(options.design_restarts, static_cast<int>(std::size(kStartShares)));
  for (int i = 0; i < restarts && !best.stopped; ++i) {
    const int start = std::max(2, static_cast<int>(std::lround(kStartShares[i] * design_classes)));
    if (start >= best.class_types) continue;  // it could not end with fewer classes
    RationalizeOptions restart = options;
    restart.types = start;
    restart.max_types = best.class_types - 1;
    RationalizeResult run = Loop(input, topology, restart).run();
    const double seconds = best.seconds_total + run.seconds_total;
    if (run.met_tolerance && run.class_types < best.class_types) {
      best = std::move(run);
      best.start_classes = start;
      best.design_classes = 0;  // it did not merge from the design's classes
    } else if (run.stopped) {
      best.stopped = true;  // the user asked to stop: the best run so far stands
    }
    best.seconds_total = seconds;
  }
  return best;
}

// The loop from one class, or, when the design repeats its own triangles, the best of merging
// from the unmoved input's classes, growth capped below that count, and growth from k-means starts
// below it (restart_below_design): a symmetric roof whose triangles already repeat within ε should
// not come back with more classes than it went in with.
RationalizeResult run_from_best_start(const Mesh& input, const Topology& topology, const RationalizeOptions& options) {
  const int faces = static_cast<int>(input.F.rows());
  const bool may_start_from_design =
      options.start_from_design_classes && options.mode == RationalizeMode::incremental && options.types == 1;
  if (!may_start_from_design || faces < 12) return Loop(input, topology, options).run();
  // Only a design whose shapes repeat six times over on average is worth the search (on the shared
  // shells, Neumünster repeats 4×, Aquadom 3×, the domes, tori and hypar shells 7–100×): below that
  // the unmoved classes lose to growth and cost time to find.
  // Distinct triangle shapes on a grid of ε/4: how much the design repeats itself.
  const double epsilon = options.tolerance.absolute(bounding_box_diagonal(input));
  const int distinct = internal::distinct_shape_count(input, 0.25 * epsilon);
  if (distinct > faces / 6) return Loop(input, topology, options).run();
  Loop from_design(input, topology, options);
  const int design_classes = from_design.start_from_design(std::min(options.max_types, 2 * distinct));
  if (design_classes == 0) return Loop(input, topology, options).run();
  RationalizeResult merged = from_design.run();
  merged.design_classes = design_classes;
  if (merged.stopped) return merged;  // the user asked to stop: the best iterate so far stands
  if (!merged.met_tolerance) {
    RationalizeResult grown = Loop(input, topology, options).run();
    grown.seconds_total += merged.seconds_total;  // the time of both runs is the run's time
    return grown;
  }
  if (merged.class_types <= 1) return merged;
  RationalizeOptions capped = options;
  capped.max_types = merged.class_types - 1;
  RationalizeResult grown = Loop(input, topology, capped).run();
  const double seconds = merged.seconds_total + grown.seconds_total;
  RationalizeResult kept = std::move(grown.met_tolerance ? grown : merged);
  kept.seconds_total = seconds;
  return restart_below_design(input, topology, options, design_classes, std::move(kept));
}

}  // namespace

RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& requested) {
  check_options(input, requested);
  RationalizeOptions options = requested;
  RationalizeResult result = run_from_best_start(input, topology, options);
  if (result.folded_faces > 0)
    result.warnings.push_back(std::to_string(result.folded_faces) +
                              " faces turned over against the input (their panels would overlap): surface tolerance not met");
  if (!result.met_surface_tolerance) {
    // In model units, as the summary line beside it, and as shares of the diagonal.
    char text[200];
    std::snprintf(text, sizeof text,
                  "surface tolerance not met: the surface deviates up to %.4g (%.4g %% of the diagonal) from the "
                  "input; tolerance %.4g (%.4g %%), model units",
                  result.surface_dev_max, 100.0 * result.surface_dev_max / result.diagonal,
                  result.surface_tolerance_absolute, 100.0 * result.surface_tolerance_absolute / result.diagonal);
    result.warnings.push_back(text);
  }
  result.alpha_used = options.alpha;
  result.beta_used = options.beta;
  result.max_types = options.max_types;
  result.max_iterations = options.max_iterations;
  if (result.stopped)
    result.warnings.push_back("stopped on request after " + std::to_string(result.iterations) +
                              " iterations: the best iterate so far is returned");
  if (!options.minimize_types || !result.met_tolerance || result.class_types <= 1 || result.stopped) return result;

  // Least class count: bisect over fixed-mode runs below the incremental result, keeping the
  // smallest count that meets ε (assumes success is monotone in the count, which it is in practice).
  int low = 1, high = result.class_types - 1;
  while (low <= high) {
    const int middle = (low + high) / 2;
    RationalizeOptions trial = options;
    trial.mode = RationalizeMode::fixed;
    trial.types = middle;
    trial.minimize_types = false;
    RationalizeResult attempt = Loop(input, topology, trial).run();
    if (attempt.stopped) {  // the least count found so far stands
      result.stopped = true;
      break;
    }
    if (attempt.met_tolerance) {
      attempt.result_iteration += static_cast<int>(result.history.size());
      attempt.history.insert(attempt.history.begin(), result.history.begin(), result.history.end());
      for (size_t i = 0; i < attempt.history.size(); ++i) attempt.history[i].iteration = static_cast<int>(i) + 1;
      attempt.iterations = static_cast<int>(attempt.history.size());
      attempt.alpha_used = options.alpha;
      attempt.beta_used = options.beta;
      attempt.max_types = options.max_types;
      attempt.max_iterations = options.max_iterations;
      result = std::move(attempt);
      high = middle - 1;
    } else {
      low = middle + 1;
    }
  }
  return result;
}

}  // namespace tessella
