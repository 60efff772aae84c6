#pragma once
#include <optional>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/rationalize.h"

namespace tessella::internal {

/// Parts of the loop users cannot switch off; tests turn them off to see what they do.
struct LoopTuning {
  /// A merge attempt that stalls within 1.5 ε goes on, once, with Lawson's minimax weights on the
  /// faces before the next candidate is tried (docs/design.md §3.2). false: the next candidate at once.
  bool polish_stalled_attempts = true;
};

/// One run of the rationalize loop (docs/design.md §3.2) at the configuration `options` gives,
/// from `options.types` classes of the unmoved input: grow, merge once ε is met, polish stalled
/// attempts, until the caps. Fills every field the loop measures; design_classes, start_classes,
/// warnings, the options' caps and weights are the search's (class_count_search) and stay unset.
/// `options` must have passed check_rationalize_options. `design` (optional): the surface the run
/// is held to (HeldDesign, optimize/rationalize.h); nullptr: the input.
RationalizeResult run_loop(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                           const LoopTuning& tuning = {}, const HeldDesign* design = nullptr);

/// The same loop started from the unmoved input's own classes, when at most `max_classes` of
/// them meet ε on every joint (internal::cluster_unmoved_to_tolerance): merging then removes what
/// moving the surface allows, within the budget growth would have spent reaching that count.
/// Returns the run with design_classes set to that count, or nothing when the classes miss ε.
std::optional<RationalizeResult> run_loop_from_design(const Mesh& input, const Topology& topology,
                                                      const RationalizeOptions& options, int max_classes,
                                                      const LoopTuning& tuning = {},
                                                      const HeldDesign* design = nullptr);

}  // namespace tessella::internal
