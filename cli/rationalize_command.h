#pragma once
#include <functional>
#include <string>

#include "cli/common.h"
#include "optimize/rationalize.h"

namespace tessella {

/// `tessella rationalize INPUT --tolerance T … -o RUN` (docs/design.md (first design §7)).
struct RationalizeCommandOptions {
  std::string input;
  std::string output;
  std::string tolerance = "3mm";  ///< a glazing contractor's joint tolerance
  std::string mode = "incremental";
  int types = 1;
  int max_types = 0;  ///< 0: a quarter of the panels, at least 64
  bool min_types = false;
  bool no_merge = false;  ///< keep every class the incremental growth added
  bool no_design_classes = false;  ///< grow from one class even when the input's triangles repeat
  double merge_budget = 1.0;  ///< merging's iterations as a multiple of growth's
  bool no_mirror = false;
  double custom_share = 0.0;
  double fairness = 0.1;
  double alpha = 0.001;
  double beta = 0.01;
  int max_iterations = 10000;
  int stall_iterations = 6;
  std::string weights = "uniform";
  std::string surface_tolerance = "50mm";  ///< "50mm", "0.1%", "none" (the surface moves freely) or a sweep "20mm,50mm,none"
  double crease_angle = 30.0;  ///< with a surface tolerance: edges folding more are creases, held like the boundary
  bool accel = false;  ///< Anderson acceleration of the loop (off: the plain loop measured better)
  bool fair = false;  ///< skew-fair the input first (tessella run --fair)
  std::string input_label;  ///< recorded instead of the input path when set (built-in examples)
  /// Called right after the input is read and validated, before the long work (`tessella run`
  /// checks that its faces fit the stock sheet); throws to refuse the input.
  std::function<void(const LoadedInput&)> check_input;
  CommonOptions common;
};

/// Checks the options, reads and validates the input, rationalizes and writes the run folder
/// (staged, swapped in whole). Returns the result; met_tolerance false means exit code 1.
/// Throws InvalidInput/IoError before anything is written.
RationalizeResult run_rationalize(const RationalizeCommandOptions& options);

/// Registers the rationalize options on `command` (shared with `tessella run`).
void add_rationalize_options(CLI::App& command, RationalizeCommandOptions& options);

/// The one-line summary and the --json object.
std::string rationalize_summary_line(const RationalizeResult& result, const std::string& output);
std::string rationalize_summary_json(const RationalizeResult& result, const std::string& output);

}  // namespace tessella
