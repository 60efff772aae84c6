#pragma once
#include <array>
#include <filesystem>
#include <string>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"

namespace tessella {

/// ISO 216 sheets, used landscape.
enum class SheetSize { a0, a1, a2, a3 };

struct SheetFormat {
  const char* name = "A1";
  double width_mm = 841.0, height_mm = 594.0;  ///< landscape
};
SheetFormat sheet_format(SheetSize size);

/// Paper room for a drawing on a sheet: inside the ISO 5457 frame (20 mm filing margin on the left,
/// 10 mm elsewhere) less 5 mm clearance, above the 180 mm × 50 mm title block. {width, height} mm.
std::array<double, 2> drawing_area_mm(SheetSize size);

/// How the type sheets hold the types (`--type-sheets`): several to a sheet at one scale, or
/// one type per sheet.
enum class TypeSheets { packed, one };

struct DrawingSetOptions {
  SheetSize sheet = SheetSize::a1;
  TypeSheets type_sheets = TypeSheets::packed;
};

/// Writes the drawing set `path` (drawings/set.pdf) with cairo: one landscape ISO sheet per page,
/// each in a frame with a title block (project, client, title, drawing number PREFIX-NNN,
/// revision, status, date, drawn, checked, scale, sheet n of N, size; from package.job) and the
/// revision history beside it. Pages in order: the cover (the set's sheet count, general notes,
/// mirror policy and the drawing register — every sheet of the set, then every type with its
/// sizes and the sheet it is drawn on — flowed down columns and continued on register sheets
/// when the cover is full; a remeshed run's layout note under the project line and as the first
/// general note); the key plans of `key` — per view an overview with zones and the sheet grid
/// when it takes more than one sheet, then one sheet per window with every panel's ID, type
/// colour, face mark and sequence number (a panel across a match line on both sheets), zone
/// edges, zone starts and closing panels; the type sheets (packed: a grid of types per sheet at
/// one scale, each with its ID, quantities, face mark and the cut outline dimensioned CUT, the
/// nominal as reference and the angles; one: one type per sheet); the cutting sheets of `plan`.
/// Text is real PDF text. The PDF's dates are job.issue_date, so the same package gives the same
/// bytes. Written atomically. Returns the number of sheets written (the report states it). Throws
/// IoError when cairo or the file system fails.
int write_drawing_set_pdf(const std::filesystem::path& path, const Package& package,
                           const CuttingPlan& plan, const KeyPlan& key,
                           const DrawingSetOptions& options = {});

}  // namespace tessella
