#include "optimize/internal/class_count_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optimize/internal/design_classes.h"

namespace tessella::internal {
namespace {

// Inputs with fewer faces skip the design path: F/6 would allow a single distinct shape, and
// growth from one class starts there already.
constexpr int kMinDesignFaces = 12;
// Only a design whose shapes repeat this many times over on average (distinct ≤ F/6) is worth the
// design path: on the shared shells Neumünster repeats 4×, Aquadom 3×, the domes, tori and hypar
// shells 7–100×, and below six the unmoved classes lose to growth and cost time to find.
constexpr int kMinDesignRepeats = 6;
// Distinct shapes are counted on a grid of this many ε: repeats within ε share a cell unless they
// straddle a cell boundary.
constexpr double kShapeGridEpsilons = 0.25;
// The design path clusters the unmoved input up to this many classes per distinct shape, since a
// repeated shape may straddle cells of the grid.
constexpr int kDesignClassesPerShape = 2;
// The k-means starts below the design's count, as shares of it. Chosen on Xochimilco and the dome
// (both gain at 0.4–0.6; the hypar gains at none, docs/design.md §3.2): three draws of a chaotic
// count, each about one plain run, not a property of these shares.
constexpr double kStartsBelowDesign[] = {0.4, 0.5, 0.6};
// The least k-means start: one class is plain growth, which the capped run has done already.
constexpr int kMinStartClasses = 2;

// Whole runs of the loop, and their time together: the search's time.
class Runs {
 public:
  Runs(const Mesh& input, const Topology& topology, const LoopTuning& tuning, const HeldDesign* design)
      : input_(input), topology_(topology), tuning_(tuning), design_(design) {}

  RationalizeResult loop(const RationalizeOptions& options) {
    return counted(run_loop(input_, topology_, options, tuning_, design_));
  }

  std::optional<RationalizeResult> from_design(const RationalizeOptions& options, int max_classes) {
    std::optional<RationalizeResult> run = run_loop_from_design(input_, topology_, options, max_classes, tuning_, design_);
    if (run) seconds_ += run->seconds_total;
    return run;
  }

  double seconds() const { return seconds_; }

 private:
  RationalizeResult counted(RationalizeResult run) {
    seconds_ += run.seconds_total;
    return run;
  }

