#include "cli/common.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <thread>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "core/errors.h"
#include "core/find_open_seams.h"
#include "core/validate_mesh.h"
#include "core/weld_vertices.h"
#include "formats/file_sha256.h"
#include "formats/owned_output_folder.h"
#include "formats/read_mesh.h"

namespace tessella {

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
}

namespace {

std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// Recorded now, printed once the input is accepted: a refused input gets one line, the error.
void warn(LoadedInput& input, const std::string& warning) { input.warnings.push_back("warning: " + warning); }

// Merges coincident vertices of any format (an OBJ triangle soup gave 0 joints and a PASS) and
// drops vertices no face uses, so that stray points do not set the diagonal (issue 20).
void weld_input(LoadedInput& input, const Mesh& read, const CommonOptions& options) {
  double tolerance = -1.0;  // off
  if (options.weld != "off")
    tolerance = parse_tolerance_option("--weld", options.weld, input.units).absolute(used_bounding_box_diagonal(read));
  WeldResult welded = weld_vertices(read, {.tolerance = tolerance});
  input.mesh = std::move(welded.mesh);
  input.vertex_of_file_vertex = std::move(welded.new_index);
  input.welded_vertices = welded.merged_vertices;
  input.unreferenced_vertices = welded.unreferenced_vertices;
  if (welded.merged_vertices > 0)
    input.warnings.push_back("welded " + std::to_string(welded.merged_vertices) + " coincident vertices (within " +
                             shown(tolerance) + " " + options.units + ", --weld " + options.weld + ")");
  if (welded.unreferenced_vertices > 0)
    warn(input,
         std::to_string(welded.unreferenced_vertices) + " vertices used by no face are dropped; the bounding box " +
             "and relative tolerances are of the " + std::to_string(input.mesh.V.rows()) + " used ones");
}

}  // namespace

LoadedInput load_input(const std::string& path, const CommonOptions& options) {
  LoadedInput input;
  input.path = path;
  input.units = parse_length_unit(options.units);
  // glTF is metres by definition (glTF 2.0 §3.1). An explicit other unit contradicts the file:
  // honouring it would make the package disagree with every glTF viewer, ignoring it would drop
  // an option the user gave, so it is refused.
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if ((extension == ".gltf" || extension == ".glb") && input.units != LengthUnit::m)
    throw InvalidInput(path + ": glTF is in metres by definition; --units " + options.units +
                       " does not apply (omit --units, or convert the file)");
  const Mesh read = read_mesh(path, {.triangulate = options.triangulate, .max_faces = options.max_faces});
  try {
    check_coordinates(read);  // before welding: the message names the file's own vertex
  } catch (const InvalidInput& error) {
    throw InvalidInput(path + ": " + error.what());
  }
  weld_input(input, read, options);
  std::string after_weld;
  if (input.welded_vertices > 0)
    after_weld = " (after welding " + std::to_string(input.welded_vertices) +
                 " vertices, which renumbers them; --weld off keeps them apart)";
  try {
    ValidatedMesh validated = validate_mesh(input.mesh, {.max_faces = options.max_faces});
    input.topology = std::move(validated.topology);
    for (const std::string& warning : validated.warnings) warn(input, warning);
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    // Edges are named by vertex numbers, which welding and dropping unused vertices changed.
    if (after_weld.empty() && input.unreferenced_vertices > 0 && message.find("edge (") != std::string::npos)
      after_weld = " (vertex numbers count only the vertices faces use)";
    throw InvalidInput(path + ": " + message + after_weld);
  }
  const double gap = options.seam_gap_mm / (1000.0 * metres_per_unit(input.units));
  const OpenSeams seams = find_open_seams(input.mesh, input.topology, gap);
  input.open_seam_edges = seams.edge_count();
  input.open_seam_gap = seams.widest_gap;
  if (seams.edge_count() > 0)
    warn(input,
         std::to_string(seams.edge_count()) + " boundary edges lie along another boundary edge within " +
             shown(options.seam_gap_mm) + " mm (widest gap " + shown(seams.widest_gap * 1000.0 * metres_per_unit(input.units)) +
             " mm): an open seam, whose joints are not checked; close it in the model or weld it (--weld 1mm)");
  for (const std::string& line : input.warnings) {
    const bool is_warning = line.rfind("warning: ", 0) == 0;
    report(options, (is_warning ? "warning: " : "") + path + ": " + line.substr(is_warning ? 9 : 0));
  }
  input.sha256 = file_sha256(path);
  return input;
}

namespace {

std::string range_text(const NumberRange& r) {
  const auto bound = [](double x) { return std::abs(x) >= 1e308 ? std::string("") : shown(x); };
  if (r.min > -1e308 && r.max < 1e308)
    return std::string(r.min_open ? "above " : "at least ") + bound(r.min) + " and " +
           (r.max_open ? "below " : "at most ") + bound(r.max);
  if (r.min > -1e308) return std::string(r.min_open ? "above " : "at least ") + bound(r.min);
  if (r.max < 1e308) return std::string(r.max_open ? "below " : "at most ") + bound(r.max);
  return "finite";
}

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
        if (number < min || number > max)
          return "'" + text + "' must be " +
                 (max == std::numeric_limits<long long>::max() || max == std::numeric_limits<int>::max()
                      ? "at least " + std::to_string(min)
                      : "between " + std::to_string(min) + " and " + std::to_string(max));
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
        const bool low = range.min_open ? !(number > range.min) : !(number >= range.min);
        const bool high = range.max_open ? !(number < range.max) : !(number <= range.max);
        if (low || high) return "'" + text + "' must be " + range_text(range);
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

double parse_length_option(const std::string& flag, const std::string& text, bool allow_zero) {
  const double mm = parse_length_mm(text, flag);
  if (!(mm > 0) && !(allow_zero && mm == 0))
    throw InvalidInput(flag + " '" + text + "' must be " + (allow_zero ? "non-negative" : "positive"));
  return mm;
}

Tolerance parse_tolerance_option(const std::string& flag, const std::string& text, LengthUnit units) {
  return parse_tolerance(text, units, flag);
}

ThreadLimit::ThreadLimit(int threads) {
  // More workers than cores only costs memory (TBB keeps a stack per worker): capped.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (threads > 0)
    control_ = new tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                       static_cast<size_t>(std::min(threads, cores)));
}

ThreadLimit::~ThreadLimit() { delete static_cast<tbb::global_control*>(control_); }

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
  const std::filesystem::path probe =
      parent / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-probe");
  if (::mkdir(probe.c_str(), 0700) != 0)
    throw InvalidInput(path.string() + ": cannot create anything in " + parent.string() + " (" +
                       std::strerror(errno) + ")");
  ::rmdir(probe.c_str());
}
}  // namespace

void check_output_folder(const std::string& path) {
  std::filesystem::path p(path);
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();  // "out/" is the folder "out"
  // Replaced only when it is tessella's own (its manifest); never a folder of other files.
  check_replaceable_folder(path);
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
