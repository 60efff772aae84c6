#pragma once
#include <string>
#include <vector>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"
#include "formats/internal/pdf_canvas.h"
#include "formats/internal/pdf_type_grid.h"
#include "formats/write_drawing_set_pdf.h"

namespace tessella::internal {

/// One sheet of the set, known before any is drawn so that each can say "n of N".
struct SetSheet {
  enum class Kind { cover, register_continued, key_overview, key_tile, types, cutting } kind = Kind::cover;
  /// register_continued: its page of the register (1, 2 …); key_overview: view index; key_tile:
  /// key sheet index; types: its sheet of the type grid; cutting: the first stock sheet of the
  /// page (into CuttingPlan::sheets) and how many the page holds
  int a = 0, b = 0;
  std::string number;  ///< "TS-001"
  std::string title;
  std::string scale;   ///< "1:50", "NTS"
};

/// One line of the drawing register (the cover's lists, continued on register sheets).
struct RegisterRow {
  enum class Kind { heading, sheet, type_header, type } kind = Kind::heading;
  int index = 0;  ///< heading: 0 drawing list, 1 types; sheet: into SetContext::sheets; type: type index
  bool continued = false;  ///< a heading or table header repeated at the top of a column
};
/// The register flowed into columns: pages[0] the cover's register columns, then one page per
/// register sheet; each page a list of columns, each column its rows.
using RegisterPages = std::vector<std::vector<std::vector<RegisterRow>>>;

/// How the cutting pages hold the stock sheets: a grid of slots, one sheet each, at one scale.
struct CuttingGrid {
  int columns = 1, rows = 1;
  int scale = 0;                        ///< 1:scale
  double slot_w_mm = 0, slot_h_mm = 0;  ///< paper: the largest stock size and its header line
};
/// The grid of the plan's stock sheets on `area_w × area_h` paper mm: the smallest standard scale
/// (1:10 … 1:500) at which the median part keeps a 2.5 mm panel ID (font size 0.36 of its inradius
/// on paper) and the largest stock size fits, then as many slots as fit. One slot at 1:500 when
/// nothing fits.
CuttingGrid cutting_grid(const CuttingPlan& plan, const SheetFormat& format, double area_w, double area_h);

/// What every page drawer reads: the package, its plans and the sheet geometry.
struct SetContext {
  const Package& package;
  const CuttingPlan& plan;
  const KeyPlan& key;
  SheetFormat format;
  double area_x = 0, area_y = 0, area_w = 0, area_h = 0;  ///< drawing area, paper mm, y down
  std::vector<SetSheet> sheets;
  TypeGrid type_grid;        ///< which types each type sheet holds, at which scale
  CuttingGrid cutting_grid;  ///< how many stock sheets a cutting sheet holds, at which scale
  RegisterPages register_pages;
  std::vector<int> sheet_of_type;  ///< index into sheets of the sheet that draws each type
  std::vector<std::string> key_sheets_of_type;  ///< per type: the key plan sheets labelling its panels
};

/// Frame, title block and the notes strip left of the title block.
/// `scale` overrides the sheet's own when not empty (pages that pick their scale as they draw).
void draw_sheet_frame(Canvas& canvas, const SetContext& set, int sheet, const std::string& scale = "");
void draw_cover(Canvas& canvas, const SetContext& set);
/// A register sheet: page `page` (1 …) of SetContext::register_pages.
void draw_register_sheet(Canvas& canvas, const SetContext& set, int page);
void draw_key_overview(Canvas& canvas, const SetContext& set, int view);
void draw_key_tile(Canvas& canvas, const SetContext& set, int key_sheet);
/// A type sheet: grid sheet `sheet` of SetContext::type_grid, its types in cells at the sheet's
/// scale, or one type filling the sheet (a grid of one cell). Returns the scale drawn at ("1:10").
std::string draw_type_sheet(Canvas& canvas, const SetContext& set, int sheet);
/// A cutting sheet: `count` stock sheets of the plan from `first`, side by side at one scale,
/// each with its ID, size, yield, parts coloured by type with their panel IDs and the cuts.
/// Returns the scale drawn at ("1:25").
std::string draw_cutting_sheet(Canvas& canvas, const SetContext& set, int first, int count);

/// The text size and room of a type cell on sheets of `format`: 3.5 mm text on A0 and A1 (cap
/// height 2.5 mm, ISO 3098's least for those sizes), 2.5 mm on A2 and A3.
TypeCellRoom type_cell_room(const SheetFormat& format);
/// The revision history a title block shows: job.revisions, or this issue alone when empty.
std::vector<Revision> revision_history(const JobInfo& job);

/// The cover's and the register sheets' columns: how many, how wide, how many rows each.
struct RegisterGeometry {
  double text_mm = 3.0, row_mm = 4.5, column_w_mm = 190.0, gap_mm = 8.0;
  double cover_top_mm = 0.0, sheet_top_mm = 0.0;  ///< y of the first row's baseline
  int columns = 4;        ///< on a register sheet; the cover's first column holds the notes
  int cover_rows = 0, sheet_rows = 0;
};
RegisterGeometry register_geometry(const SetContext& set);
/// The register's rows (every sheet, then every type) flowed into the cover's columns and then
/// register sheets of `geometry` (register_continued sheets must already be in `set.sheets`).
RegisterPages register_pages(const SetContext& set, const RegisterGeometry& geometry);

/// The notes strip (left of the title block): top-left corner and size, paper mm.
struct Strip {
  double x, y, w, h;
};
Strip notes_strip(const SetContext& set);

/// Colours shared by pages: the fill of type t (pale, text stays readable) and of zone z.
Rgb type_colour(int type);
Rgb zone_colour(int zone);
inline constexpr Rgb black{0, 0, 0}, grey{0.45, 0.45, 0.45}, red{0.85, 0.0, 0.0}, blue{0.0, 0.2, 0.75},
    dim_colour{0.55, 0.35, 0.0};

/// The mirror policy in one sentence for every sheet and table.
std::string mirror_policy(const JobInfo& job);
/// The stock sizes as stated on drawings: "3210 x 6000 mm" or "3210 x 6000, 3210 x 2250 mm".
std::string stock_sizes_text(const JobInfo& job);
/// The `--sheet` stock sizes as stated on drawings: "3210 x 6000, 3210 x 2250 mm".
std::string stock_sizes_text(const JobInfo& job);
/// Glass make-up as stated on drawings: job.glass_makeup or "<t> mm monolithic glass".
std::string glass_makeup(const JobInfo& job);

}  // namespace tessella::internal
