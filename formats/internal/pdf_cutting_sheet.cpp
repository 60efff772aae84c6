#include <algorithm>
#include <map>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

using Vec = Eigen::Vector2d;

Vec incenter(const std::array<Vec, 3>& t) {
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  return (a * t[0] + b * t[1] + c * t[2]) / (a + b + c);
}

double inradius(const std::array<Vec, 3>& t) {
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  const double area = 0.5 * std::abs((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
  return 2 * area / (a + b + c);
}

}  // namespace

std::string stock_sizes_text(const JobInfo& job) {
  std::string text;
  for (const StockSize& s : job.stock_sizes)
    text += (text.empty() ? "" : ", ") + fixed(s.width_mm, 0) + " x " + fixed(s.height_mm, 0);
  return text + " mm";
}

// One stock sheet per page, parts coloured by type (the layout the 1:1 files cutting/Snn hold).
std::string draw_cutting_sheet(Canvas& canvas, const SetContext& set, int sheet_index) {
  const CuttingPlan& plan = set.plan;
  const SheetLayout& sheet = plan.sheets[sheet_index];
  const JobInfo& job = set.package.job;
  const double W = sheet.width_mm, H = sheet.height_mm;
  const double margin = 22.0;  // paper room for the sheet dimensions
  const int scale = fitting_scale(W, H, set.area_w - 2 * margin, set.area_h - 2 * margin);
  const double s = 1.0 / scale;
  const double x0 = set.area_x + margin, y1 = set.area_y + margin + H * s;  // sheet origin bottom-left
  const auto map = [&](const Vec& p) { return PaperPoint(x0 + p.x() * s, y1 - p.y() * s); };
  canvas.stroke_polyline({map({0, 0}), map({W, 0}), map({W, H}), map({0, H})}, true, 0.5, black);
  if (const double m = plan.edge_margin_mm; m > 0)
    canvas.stroke_polyline({map({m, m}), map({W - m, m}), map({W - m, H - m}), map({m, H - m})}, true, 0.25, grey,
                           4.0);
  // Outside the sheet: below it and to its left (the offset is to the left of a→b on paper).
  draw_dimension(canvas, map({0, 0}), map({W, 0}), -10.0, fixed(W, 1), 3.0, dim_colour);
  draw_dimension(canvas, map({0, H}), map({0, 0}), -10.0, fixed(H, 1), 3.0, dim_colour);
  canvas.line(map({0, 0}) + PaperPoint(-4, 0), map({0, 0}) + PaperPoint(4, 0), 0.25, black);
  canvas.line(map({0, 0}) + PaperPoint(0, -4), map({0, 0}) + PaperPoint(0, 4), 0.25, black);
  canvas.text(map({0, 0}) + PaperPoint(-2, 5), 2.5, "origin 0,0", Anchor::right);

  for (const Cut& cut : sheet.cuts) canvas.line(map(cut.from_mm), map(cut.to_mm), 0.1, grey);
  int backs = 0;
  std::map<int, int> types;
  for (const PlacedPart& part : sheet.parts) {
    std::vector<PaperPoint> tri{map(part.corners_mm[0]), map(part.corners_mm[1]), map(part.corners_mm[2])};
    canvas.fill_polygon(tri, type_colour(part.type));
    canvas.stroke_polyline(tri, true, 0.3, red);
    const double label = std::clamp(0.42 * inradius(part.corners_mm) * s, 1.2, 3.5);
    const PaperPoint c = map(incenter(part.corners_mm));
    canvas.text(c + PaperPoint(0, 0.2 * label), label, part.panel_id, Anchor::centre, true);
    canvas.text(c + PaperPoint(0, 1.25 * label), 0.8 * label, part.is_back ? "B" : "F", Anchor::centre, false,
                part.is_back ? blue : black);
    backs += part.is_back ? 1 : 0;
    ++types[part.type];
  }

  const bool large = set.format.width_mm > 600;
  const int parts = static_cast<int>(sheet.parts.size());
  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "Stock sheet " + sheet.id + " of " + std::to_string(plan.sheets.size()) + ": " + std::to_string(parts) +
                   " parts of " + std::to_string(types.size()) + " types (" + std::to_string(parts - backs) + " F, " +
                   std::to_string(backs) + " B), sheet yield " + fixed(sheet.yield_pct, 1) + " %, plan yield " +
                   fixed(plan.yield_pct, 1) + " %. Sheet " + fixed(W, 0) + " x " + fixed(H, 0) + " mm" +
                   (plan.edge_margin_mm > 0 ? ", edge trim " + fixed(plan.edge_margin_mm, 0) + " mm (dashed)" : "") +
                   ", kerf " + fixed(plan.kerf_mm, 1) + " mm. Red = cut outline (nominal inset by " +
                   fixed(job.joint_width_mm / 2, 1) + " mm); grey = the " + std::to_string(sheet.cuts.size()) +
                   " score-and-break cuts (numbered in cutting/" + sheet.id + ".dxf). Every part is cut with its "
                   "type's front face up and etched with its panel ID; parts marked B are installed turned over. "
                   "Glass: " + glass_makeup(job) + ". Layout: " + sheet.layout + ". 1:1 files: cutting/" + sheet.id +
                   ".dxf / .svg.");
  return "1:" + std::to_string(scale);
}

}  // namespace tessella::internal
