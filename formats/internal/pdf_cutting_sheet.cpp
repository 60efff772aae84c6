#include <algorithm>
#include <cmath>
#include <map>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

using Vec = Eigen::Vector2d;

// A part's panel ID is drawn at least this large (font size, mm): the scale is chosen so that
// the median part holds it.
constexpr double least_label_mm = 2.5;
// Font size per mm of the part's inradius on paper: the ID then spans at most the part's width
// at its incentre (about 3.5 inradii for a near-equilateral part).
constexpr double label_per_inradius = 0.36;
constexpr double slot_gap_mm = 6.0;  // between stock sheets on a page
constexpr std::array<int, 7> cutting_scales{10, 20, 25, 50, 100, 200, 500};

double header_mm(const SheetFormat& format) { return format.width_mm > 600 ? 9.0 : 7.0; }

std::string order_text(const CuttingPlan& plan) {
  std::string text;
  for (size_t i = 0; i < plan.stock.size(); ++i)
    text += (i ? ", " : "") + fixed(plan.stock[i].width_mm, 0) + " x " + fixed(plan.stock[i].height_mm, 0) + " mm (" +
            std::to_string(i < plan.sheets_per_stock.size() ? plan.sheets_per_stock[i] : 0) + ")";
  return text;
}

// One stock sheet in its slot: header (ID, size, parts, yield), outline, trim, cuts, parts.
void draw_stock_sheet(Canvas& canvas, const SetContext& set, const SheetLayout& sheet, double x, double y,
                      double s) {
  const bool large = set.format.width_mm > 600;
  const double W = sheet.width_mm, H = sheet.height_mm, text = large ? 3.0 : 2.2;
  canvas.text({x, y + 1.1 * text}, 1.4 * text, sheet.id, Anchor::left, true);
  canvas.text({x + canvas.text_width(sheet.id, 1.4 * text, true) + 2.0, y + 1.1 * text}, text,
              fixed(W, 0) + " x " + fixed(H, 0) + ", " + std::to_string(sheet.parts.size()) + " parts, yield " +
                  fixed(sheet.yield_pct, 1) + " %");
  const double top = y + header_mm(set.format);
  const auto map = [&](const Vec& p) { return PaperPoint(x + p.x() * s, top + (H - p.y()) * s); };
  canvas.stroke_polyline({map({0, 0}), map({W, 0}), map({W, H}), map({0, H})}, true, 0.4, black);
  if (const double m = set.plan.edge_margin_mm; m > 0)
    canvas.stroke_polyline({map({m, m}), map({W - m, m}), map({W - m, H - m}), map({m, H - m})}, true, 0.18, grey,
                           3.0);
  // Fills by type, then the cuts and the cut outlines, each in one operation; the IDs on top.
  std::map<int, PathBatch> fills;
  PathBatch cuts, outlines;
  for (const PlacedPart& part : sheet.parts) {
    const std::vector<PaperPoint> tri{map(part.corners_mm[0]), map(part.corners_mm[1]), map(part.corners_mm[2])};
    fills[part.type].add(tri, true);
    outlines.add(tri, true);
  }
  for (const auto& [type, batch] : fills) canvas.fill(batch, type_colour(type));
  for (const Cut& cut : sheet.cuts) cuts.add_line(map(cut.from_mm), map(cut.to_mm));
  canvas.stroke(cuts, 0.1, grey);
  canvas.stroke(outlines, 0.2, red);
  for (const PlacedPart& part : sheet.parts) {
    const PartIncircle circle = part_incircle(part);
    const double label = std::clamp(label_per_inradius * circle.radius * s, 1.2, 3.5);
    const PaperPoint c = map(circle.center);
    canvas.text(c + PaperPoint(0, 0.2 * label), label, part.panel_id, Anchor::centre, true);
    canvas.text(c + PaperPoint(0, 1.2 * label), 0.8 * label, part.is_back ? "B" : "F", Anchor::centre, false,
                part.is_back ? blue : black);
  }
}

}  // namespace

