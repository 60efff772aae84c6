#include "cli/common.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <thread>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "core/errors.h"
#include "core/validate_mesh.h"
#include "formats/file_sha256.h"
#include "formats/owned_output_folder.h"
#include "formats/read_mesh.h"

namespace tessella {

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("--units", options.units, "model units of the input: m, mm, cm, in, ft (glTF is always m)")
      ->capture_default_str()
      ->check(CLI::IsMember({"m", "mm", "cm", "in", "ft"}));
  command.add_flag("--triangulate", options.triangulate, "accept polygons and triangulate them");
  command.add_option("--max-faces", options.max_faces, "refuse inputs with more faces")
      ->capture_default_str()
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()));
  command.add_option("--threads", options.threads, "worker threads (0: all cores; at most the core count)")
      ->capture_default_str()
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  command.add_flag("--quiet", options.quiet, "no progress on stderr");
  command.add_flag("--json", options.json, "print one JSON summary object on stdout");
}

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
  input.mesh = read_mesh(path, {.triangulate = options.triangulate, .max_faces = options.max_faces});
  try {
    ValidatedMesh validated = validate_mesh(input.mesh, {.max_faces = options.max_faces});
    input.topology = std::move(validated.topology);
    for (const std::string& warning : validated.warnings) report(options, "warning: " + path + ": " + warning);
  } catch (const InvalidInput& error) {
    throw InvalidInput(path + ": " + error.what());
  }
  input.sha256 = file_sha256(path);
  return input;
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
