#pragma once
#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/internal/rationalize_loop.h"
#include "optimize/rationalize.h"

namespace tessella::internal {

/// Parts of the search users cannot switch off; tests turn them off to see what they do.
struct SearchTuning {
  LoopTuning loop;                  ///< for every run of the loop
  /// On a repeating design, also grow from k-means starts below the design's count (docs/design.md
  /// §3.2). false: the design path alone.
  bool starts_below_design = true;
};

/// The searches above the rationalize loop, as one strategy (docs/design.md §3.2):
///  1. the start: the loop from `options.types` classes; or, for an incremental run from one class
///     on a design that repeats its own triangles, the loop merging from the unmoved design's
///     classes, growth capped below the count that reached, and growth from k-means starts at
///     0.4, 0.5 and 0.6 of the design's count, each capped below the best so far — a run is kept
///     only when it meets both tolerances with fewer classes;
///  2. with minimize_types, a bisection over fixed-count runs below the kept count.
/// Returns the kept run with its history (a fixed-count run's after the runs it replaced), the
/// whole search's time, the start it came from, its warnings and the options' caps and weights.
/// `options` must have passed check_rationalize_options.
RationalizeResult class_count_search(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                                     const SearchTuning& tuning = {}, const HeldDesign* design = nullptr);

}  // namespace tessella::internal
