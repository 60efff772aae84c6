#pragma once
#include <string>
#include <vector>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"
#include "formats/internal/pdf_canvas.h"
#include "formats/write_drawing_set_pdf.h"

namespace tessella::internal {

/// One sheet of the set, known before any is drawn so that each can say "n of N".
struct SetSheet {
  enum class Kind { cover, key_overview, key_tile, type, cutting } kind = Kind::cover;
  int a = 0, b = 0;  ///< key_overview: view index; key_tile: sheet index; type: type; cutting: stock sheet
  std::string number;  ///< "TS-001"
  std::string title;
  std::string scale;   ///< "1:50", "NTS"
};

/// What every page drawer reads: the package, its plans and the sheet geometry.
struct SetContext {
  const Package& package;
  const CuttingPlan& plan;
  const KeyPlan& key;
  SheetFormat format;
  double area_x = 0, area_y = 0, area_w = 0, area_h = 0;  ///< drawing area, paper mm, y down
  std::vector<SetSheet> sheets;
};

/// Frame, title block and the notes strip left of the title block.
/// `scale` overrides the sheet's own when not empty (pages that pick their scale as they draw).
void draw_sheet_frame(Canvas& canvas, const SetContext& set, int sheet, const std::string& scale = "");
void draw_cover(Canvas& canvas, const SetContext& set);
void draw_key_overview(Canvas& canvas, const SetContext& set, int view);
void draw_key_tile(Canvas& canvas, const SetContext& set, int key_sheet);
/// These two return the scale they drew at ("1:10").
std::string draw_type_sheet(Canvas& canvas, const SetContext& set, int type);
std::string draw_cutting_sheet(Canvas& canvas, const SetContext& set, int sheet);
/// The largest standard scale 1:n (n from 1 up) at which width × height model mm fit width_room ×
/// height_room paper mm; 1:5000 when nothing fits.
int fitting_scale(double width_mm, double height_mm, double width_room_mm, double height_room_mm);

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
/// Glass make-up as stated on drawings: job.glass_makeup or "<t> mm monolithic glass".
std::string glass_makeup(const JobInfo& job);

}  // namespace tessella::internal
