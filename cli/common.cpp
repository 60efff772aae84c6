#include "cli/common.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/owned_output_folder.h"

namespace tessella {

void add_source_and_output(CLI::App& command, const std::string& source_name, std::string& source,
                           const std::string& source_help, std::string& output, const std::string& output_help) {
  command.add_option(source_name, source, source_help)->required();
  command.add_option("-o,--output", output, output_help)->required();
}

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("--units", options.units, "model units of the input: m, mm, cm, in, ft (glTF is always m)")
      ->capture_default_str()
      ->check(CLI::IsMember({"m", "mm", "cm", "in", "ft"}));
  command.add_flag("--triangulate", options.triangulate,
                   "accept polygons and triangulate them (ear clipping in each polygon's best-fit plane)");
  command.add_option("--weld", options.weld,
                     "merge vertices closer than this (a length such as 0.1mm, or a share of the diagonal), or off")
      ->capture_default_str();
  add_count_option(command, "--max-faces", options.max_faces, "refuse inputs with more faces", 1,
                   std::numeric_limits<long long>::max())
      ->capture_default_str();
  add_count_option(command, "--threads", options.threads, "worker threads (0: all cores; at most the core count)", 0,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
  command.add_flag("--quiet", options.quiet, "no progress on stderr");
  command.add_flag("--json", options.json, "print one JSON summary object on stdout");
  command.add_flag("--force", options.force,
                   "replace files of an existing output that changed since tessella wrote them");
}

LoadedInput load_input(const std::string& path, const CommonOptions& options) {
  LoadedInput input = load_input(path, LoadInputOptions{.units = options.units,
                                                        .triangulate = options.triangulate,
                                                        .weld = options.weld,
                                                        .seam_gap_mm = options.seam_gap_mm,
                                                        .max_faces = options.max_faces});
  for (const std::string& line : input.warnings) {
    const bool is_warning = line.rfind("warning: ", 0) == 0;
    report(options, (is_warning ? "warning: " : "") + path + ": " + line.substr(is_warning ? 9 : 0));
  }
  return input;
}

namespace {

// The whole text must be the number: "3mm" or "1,5" is not silently cut short.
bool parse_whole(const std::string& text, double& value) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::string(text.c_str(), static_cast<const char*>(end)).find_first_of("xX") == std::string::npos;
}

template <typename Int>
CLI::Option* add_integer_option(CLI::App& command, const std::string& names, Int& value, const std::string& help,
                                long long min, long long max) {
  const std::string flag = names.substr(0, names.find(','));
  return command.add_option(names, value, help)->check(CLI::Validator(
      [flag, min, max](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long number = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE)
          return "'" + text.substr(0, 40) + "' is not a whole number";
        const CountRange range{min, max == std::numeric_limits<long long>::max() ? INT_MAX : max};
        if (number < min || number > max) return "'" + text + "' must be " + range_text(range);
        return "";
      },
      "", "range"));
}

}  // namespace

CLI::Option* add_number_option(CLI::App& command, const std::string& names, double& value, const std::string& help,
                               NumberRange range) {
  return command.add_option(names, value, help)->check(CLI::Validator(
      [range](std::string& text) -> std::string {
        double number = 0;
        if (!parse_whole(text, number)) return "'" + text.substr(0, 40) + "' is not a number";
        if (!std::isfinite(number)) return "'" + text + "' must be a finite number";
        if (!within(range, number)) return "'" + text + "' must be " + range_text(range);
        return "";
      },
      "", "range"));
}

CLI::Option* add_count_option(CLI::App& command, const std::string& names, int& value, const std::string& help,
                              long long min, long long max) {
  return add_integer_option(command, names, value, help, min, max);
}

CLI::Option* add_count_option(CLI::App& command, const std::string& names, long long& value, const std::string& help,
                              long long min, long long max) {
  return add_integer_option(command, names, value, help, min, max);
}


void report(const CommonOptions& options, const std::string& line) {
  if (!options.quiet) std::cerr << line << '\n';
}

namespace {
void check_parent(const std::filesystem::path& path) {
  const std::filesystem::path parent =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent))
    throw InvalidInput(path.string() + ": output folder " + parent.string() + " does not exist");
  // Checked here, before any work, rather than when the finished result is written.
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InvalidInput(path.string() + ": output folder " + parent.string() + " is not writable (" +
                       std::strerror(errno) + ")");
  // access() says yes to root everywhere, also in /proc and on read-only mounts: try it.
  const std::filesystem::path probe = staging_sibling(parent / path.filename(), "tmp", "-probe");
  if (::mkdir(probe.c_str(), 0700) != 0)
    throw InvalidInput(path.string() + ": cannot create anything in " + parent.string() + " (" +
                       std::strerror(errno) + ")");
  ::rmdir(probe.c_str());
}
}  // namespace

void check_output_folder(const std::string& path, bool force) {
  std::filesystem::path p(path);
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "out/" is the folder "out"
  // Replaced only when it is tessella's own (its manifest); never a folder of other files.
  check_replaceable_folder(path, force);
  check_parent(p);
}

void check_output_keeps_input(const std::string& output, const std::string& input) {
  if (folder_owns_file(output, input))
    throw InvalidInput(input + ": is a file of the output folder " + output +
                       ", which this command replaces; copy it elsewhere or give another -o");
}

void check_output_file(const std::string& path) {
  const std::filesystem::path p(path);
  if (std::filesystem::is_directory(p)) throw InvalidInput(path + ": output path is a folder");
  check_parent(p);
}

}  // namespace tessella
