#pragma once
#include <filesystem>
#include <vector>

#include "fabricate/cutting_plan.h"
#include "fabricate/package.h"
#include "formats/write_drawings.h"

namespace tessella {

struct CuttingPlanFilesOptions {
  DxfVersion dxf_version = DxfVersion::r2000;
  SvgColours colours;
};

/// Writes the stock sheets of `plan` (computed by cutting_plan() for `package`) into `folder`: per
/// sheet `S01.svg` and `S01.dxf` at 1:1 in mm with the sheet corner at the origin — sheet outline
/// on OUTLINE; trim line, origin cross and sheet size on DIM; each part's cut outline as a closed
/// 3-vertex polyline on CUT with its panel ID and type as TEXT on LABEL (and the ID etched on
/// ETCH); the cut sequence as lines on SCORE, each numbered in cutting order; a summary below the
/// sheet with the sheet's and the plan's yield — and `plan.csv` with one row per sheet and type
/// (docs/architecture.md §5.13). Files are written atomically and deterministically; `folder` is
/// created if missing. Returns the files written; throws IoError.
std::vector<std::filesystem::path> write_cutting_plans(const Package& package,
                                                       const CuttingPlan& plan,
                                                       const std::filesystem::path& folder,
                                                       const CuttingPlanFilesOptions& options = {});

}  // namespace tessella
