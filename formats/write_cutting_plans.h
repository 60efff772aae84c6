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

/// Writes the stock-sheet layouts of `plan` (computed by cutting_plan() for `package`) into
/// `folder`: per type and sheet `T01-sheet01.svg` and `.dxf` at 1:1 in mm with the sheet corner
/// at the origin (sheet outline on OUTLINE, origin cross and sheet size on DIM, each part's cut
/// outline as a closed 3-vertex polyline on CUT, its panel ID as TEXT on LABEL, a summary below
/// the sheet), and `plan.csv` with one row per type and sheet:
/// type_id, sheet, sheets_of_type, file_stem, sheet_width_mm, sheet_height_mm, kerf_mm, joint_mm,
/// parts, front_parts, back_parts, parts_per_sheet, part_cut_area_mm2, yield_pct (this sheet's
/// cut-outline area / sheet area), type_yield_pct (over all sheets of the type), layout,
/// panel_ids (space-separated, in placing order). Files are written atomically and
/// deterministically; `folder` is created if missing. Returns the files written; throws IoError.
std::vector<std::filesystem::path> write_cutting_plans(const Package& package,
                                                       const CuttingPlan& plan,
                                                       const std::filesystem::path& folder,
                                                       const CuttingPlanFilesOptions& options = {});

}  // namespace tessella
