#include <algorithm>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

using Vec = Eigen::Vector2d;

Vec incenter(const std::array<Vec, 3>& t) {
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  return (a * t[0] + b * t[1] + c * t[2]) / (a + b + c);
}

}  // namespace

std::string draw_cutting_sheet(Canvas& canvas, const SetContext& set, int t, int sheet_index) {
  const TypeCuttingPlan& tp = set.plan.types[t];
  const SheetLayout& sheet = tp.sheets[sheet_index];
  const JobInfo& job = set.package.job;
  const double W = tp.sheet_width_mm, H = tp.sheet_height_mm;
  const double margin = 22.0;  // paper room for the sheet dimensions
  const int scale = fitting_scale(W, H, set.area_w - 2 * margin, set.area_h - 2 * margin);
  const double s = 1.0 / scale;
  const double x0 = set.area_x + margin, y1 = set.area_y + margin + H * s;  // sheet origin bottom-left
  const auto map = [&](const Vec& p) { return PaperPoint(x0 + p.x() * s, y1 - p.y() * s); };
  canvas.stroke_polyline({map({0, 0}), map({W, 0}), map({W, H}), map({0, H})}, true, 0.5, black);
  if (tp.edge_margin_mm > 0) {
    const double m = tp.edge_margin_mm;
    canvas.stroke_polyline({map({m, m}), map({W - m, m}), map({W - m, H - m}), map({m, H - m})}, true, 0.25, grey,
                           4.0);
  }
  // Outside the sheet: below it and to its left (the offset is to the left of a→b on paper).
  draw_dimension(canvas, map({0, 0}), map({W, 0}), -10.0, fixed(W, 1), 3.0, dim_colour);
  draw_dimension(canvas, map({0, H}), map({0, 0}), -10.0, fixed(H, 1), 3.0, dim_colour);
  canvas.line(map({0, 0}) + PaperPoint(-4, 0), map({0, 0}) + PaperPoint(4, 0), 0.25, black);
  canvas.line(map({0, 0}) + PaperPoint(0, -4), map({0, 0}) + PaperPoint(0, 4), 0.25, black);
  canvas.text(map({0, 0}) + PaperPoint(-2, 5), 2.5, "origin 0,0", Anchor::right);

  const double inradius_paper = tp.cut.cut_inradius_mm * s;
  const double label = std::clamp(0.42 * inradius_paper, 1.2, 3.5);
  int backs = 0;
  for (const PlacedPart& part : sheet.parts) {
    std::vector<PaperPoint> tri{map(part.corners_mm[0]), map(part.corners_mm[1]), map(part.corners_mm[2])};
    canvas.fill_polygon(tri, type_colour(t));
    canvas.stroke_polyline(tri, true, 0.3, red);
    const PaperPoint c = map(incenter(part.corners_mm));
    canvas.text(c + PaperPoint(0, 0.2 * label), label, part.panel_id, Anchor::centre, true);
    canvas.text(c + PaperPoint(0, 1.25 * label), 0.8 * label, part.is_back ? "B" : "F", Anchor::centre, false,
                part.is_back ? blue : black);
    backs += part.is_back ? 1 : 0;
  }

  const bool large = set.format.width_mm > 600;
  const int parts = static_cast<int>(sheet.parts.size());
  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "Type " + tp.type_id + ", stock sheet " + std::to_string(sheet.number) + " of " +
                   std::to_string(tp.sheet_count) + ": " + std::to_string(parts) + " parts (" +
                   std::to_string(parts - backs) + " F, " + std::to_string(backs) + " B), yield " +
                   fixed(sheet.yield_pct, 1) + " %. Sheet " + fixed(W, 0) + " x " + fixed(H, 0) + " mm" +
                   (tp.edge_margin_mm > 0 ? ", edge trim " + fixed(tp.edge_margin_mm, 0) + " mm (dashed)" : "") +
                   ", kerf " + fixed(tp.kerf_mm, 1) + " mm. Red = cut outline (nominal inset by " +
                   fixed(tp.cut.inset_mm, 1) + " mm). Every part is cut with the type's front face up and etched "
                   "with its panel ID; parts marked B are installed turned over (back face out). Glass: " +
                   glass_makeup(job) + ". Layout: " + tp.layout + ". 1:1 files: cutting/" + tp.type_id + "-sheet" +
                   (sheet.number < 10 ? "0" : "") + std::to_string(sheet.number) + ".dxf / .svg.");
  return "1:" + std::to_string(scale);
}

}  // namespace tessella::internal
