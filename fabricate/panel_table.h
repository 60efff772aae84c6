#pragma once
#include <vector>

#include "fabricate/number_panels.h"
#include "fabricate/place_panel.h"
#include "optimize/panelization.h"

namespace tessella {

/// What a run folder's panels.csv and types.csv list besides the panels' own corners: the type
/// names and panel IDs (number_panels along the installation sequence) and each panel's placement
/// (place_panel). Computed by the caller, so that the run-folder writer only writes.
struct PanelTable {
  PanelNumbering numbering;
  std::vector<PanelPlacement> placements;  ///< per face
};

/// The IDs and placements of `panels` (its surface's topology built here). Deterministic.
PanelTable panel_table(const Panelization& panels);

}  // namespace tessella
