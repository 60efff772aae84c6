#pragma once
#include <functional>
#include <string>

#include "cli/common.h"
#include "package/rationalize_settings.h"
#include "optimize/rationalize.h"

namespace tessella {

/// `tessella rationalize INPUT --tolerance T … -o RUN` (docs/architecture.md §2).
/// The settings live in the library (package/rationalize_settings.h) so that the Python binding
/// composes a run exactly as this command does.
struct RationalizeCommandOptions : RationalizeSettings {
  std::string input;
  std::string output;
  std::string input_label;  ///< recorded instead of the input path when set (built-in examples)
  /// Called right after the input is read and validated, before the long work (`tessella run`
  /// checks that its faces fit the stock sheet); throws to refuse the input.
  std::function<void(const LoadedInput&)> check_input;
  CommonOptions common;
};

/// The options checked as run_rationalize checks them before it reads the input (units, ε, the
/// surface tolerances, every range): `tessella run` calls it before it writes anything.
void check_rationalize_command_options(const RationalizeCommandOptions& o);

/// Checks the options, reads and validates the input, rationalizes and writes the run folder
/// (staged, swapped in whole). Returns the result; met_tolerance false means exit code 1.
/// Throws InvalidInput/IoError before anything is written.
RationalizeResult run_rationalize(const RationalizeCommandOptions& options);

/// Registers the rationalize options on `command` (shared with `tessella run`).
void add_rationalize_options(CLI::App& command, RationalizeCommandOptions& options);

/// The one-line summary and the --json object; both give the class count with its repeat figures
/// (fabricate/repeat_share.h: types_repeated, unique_panels, repeat_share; custom panels are unique).
std::string rationalize_summary_line(const RationalizeResult& result, const std::string& output);
/// When ε was not met (and the run was not stopped): one line saying which cap ended the run and
/// which options give it more room; empty otherwise. Printed under the summary line (not with --quiet).
std::string rationalize_advice(const RationalizeResult& result);
std::string rationalize_summary_json(const RationalizeResult& result, const std::string& output);

}  // namespace tessella
