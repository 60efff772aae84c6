#pragma once
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "package/load_input.h"
#include "package/setting_ranges.h"
#include "optimize/thread_limit.h"

namespace CLI {
class App;
class Option;
}

namespace tessella {

/// Options every subcommand takes (docs/design.md §5).
struct CommonOptions {
  std::string units = "m";
  bool triangulate = false;
  /// Coincident vertices are merged within this (a length or a share of the diagonal), or "off";
  /// 1e-6 of the diagonal: docs/design.md §6.
  std::string weld = "0.0001%";
  /// Boundary edges this close to another boundary edge form an open seam (warned, recorded):
  /// three joint widths, millimetres (`tessella run` takes it from --joint).
  double seam_gap_mm = 36.0;
  long long max_faces = 5'000'000;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  bool json = false;
  bool force = false;  ///< replace files of an existing output that changed since tessella wrote them
};

void add_common_options(CLI::App& command, CommonOptions& options);

/// The two required arguments of a command that turns one file or folder into another: the
/// positional `source_name` (INPUT, RUN) and -o/--output.
void add_source_and_output(CLI::App& command, const std::string& source_name, std::string& source,
                           const std::string& source_help, std::string& output, const std::string& output_help);

/// formats/load_input with the common options, its warnings reported on stderr (report) once the
/// input is accepted, each starting with the path.
LoadedInput load_input(const std::string& path, const CommonOptions& options);

/// Every numeric option is registered through one of these, so that each refuses NaN, ±inf, a
/// malformed number and a value outside its range with one line naming the flag (exit 2).
CLI::Option* add_number_option(CLI::App& command, const std::string& names, double& value,
                               const std::string& help, NumberRange range);
CLI::Option* add_count_option(CLI::App& command, const std::string& names, int& value,
                              const std::string& help, long long min, long long max);
CLI::Option* add_count_option(CLI::App& command, const std::string& names, long long& value,
                              const std::string& help, long long min, long long max);


/// Progress and warnings go to stderr unless quiet.
void report(const CommonOptions& options, const std::string& line);

/// Throws InvalidInput when `path` exists and is not a folder, or is a folder tessella may not
/// replace (check_replaceable_folder: not its own), or its parent folder is missing or not writable.
/// `force`: files of the folder that changed since tessella wrote them may be replaced.
void check_output_folder(const std::string& path, bool force = false);
/// Throws InvalidInput when `input` is one of the files of the tessella folder `output` (its
/// manifest lists it), which writing `output` would replace: no command writes over its input.
void check_output_keeps_input(const std::string& output, const std::string& input);
/// Throws InvalidInput when `path` is an existing folder or its parent folder is missing.
void check_output_file(const std::string& path);

}  // namespace tessella
