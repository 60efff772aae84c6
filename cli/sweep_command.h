#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cli/common.h"
#include "package/sweep_grid.h"
#include "package/sweep_variant.h"

namespace tessella {

/// `tessella sweep INPUT -o SWEEP` (docs/design.md §9): the grid of list-valued options, each
/// variant rationalized in a worker process of its own, `jobs` at a time.
struct SweepCommandOptions {
  SweepSpec spec;
  std::string output;
  int jobs = 0;  ///< worker processes at a time; 0: one per core
  CommonOptions common;
};

struct SweepResult {
  SweepGrid grid;
  std::vector<std::optional<VariantOutcome>> outcomes;  ///< one per variant
  int resumed = 0;  ///< variants whose whole run folders a rerun kept
  std::string input_sha256;  ///< hashed once, when the input is checked
};

/// Checks the grid and the input before any run (InvalidInput: exit 2), keeps every variant whose
/// run folder is whole and was run for it, runs the others in worker processes (`tessella
/// sweep-variant`), and rewrites sweep.json and sweep.html after each variant.
SweepResult run_sweep(const SweepCommandOptions& options);

/// 0 when every variant ran and met its tolerances, 1 when one did not meet them or failed.
int sweep_exit_code(const SweepResult& result);

}  // namespace tessella