std::string stock_sizes_text(const JobInfo& job) {
  std::string text;
  for (const StockSize& s : job.stock_sizes)
    text += (text.empty() ? "" : ", ") + fixed(s.width_mm, 0) + " x " + fixed(s.height_mm, 0);
  return text + " mm";
}

CuttingGrid cutting_grid(const CuttingPlan& plan, const SheetFormat& format, double area_w, double area_h) {
  CuttingGrid grid;
  if (plan.sheets.empty()) return grid;
  double W = 0, H = 0;
  std::vector<double> radii;
  for (const SheetLayout& sheet : plan.sheets) {
    W = std::max(W, sheet.width_mm), H = std::max(H, sheet.height_mm);
    for (const PlacedPart& part : sheet.parts) radii.push_back(part_incircle(part).radius);
  }
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  const double median = radii.empty() ? 0.0 : radii[radii.size() / 2];
  // The smallest drawing whose median part still holds its ID at least_label_mm, and that fits.
  for (const int scale : cutting_scales) {
    const double w = W / scale, h = H / scale + header_mm(format);
    const int columns = static_cast<int>((area_w + slot_gap_mm) / (w + slot_gap_mm));
    const int rows = static_cast<int>((area_h + slot_gap_mm) / (h + slot_gap_mm));
    if (columns < 1 || rows < 1) continue;
    const bool legible = label_per_inradius * median / scale >= least_label_mm;
    if (!legible && grid.scale > 0) break;
    grid = {columns, rows, scale, w, h};
  }
  if (grid.scale == 0) grid = {1, 1, cutting_scales.back(), W / cutting_scales.back(), H / cutting_scales.back()};
  return grid;
}

std::string draw_cutting_sheet(Canvas& canvas, const SetContext& set, int first, int count) {
  const CuttingPlan& plan = set.plan;
  const CuttingGrid& grid = set.cutting_grid;
  const double s = 1.0 / grid.scale;
  // The slots centred across the drawing area, rows from the top.
  const int columns = std::min(grid.columns, count);
  const double x0 = set.area_x + 0.5 * (set.area_w - columns * grid.slot_w_mm - (columns - 1) * slot_gap_mm);
  int parts = 0, backs = 0;
  std::map<int, int> types;
  for (int i = 0; i < count; ++i) {
    const SheetLayout& sheet = plan.sheets[first + i];
    const int column = i % grid.columns, row = i / grid.columns;
    draw_stock_sheet(canvas, set, sheet, x0 + column * (grid.slot_w_mm + slot_gap_mm),
                     set.area_y + row * (grid.slot_h_mm + slot_gap_mm), s);
    for (const PlacedPart& part : sheet.parts) ++parts, backs += part.is_back ? 1 : 0, ++types[part.type];
  }
  const JobInfo& job = set.package.job;
  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, set.format.width_mm > 600 ? 2.5 : 2.0,
               "Stock sheets " + plan.sheets[first].id + " to " + plan.sheets[first + count - 1].id + " of " +
                   std::to_string(plan.sheets.size()) + " at 1:" + std::to_string(grid.scale) + ": " +
                   std::to_string(parts) + " parts of " + std::to_string(types.size()) + " types (" +
                   std::to_string(parts - backs) + " F, " + std::to_string(backs) + " B). Order: " +
                   order_text(plan) + "; plan yield " + fixed(plan.yield_pct, 1) + " % (cut glass / stock " +
                   "ordered). Fill colour = panel type; red = cut outline (nominal inset by " +
                   fixed(job.joint_width_mm / 2, 1) + " mm); grey = score-and-break cuts, in order in cutting/Snn.dxf" +
                   (plan.edge_margin_mm > 0 ? "; dashed = edge trim " + fixed(plan.edge_margin_mm, 0) + " mm" : "") +
                   "; kerf " + fixed(plan.kerf_mm, 1) + " mm. Every part is cut front face up and etched with its "
                   "panel ID; parts marked B are installed turned over. Glass: " + glass_makeup(job) +
                   ". 1:1 files: cutting/Snn.dxf / .svg.");
  return "1:" + std::to_string(grid.scale);
}

}  // namespace tessella::internal
