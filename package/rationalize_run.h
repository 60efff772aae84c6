#pragma once
#include <functional>
#include <string>

#include "core/topology.h"
#include "fabricate/run_record.h"
#include "optimize/rationalize.h"
#include "package/load_input.h"
#include "package/rationalize_settings.h"

namespace tessella {

/// How a front end follows a run: each line worth telling the user (may be empty), the loop's
/// progress and whether to stop it (both may be empty: rationalize's defaults).
struct RunProgress {
  std::function<void(const std::string&)> report;
  std::function<void(const IterationStats&)> on_iteration;
  std::function<bool()> stop_requested;
};

/// A rationalize run and its record: the loop's result (on the layout that was rationalized),
/// that layout's topology, and the record its run folder keeps (rationalization.json).
struct RationalizedRun {
  RationalizeResult result;
  Topology topology;
  RunRecord record;
};

/// `tessella rationalize` composed once, for the CLI and Python alike: ε and the surface
/// tolerances from `settings` (one run per bound of a sweep "20mm,50mm,none", the first kept),
/// a remeshed layout (settings.remesh, docs/design.md §3.8) or a skew-faired start (settings.fair),
/// the loop, a remeshed run finished against the design, and the record. `label` names the input
/// in messages, the layout note and the record (empty: input.path); `max_faces` caps a remeshed
/// layout. Throws InvalidInput for settings out of range, before the long work.
RationalizedRun rationalize_input(const LoadedInput& input, const RationalizeSettings& settings,
                                  const std::string& label, long max_faces, const RunProgress& progress = {});

}  // namespace tessella
