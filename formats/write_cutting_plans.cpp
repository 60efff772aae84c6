#include "formats/write_cutting_plans.h"

#include <algorithm>
#include <map>
#include <sstream>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "formats/internal/draw_dxf.h"
#include "formats/internal/draw_model.h"
#include "formats/internal/draw_svg.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/stroke_font.h"

namespace tessella {

namespace {

using internal::Drawing;
using internal::DrawLayer;
using internal::fixed;
using internal::TextAlign;
using Vec = Eigen::Vector2d;

void draw_sheet_frame(Drawing& d, const CuttingPlan& plan, const SheetLayout& sheet, double th) {
  const double W = sheet.width_mm, H = sheet.height_mm;
  d.add_path(DrawLayer::outline, {Vec(0, 0), Vec(W, 0), Vec(W, H), Vec(0, H)}, true);
  if (const double m = plan.edge_margin_mm; m > 0)  // the trim line: parts stay inside it
    d.add_path(DrawLayer::dim, {Vec(m, m), Vec(W - m, m), Vec(W - m, H - m), Vec(m, H - m)}, true);
  // Origin cross at the sheet corner and the sheet size, outside the sheet.
  const double arm = 1.5 * th;
  d.add_line(DrawLayer::dim, Vec(-arm, 0), Vec(arm, 0));
  d.add_line(DrawLayer::dim, Vec(0, -arm), Vec(0, arm));
  d.add_text({DrawLayer::label, Vec(-0.5 * th, -1.5 * th), th, "origin 0,0", 0.0, TextAlign::right});
  const double off = 3.0 * th;
  d.add_line(DrawLayer::dim, Vec(0, -off), Vec(W, -off));
  d.add_line(DrawLayer::dim, Vec(W, -0.5 * th), Vec(W, -off - 0.5 * th));
  d.add_text({DrawLayer::dim, Vec(W / 2, -off + 0.4 * th), th, fixed(W, 1), 0.0, TextAlign::centre});
  d.add_line(DrawLayer::dim, Vec(-off, 0), Vec(-off, H));
  d.add_line(DrawLayer::dim, Vec(-0.5 * th, H), Vec(-off - 0.5 * th, H));
  d.add_text({DrawLayer::dim, Vec(-off - 0.4 * th, H / 2), th, fixed(H, 1), 90.0, TextAlign::centre});
}

void draw_parts(Drawing& d, const SheetLayout& sheet) {
  for (const PlacedPart& part : sheet.parts) {
    d.add_path(DrawLayer::cut, {part.corners_mm.begin(), part.corners_mm.end()}, true);
    const PartIncircle circle = part_incircle(part);
    const Vec c = circle.center;
    const double r = circle.radius;
    const double label = std::clamp(0.2 * r, 1.0, 40.0), etch = std::clamp(0.18 * r, 2.0, 40.0);
    d.add_text({DrawLayer::label, c + Vec(0, 0.25 * label), label, part.panel_id, 0.0, TextAlign::centre});
    // The type, and B for a part installed back face out (the face mark of the key plans).
    d.add_text({DrawLayer::label, c - Vec(0, 2.1 * etch + 1.1 * label), label,
                part.type_id + (part.is_back ? " B" : " F"), 0.0, TextAlign::centre});
    // The etched ID: single-stroke, read from above (every part is cut front face up).
    for (auto& stroke : internal::stroke_text(part.panel_id, c - Vec(0, 0.9 * etch), etch, true)) {
      const bool closed = stroke.size() > 2 && (stroke.front() - stroke.back()).norm() < 1e-9;
      if (closed) stroke.pop_back();
      d.add_path(DrawLayer::etch, stroke, closed);
    }
  }
}

// Beyond this many cuts on a sheet (parts a few cm across) the numbers are unreadable at any zoom
// a cutter uses and would double the file: the lines stay, in cutting order.
constexpr size_t numbered_cuts_max = 2000;

bool cuts_numbered(const SheetLayout& sheet) { return sheet.cuts.size() <= numbered_cuts_max; }

// The cut sequence, numbered where each cut starts: cuts run from a sheet edge or an earlier cut.
void draw_cuts(Drawing& d, const SheetLayout& sheet, double th) {
  const double number = std::clamp(0.3 * th, 4.0, 12.0);
  for (size_t i = 0; i < sheet.cuts.size(); ++i) {
    const Cut& cut = sheet.cuts[i];
    d.add_line(DrawLayer::score, cut.from_mm, cut.to_mm);
    if (!cuts_numbered(sheet)) continue;
    const Vec along = (cut.to_mm - cut.from_mm);
    const double length = along.norm();
    if (length <= 0) continue;
    const Vec at = cut.from_mm + along * std::min(0.5, (1.2 * number + (i % 3) * 2.5 * number) / length);
    double angle = std::atan2(along.y(), along.x()) * 180.0 / 3.14159265358979323846;
    if (angle > 90.0) angle -= 180.0;
    if (angle <= -90.0) angle += 180.0;
    d.add_text({DrawLayer::score, at, number, std::to_string(i + 1), angle, TextAlign::centre});
  }
}

Drawing sheet_drawing(const Package& package, const CuttingPlan& plan, const SheetLayout& sheet) {
  const double W = sheet.width_mm, H = sheet.height_mm;
  const double th = std::clamp(std::max(W, H) / 150.0, 3.5, 40.0);
  Drawing d;
  draw_sheet_frame(d, plan, sheet, th);
  draw_parts(d, sheet);
  draw_cuts(d, sheet, th);
  int backs = 0;
  std::map<int, int> types;
  for (const PlacedPart& part : sheet.parts) backs += part.is_back ? 1 : 0, ++types[part.type];
  double y = -3.0 * th - 3.0 * th;
  const auto line = [&](const std::string& text) {
    d.add_text({DrawLayer::label, Vec(0, y), th, text, 0.0, TextAlign::left});
    y -= 1.8 * th;
  };
  const int parts = static_cast<int>(sheet.parts.size());
  line("Sheet " + sheet.id + " of " + std::to_string(plan.sheets.size()) + ": " + std::to_string(parts) +
       " parts of " + std::to_string(types.size()) + " types (front " + std::to_string(parts - backs) + ", back " +
       std::to_string(backs) + "), sheet yield " + fixed(sheet.yield_pct, 1) + " %, plan yield " +
       fixed(plan.yield_pct, 1) + " % over " + std::to_string(plan.sheets.size()) + " sheets");
  line("Stock " + fixed(W, 1) + " x " + fixed(H, 1) + " mm" +
       (plan.edge_margin_mm > 0 ? ", edge trim " + fixed(plan.edge_margin_mm, 1) + " mm" : "") + ", kerf " +
       fixed(plan.kerf_mm, 1) + " mm, cut outline = nominal inset by " + fixed(package.job.joint_width_mm / 2, 1) +
       " mm");
  line("Cuts (SCORE) " + std::string(cuts_numbered(sheet) ? "numbered" : "listed") + " in cutting order, " +
       std::to_string(sheet.cuts.size()) + ": each runs from the sheet edge or an earlier cut to the sheet edge or an earlier cut and crosses no part");
  line(backs == 0 ? "All parts cut front face up (ID etched on the front face) and installed front face out (F)"
                  : "All parts cut front face up (ID etched on the front face); " + std::to_string(backs) +
                        " parts marked B are installed turned over, back face out");
  line("Layout: " + sheet.layout);
  line("Project: " + package.job.project_name + "   Units: mm   Scale: 1:1   Tool: tessella " +
       package.job.tool_version);
  return d;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// One row per type on the sheet, types in package order.
void csv_rows(std::ostringstream& csv, const Package& package, const CuttingPlan& plan, const SheetLayout& sheet) {
  std::map<int, std::vector<const PlacedPart*>> by_type;
  for (const PlacedPart& part : sheet.parts) by_type[part.type].push_back(&part);
  for (const auto& [type, parts] : by_type) {
    int backs = 0;
    std::string ids;
    for (const PlacedPart* part : parts) {
      backs += part->is_back ? 1 : 0;
      ids += (ids.empty() ? "" : " ") + part->panel_id;
    }
    const double part_area = plan.types.at(type).cut.cut_area_mm2;
    csv << csv_field(sheet.id) << ',' << fixed(sheet.width_mm, 1) << ',' << fixed(sheet.height_mm, 1) << ','
        << fixed(plan.edge_margin_mm, 1) << ',' << fixed(plan.kerf_mm, 2) << ','
        << fixed(package.job.joint_width_mm, 2) << ',' << csv_field(package.types.at(type).id) << ','
        << parts.size() << ',' << parts.size() - backs << ',' << backs << ',' << fixed(part_area, 1) << ','
        << fixed(part_area * static_cast<double>(parts.size()), 1) << ',' << fixed(sheet.yield_pct, 2) << ','
        << fixed(plan.yield_pct, 2) << ',' << csv_field(ids) << '\n';
  }
}

}  // namespace

std::vector<std::filesystem::path> write_cutting_plans(const Package& package,
                                                       const CuttingPlan& plan,
                                                       const std::filesystem::path& folder,
                                                       const CuttingPlanFilesOptions& options) {
  internal::check_package_references(package, "cutting plans");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw IoError(folder.string() + ": cannot create the folder");
  std::ostringstream csv;
  csv << "sheet,stock_width_mm,stock_height_mm,trim_mm,kerf_mm,joint_mm,type_id,parts,front_parts,back_parts,"
         "part_cut_area_mm2,cut_area_mm2,sheet_yield_pct,plan_yield_pct,panel_ids\n";
  // Sheets are independent files: written side by side, listed in sheet order.
  tbb::parallel_for(size_t{0}, plan.sheets.size(), [&](size_t s) {
    const SheetLayout& sheet = plan.sheets[s];
    const Drawing drawing = sheet_drawing(package, plan, sheet);
    auto page = drawing.extent();
    const double margin = 20.0;
    page = {page[0] - margin, page[1] - margin, page[2] + margin, page[3] + margin};
    // A hairline vanishes when a 6 m sheet fits a screen: the SVG draws cut lines about a pixel
    // wide at that zoom (cutting software reads the geometry, not the stroke).
    SvgColours colours = options.colours;
    colours.cut_stroke_mm = std::max(colours.cut_stroke_mm, std::max(sheet.width_mm, sheet.height_mm) / 1500.0);
    colours.stroke_mm = std::max(colours.stroke_mm, std::max(sheet.width_mm, sheet.height_mm) / 3000.0);
    write_file_atomically(folder / (sheet.id + ".svg"),
                          internal::svg_document(drawing, page, colours, "tessella " + sheet.id));
    internal::write_dxf_drawing(drawing, folder / (sheet.id + ".dxf"), options.dxf_version);
  });
  std::vector<std::filesystem::path> written;
  for (const SheetLayout& sheet : plan.sheets) {
    written.push_back(folder / (sheet.id + ".svg"));
    written.push_back(folder / (sheet.id + ".dxf"));
    csv_rows(csv, package, plan, sheet);
  }
  const auto csv_path = folder / "plan.csv";
  write_file_atomically(csv_path, csv.str());
  written.push_back(csv_path);
  return written;
}

}  // namespace tessella
