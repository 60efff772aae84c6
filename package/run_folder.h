#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "fabricate/package.h"
#include "fabricate/panel_table.h"
#include "optimize/panelization.h"

namespace tessella {

struct RunFolder {
  Panelization panelization;
  RunRecord info;
};

/// Writes surface.obj, panels.csv, types.csv and rationalization.json into `folder` (which must
/// exist; callers stage it with StagedFolder), and surface_dev.csv (vertex, surface_dev_<unit>) when the
/// per-vertex deviations are known. `table` is panel_table(run.panelization): the IDs and
/// placements panels.csv lists. Numbers are written with round-trip precision.
void write_run_folder(const std::string& folder, const RunFolder& run, const PanelTable& table);

/// What read_run_folder checks beyond what it needs to read the folder.
struct RunFolderChecks {
  /// types.csv's counts against panels.csv. The audit turns this off: it rewrites types.csv from
  /// the panels and names a tampered count as a difference (exit 1) instead of a bad input.
  bool declared_counts = true;
};

/// Reads and validates a run folder: missing files, wrong columns, face counts that do not match
/// surface.obj, type ids out of range and panels not congruent to their type (edge lengths within
/// 1e-6 relative) throw InvalidInput "FILE: problem".
RunFolder read_run_folder(const std::string& folder, const RunFolderChecks& checks = {});

}  // namespace tessella
