#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "fabricate/package.h"
#include "fabricate/panel_table.h"
#include "optimize/panelization.h"

namespace tessella {

/// What a run folder (docs/architecture.md §4) holds besides the panels: rationalization.json.
struct RunInfo {
  std::string options_json = "{}";  ///< the command's options as a JSON object, written verbatim
  /// A remeshed run's layout (docs/design.md §3.8, docs/architecture.md §4.5: "layout", rationalization.json's first
  /// key, its note first); none for the architect's layout.
  std::optional<LayoutRecord> layout;
  std::string input_path;
  std::string input_sha256;
  int input_faces = 0;
  double input_diagonal = 0.0;      ///< model units
  LengthUnit units = LengthUnit::m;
  Tolerance tolerance;
  std::vector<IterationRecord> history;
  bool met_tolerance = false;
  int iterations = 0;
  double seconds_total = 0.0;
  int result_iteration = 0;         ///< the history entry whose panels the folder holds (0: unknown)
  int design_classes = 0;           ///< the unmoved input met ε with this many classes and the run merged from them (0: grew from one)
  int start_classes = 0;            ///< the kept run grew from this many k-means classes of the unmoved input (0: none)
  int max_types = 0, max_iterations = 0;  ///< the caps the run had (status.max_types/max_iterations; 0: not recorded)
  double max_joint_dev = 0.0;       ///< of the panels in the folder, model units
  double mean_joint_dev = 0.0;
  double surface_dev_max = 0.0;     ///< optimized surface to the input, model units
  double surface_dev_mean = 0.0;
  double boundary_dev_max = 0.0;    ///< boundary vertices to the input boundary curve, model units
  Tolerance surface_tolerance = {0.0, false};  ///< value 0: none
  bool met_joint_tolerance = false; ///< every joint within ε (met_tolerance adds the surface tolerance)
  bool met_surface_tolerance = true;
  std::vector<double> vertex_surface_dev;  ///< #V or empty; written to surface_dev.csv
  std::vector<SweepRecord> sweep;          ///< the surface-tolerance sweep, if one was run
  // What reading the input found (input.* in rationalization.json; 0 / empty in older folders).
  int welded_vertices = 0;                 ///< file vertices merged into another (--weld)
  int unreferenced_vertices = 0;           ///< file vertices no face used: dropped
  int open_seam_edges = 0;                 ///< boundary edges along another: joints nothing checks
  double open_seam_gap = 0.0;              ///< the widest of those gaps, model units
  std::vector<std::string> input_warnings; ///< the warnings printed when the input was read
};

struct RunFolder {
  Panelization panelization;
  RunInfo info;
};

/// Writes surface.obj, panels.csv, types.csv and rationalization.json into `folder` (which must
/// exist; callers stage it with StagedFolder), and surface_dev.csv (vertex, surface_dev_<unit>) when the
/// per-vertex deviations are known. `table` is panel_table(run.panelization): the IDs and
/// placements panels.csv lists. Numbers are written with round-trip precision.
void write_run_folder(const std::string& folder, const RunFolder& run, const PanelTable& table);

/// Reads and validates a run folder: missing files, wrong columns, face counts that do not match
/// surface.obj, type ids out of range and panels not congruent to their type (edge lengths within
/// 1e-6 relative) throw InvalidInput "FILE: problem".
RunFolder read_run_folder(const std::string& folder);

}  // namespace tessella
