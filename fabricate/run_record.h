#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "fabricate/repeat_share.h"
#include "optimize/layout_quality.h"
#include "optimize/run_history.h"

namespace tessella {

/// What one layout gave when rationalized at the run's tolerances (rationalization.json's
/// layout.remeshed and layout.architect, docs/design.md §3.8): the layout as it was before the
/// loop, and the loop's outcome. Lengths in model units.
struct LayoutOutcome {
  LayoutQuality quality;            ///< the layout before rationalizing (angles, edges, areas, its own deviations)
  int types = 0;
  RepeatShare repeat;               ///< how many of its panels share their type
  bool met_tolerance = false;       ///< every joint within ε and the surface within its tolerance of the design
  double max_joint_dev = 0.0;
  double surface_dev_max = 0.0;     ///< the rationalized nodes and panel corners to the design surface
  int iterations = 0;
  double seconds = 0.0;             ///< the loop's (and, for the remeshed layout, the remesh's)
};

/// A remeshed run's layout (rationalization.json's "layout", docs/design.md §3.8, docs/architecture.md §4.5): the note
/// every output of the package states first, the lattice, and both layouts' outcomes for the side
/// by side. Read once from the run folder (read_run_folder); the writers only write it.
struct LayoutRecord {
  std::string note;                 ///< "layout: remeshed at 0.7439 m from roof.obj"
  double edge_length = 0.0;         ///< the target edge, model units
  std::string flattening;           ///< the flattening the lattice was laid in (conformal, ARAP, plan)
  int symmetry_order = 1;           ///< the wedges the layout was turned round from (1: laid out whole)
  bool mirror_symmetric = false;    ///< each wedge also halved at a mirror plane and reflected
  int bays = 0;                     ///< the equal bays the layout was moved on over (0: none)
  double direction_deg = 0.0;       ///< the lattice's direction in the flattening
  double offset = 0.0;              ///< the lattice's offset, in lattice steps
  int estimated_classes = 0;        ///< distinct shapes at ε of the lattice the search kept
  std::array<double, 2> flattening_area_ratio{1.0, 1.0};  ///< the flattening's area distortion, 5th and 95th percentile
  double remesh_seconds = 0.0;
  LayoutOutcome remeshed;
  std::optional<LayoutOutcome> architect;  ///< the architect's own layout at the same tolerances; none: not compared
};

/// The record of one run: what rationalization.json holds (docs/architecture.md §4.5), defined once. The run
/// folder, the package (Package::run) and the Python result embed it; package/run_record_json.cpp
/// is its one reader and writer, by one field table. The run's figures are the loop's own
/// (RunFigures): the record is one, not a copy of them.
struct RunRecord : RunFigures {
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
  Tolerance surface_tolerance = {0.0, false};  ///< value 0: none
  std::vector<double> vertex_surface_dev;  ///< #V or empty; written to surface_dev.csv
  std::vector<SweepRecord> sweep;          ///< the surface-tolerance sweep, if one was run
  // What reading the input found (input.* in rationalization.json; 0 / empty in older folders).
  int welded_vertices = 0;                 ///< file vertices merged into another (--weld)
  int unreferenced_vertices = 0;           ///< file vertices no face used: dropped
  int open_seam_edges = 0;                 ///< boundary edges along another: joints nothing checks
  double open_seam_gap = 0.0;              ///< the widest of those gaps, model units
  std::vector<std::string> input_warnings; ///< the warnings printed when the input was read
};

}  // namespace tessella
