#pragma once
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "package/run_folder.h"

namespace tessella {

/// How an input mesh is read and prepared (the input flags every `tessella` command takes; the
/// Python binding's read_mesh keywords).
struct LoadInputOptions {
  std::string units = "m";  ///< model units: m, mm, cm, in or ft (glTF is always m)
  bool triangulate = false;  ///< accept polygons (ear clipping in each polygon's best-fit plane)
  /// Coincident vertices are merged within this (a length or a share of the diagonal), or "off";
  /// 1e-6 of the diagonal: docs/design.md §6.
  std::string weld = "0.0001%";
  /// Boundary edges this close to another boundary edge form an open seam (warned, recorded):
  /// three joint widths, millimetres (`tessella run` takes it from --joint).
  double seam_gap_mm = 36.0;
  long long max_faces = 5'000'000;
};

/// A validated input mesh with its topology and what preparing it found.
struct LoadedInput {
  std::string path;                     ///< the file, or the name arrays go by
  Mesh mesh;                            ///< welded, unreferenced vertices dropped
  Topology topology;
  LengthUnit units = LengthUnit::m;
  std::string sha256;                   ///< of the file's bytes; empty for arrays
  std::vector<int> vertex_of_file_vertex;  ///< the file's vertex i is mesh vertex [i] (-1: dropped)
  int welded_vertices = 0;              ///< file vertices merged into another
  int unreferenced_vertices = 0;        ///< file vertices no face uses (dropped)
  int open_seam_edges = 0;              ///< boundary edges along another boundary edge (a crack)
  double open_seam_gap = 0.0;           ///< the widest of their gaps, model units
  /// "warning: …" or a note, without the path: for the caller to report; recorded in the run.
  std::vector<std::string> warnings;
};

/// Prepares a mesh read from `path` (or built in memory; `path` then names it in messages):
/// checks its coordinates (naming the file's vertex), welds it (options.weld), drops unreferenced
/// vertices, validates it and looks for open seams (warned, not refused). Prints nothing. Throws
/// InvalidInput "PATH: problem".
LoadedInput prepare_input(const Mesh& read, const std::string& path, const LoadInputOptions& options);

/// Reads an input mesh (at most options.max_faces faces, checked while reading) and prepares it
/// (prepare_input); sha256 is the file's. A glTF/GLB input with units other than m is refused
/// (glTF is metres). InvalidInput/IoError messages start with the path.
LoadedInput load_input(const std::string& path, const LoadInputOptions& options);

/// RunRecord fields common to every command that makes a run folder from `input`.
RunRecord make_run_info(const LoadedInput& input, const std::string& options_json, const Tolerance& tolerance);

}  // namespace tessella
