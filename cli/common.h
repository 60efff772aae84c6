#pragma once
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"

namespace CLI {
class App;
}

namespace tessella {

/// Options every subcommand takes (docs/design.md (first design §7)).
struct CommonOptions {
  std::string units = "m";
  bool triangulate = false;
  long long max_faces = 5'000'000;
  int threads = 0;  ///< 0: all cores
  bool quiet = false;
  bool json = false;
};

void add_common_options(CLI::App& command, CommonOptions& options);

/// A validated input mesh with its topology; warnings already reported on stderr.
struct LoadedInput {
  std::string path;
  Mesh mesh;
  Topology topology;
  LengthUnit units = LengthUnit::m;
  std::string sha256;
};

/// Reads and validates an input mesh (at most options.max_faces faces, checked while reading); a
/// glTF/GLB input with --units other than m is refused (glTF is metres). InvalidInput/IoError
/// messages start with the path.
LoadedInput load_input(const std::string& path, const CommonOptions& options);

/// Limits the worker threads of TBB for the lifetime of the returned handle (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  void* control_ = nullptr;
};

/// Progress and warnings go to stderr unless quiet.
void report(const CommonOptions& options, const std::string& line);

/// Throws InvalidInput when `path` exists and is not a folder, or is a folder tessella may not
/// replace (check_replaceable_folder: not its own), or its parent folder is missing or not writable.
void check_output_folder(const std::string& path);
/// Throws InvalidInput when `input` is one of the files of the tessella folder `output` (its
/// manifest lists it), which writing `output` would replace: no command writes over its input.
void check_output_keeps_input(const std::string& output, const std::string& input);
/// Throws InvalidInput when `path` is an existing folder or its parent folder is missing.
void check_output_file(const std::string& path);

}  // namespace tessella