  const Mesh& input_;
  const Topology& topology_;
  const LoopTuning tuning_;
  const HeldDesign* design_;  // nullptr: the input is its own surface
  double seconds_ = 0.0;
};

// The run the search keeps, and what the search knows about it.
struct Kept {
  RationalizeResult run;
  int start_classes = 0;  // it grew from a k-means start below the design's count, of this many classes
  bool stopped = false;   // a stop was requested: in this run, or in a later one that was not kept
  std::vector<IterationStats> earlier;  // the histories of the runs it replaced (minimize_types), listed first
};

Kept kept(RationalizeResult run, int start_classes = 0) {
  const bool stopped = run.stopped;
  return Kept{std::move(run), start_classes, stopped, {}};
}

RationalizeOptions with_types(const RationalizeOptions& options, int types, int max_types) {
  RationalizeOptions changed = options;
  changed.types = types;
  changed.max_types = max_types;
  return changed;
}

// The design path's class cap when it applies: an incremental run from one class on an input that
// repeats its own triangles kMinDesignRepeats times over; nothing otherwise.
std::optional<int> design_class_cap(const Mesh& input, const RationalizeOptions& options) {
  const int faces = static_cast<int>(input.F.rows());
  const bool may_start_from_design =
      options.start_from_design_classes && options.mode == RationalizeMode::incremental && options.types == 1;
  if (!may_start_from_design || faces < kMinDesignFaces) return std::nullopt;
  const double epsilon = options.tolerance.absolute(bounding_box_diagonal(input));
  const int distinct = distinct_shape_count(input, kShapeGridEpsilons * epsilon);
  if (distinct > faces / kMinDesignRepeats) return std::nullopt;
  return std::min(options.max_types, kDesignClassesPerShape * distinct);
}

// Growth from k-means starts of the unmoved input below the design's own count, each capped one
// class below the best so far; a run that meets both tolerances with fewer classes is kept. On the
// repetitive inputs the count is chaotic in the start (Xochimilco from 38, 48, 58 classes: 64, 80,
// 77; the design path: 83) and the design path's merging is saturated, so the best of a few starts
// is the better answer.
void grow_from_starts_below_design(Runs& runs, const RationalizeOptions& options, int design_classes, Kept& best) {
  for (size_t i = 0; i < std::size(kStartsBelowDesign) && !best.stopped; ++i) {
    const int start = std::max(kMinStartClasses, static_cast<int>(std::lround(kStartsBelowDesign[i] * design_classes)));
    if (start >= best.run.class_types) continue;  // it could not end with fewer classes
    RationalizeResult run = runs.loop(with_types(options, start, best.run.class_types - 1));
    if (run.met_tolerance && run.class_types < best.run.class_types)
      best = kept(std::move(run), start);
    else if (run.stopped)
      best.stopped = true;  // the user asked to stop: the best run so far stands
  }
}

// Step 1, the start: the loop from options.types classes, or, when the design repeats its own
// triangles, the best of merging from the unmoved input's classes, growth capped below that count,
// and growth from k-means starts below it: a symmetric roof whose triangles already repeat within
// ε should not come back with more classes than it went in with.
Kept best_start(Runs& runs, const Mesh& input, const RationalizeOptions& options, bool starts_below_design) {
  const std::optional<int> design_cap = design_class_cap(input, options);
  if (!design_cap) return kept(runs.loop(options));
  std::optional<RationalizeResult> merged = runs.from_design(options, *design_cap);
  if (!merged) return kept(runs.loop(options));  // the unmoved classes miss ε within the cap
  if (merged->stopped) return kept(std::move(*merged));  // the user asked to stop: the best iterate so far stands
  if (!merged->met_tolerance) return kept(runs.loop(options));
  if (merged->class_types <= 1) return kept(std::move(*merged));
  const int design_classes = merged->design_classes;
  // Growth capped one class below the merged count: kept when it meets both tolerances.
  RationalizeResult grown = runs.loop(with_types(options, options.types, merged->class_types - 1));
  Kept best = kept(std::move(grown.met_tolerance ? grown : *merged));
  if (starts_below_design) grow_from_starts_below_design(runs, options, design_classes, best);
  return best;
}

// Step 2, minimize_types: bisect over fixed-mode runs below the kept count, keeping the smallest
// count that meets ε (assumes success is monotone in the count, which it is in practice). A run
// kept lists the histories of those it replaced first.
void bisect_class_count(Runs& runs, const RationalizeOptions& options, Kept& best) {
  int low = 1, high = best.run.class_types - 1;
  while (low <= high) {
    const int middle = (low + high) / 2;
    RationalizeOptions trial = with_types(options, middle, options.max_types);
    trial.mode = RationalizeMode::fixed;
    trial.minimize_types = false;
    RationalizeResult attempt = runs.loop(trial);
    if (attempt.stopped) {  // the least count found so far stands
      best.stopped = true;
      break;
    }
    if (attempt.met_tolerance) {
      std::vector<IterationStats> earlier = std::move(best.earlier);
      earlier.insert(earlier.end(), best.run.history.begin(), best.run.history.end());
      best = kept(std::move(attempt));
      best.earlier = std::move(earlier);
      high = middle - 1;
    } else {
      low = middle + 1;
    }
  }
}

// What a user should read first about the start's run: folded faces, a missed surface tolerance,
// a stop. (A fixed-count run of step 2 replaces only a run that met both tolerances and was not
// stopped, which has none.)
std::vector<std::string> verdict_warnings(const RationalizeResult& result, bool stopped) {
  std::vector<std::string> warnings;
  if (result.folded_faces > 0)
    warnings.push_back(std::to_string(result.folded_faces) +
                       " faces turned over against the input (their panels would overlap): surface tolerance not met");
  if (!result.met_surface_tolerance) {
    // In model units, as the summary line beside it, and as shares of the diagonal.
    char text[200];
    std::snprintf(text, sizeof text,
                  "surface tolerance not met: the surface deviates up to %.4g (%.4g %% of the diagonal) from the "
                  "input; tolerance %.4g (%.4g %%), model units",
                  result.surface_dev_max, 100.0 * result.surface_dev_max / result.diagonal,
                  result.surface_tolerance_absolute, 100.0 * result.surface_tolerance_absolute / result.diagonal);
    warnings.push_back(text);
  }
  if (stopped)
    warnings.push_back("stopped on request after " + std::to_string(result.iterations) +
                       " iterations: the best iterate so far is returned");
  return warnings;
}

// The result of the search, in one place: the kept run, its history after those it replaced, the
// whole search's time, its start, the warnings, and the caps and weights the options gave.
RationalizeResult assembled(Kept best, std::vector<std::string> warnings, double seconds,
                            const RationalizeOptions& options) {
  RationalizeResult result = std::move(best.run);
  if (!best.earlier.empty()) {
    result.result_iteration += static_cast<int>(best.earlier.size());
    result.history.insert(result.history.begin(), best.earlier.begin(), best.earlier.end());
    for (size_t i = 0; i < result.history.size(); ++i) result.history[i].iteration = static_cast<int>(i) + 1;
    result.iterations = static_cast<int>(result.history.size());
  }
  result.start_classes = best.start_classes;
  result.stopped = best.stopped;
  result.seconds_total = seconds;
  result.warnings = std::move(warnings);
  result.alpha_used = options.alpha;
  result.beta_used = options.beta;
  result.max_types = options.max_types;
  result.max_iterations = options.max_iterations;
  return result;
}

}  // namespace

RationalizeResult class_count_search(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                                     const SearchTuning& tuning, const HeldDesign* design) {
  Runs runs(input, topology, tuning.loop, design);
  Kept best = best_start(runs, input, options, tuning.starts_below_design);
  std::vector<std::string> warnings = verdict_warnings(best.run, best.stopped);
  if (options.minimize_types && best.run.met_tolerance && best.run.class_types > 1 && !best.stopped)
    bisect_class_count(runs, options, best);
  return assembled(std::move(best), std::move(warnings), runs.seconds(), options);
}

}  // namespace tessella::internal
