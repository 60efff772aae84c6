#include "formats/write_cutting_plans.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "formats/internal/draw_dxf.h"
#include "formats/internal/draw_model.h"
#include "formats/internal/draw_svg.h"
#include "formats/internal/stroke_font.h"

namespace tessella {

namespace {

using internal::Drawing;
using internal::DrawLayer;
using internal::fixed;
using internal::TextAlign;
using Vec = Eigen::Vector2d;

std::string sheet_stem(const TypeCuttingPlan& tp, int sheet) {
  char text[32];
  std::snprintf(text, sizeof text, "-sheet%02d", sheet);
  return tp.type_id + text;
}

Vec incenter(const std::array<Vec, 3>& t) {
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  return (a * t[0] + b * t[1] + c * t[2]) / (a + b + c);
}

Drawing sheet_drawing(const Package& package, const TypeCuttingPlan& tp, const SheetLayout& sheet) {
  const double W = tp.sheet_width_mm, H = tp.sheet_height_mm;
  const double th = std::clamp(std::max(W, H) / 150.0, 3.5, 40.0);
  Drawing d;
  d.add_path(DrawLayer::outline, {Vec(0, 0), Vec(W, 0), Vec(W, H), Vec(0, H)}, true);
  if (const double m = tp.edge_margin_mm; m > 0)  // the trim line: parts stay inside it
    d.add_path(DrawLayer::dim, {Vec(m, m), Vec(W - m, m), Vec(W - m, H - m), Vec(m, H - m)}, true);

  // Origin cross at the sheet corner and the sheet size, outside the sheet.
  const double arm = 1.5 * th;
  d.add_line(DrawLayer::dim, Vec(-arm, 0), Vec(arm, 0));
  d.add_line(DrawLayer::dim, Vec(0, -arm), Vec(0, arm));
  d.add_text(
      {DrawLayer::label, Vec(-0.5 * th, -1.5 * th), th, "origin 0,0", 0.0, TextAlign::right});
  const double off = 3.0 * th;
  d.add_line(DrawLayer::dim, Vec(0, -off), Vec(W, -off));
  d.add_line(DrawLayer::dim, Vec(W, -0.5 * th), Vec(W, -off - 0.5 * th));
  d.add_text(
      {DrawLayer::dim, Vec(W / 2, -off + 0.4 * th), th, fixed(W, 1), 0.0, TextAlign::centre});
  d.add_line(DrawLayer::dim, Vec(-off, 0), Vec(-off, H));
  d.add_line(DrawLayer::dim, Vec(-0.5 * th, H), Vec(-off - 0.5 * th, H));
  d.add_text(
      {DrawLayer::dim, Vec(-off - 0.4 * th, H / 2), th, fixed(H, 1), 90.0, TextAlign::centre});

  const double label_height = std::clamp(0.2 * tp.cut.cut_inradius_mm, 1.0, 40.0);
  int backs = 0;
  // The etched ID: single-stroke, read from above (every part is cut front face up), below the
  // LABEL text so that both stay inside the part's incircle.
  const double etch_height = std::clamp(0.18 * tp.cut.cut_inradius_mm, 2.0, 40.0);
  for (const PlacedPart& part : sheet.parts) {
    d.add_path(DrawLayer::cut, {part.corners_mm.begin(), part.corners_mm.end()}, true);
    const Vec c = incenter(part.corners_mm);
    d.add_text({DrawLayer::label, c + Vec(0, 0.25 * label_height), label_height, part.panel_id, 0.0,
                TextAlign::centre});
    if (part.is_back)  // the face mark of the key plans: installed back face out
      d.add_text({DrawLayer::label, c - Vec(0, 1.5 * etch_height + 1.1 * label_height), label_height, "B", 0.0,
                  TextAlign::centre});
    for (auto& stroke : internal::stroke_text(part.panel_id, c - Vec(0, 0.9 * etch_height), etch_height, true)) {
      const bool closed = stroke.size() > 2 && (stroke.front() - stroke.back()).norm() < 1e-9;
      if (closed) stroke.pop_back();
      d.add_path(DrawLayer::etch, stroke, closed);
    }
    backs += part.is_back ? 1 : 0;
  }

  double y = -off - 3.0 * th;
  const auto line = [&](const std::string& text) {
    d.add_text({DrawLayer::label, Vec(0, y), th, text, 0.0, TextAlign::left});
    y -= 1.8 * th;
  };
  line("Type " + tp.type_id + " sheet " + std::to_string(sheet.number) + " of " +
       std::to_string(tp.sheet_count) + ": " + std::to_string(sheet.parts.size()) +
       " parts (front " + std::to_string(sheet.parts.size() - backs) + ", back " +
       std::to_string(backs) + "), yield " + fixed(sheet.yield_pct, 1) + " %");
  line("Sheet " + fixed(W, 1) + " x " + fixed(H, 1) + " mm" +
       (tp.edge_margin_mm > 0 ? ", edge trim " + fixed(tp.edge_margin_mm, 1) + " mm" : "") + ", kerf " +
       fixed(tp.kerf_mm, 1) + " mm, cut outline = nominal inset by " + fixed(tp.cut.inset_mm, 1) + " mm");
  line(backs == 0 ? "All parts cut front face up (ID etched on the front face) and installed front face out (F)"
                  : "All parts cut front face up (ID etched on the front face); " + std::to_string(backs) +
                        " parts marked B are installed turned over, back face out");
  line("Layout: " + tp.layout);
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

}  // namespace

std::vector<std::filesystem::path> write_cutting_plans(const Package& package,
                                                       const CuttingPlan& plan,
                                                       const std::filesystem::path& folder,
                                                       const CuttingPlanFilesOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw IoError(folder.string() + ": cannot create the folder");
  std::vector<std::filesystem::path> written;
  std::ostringstream csv;
  csv << "type_id,sheet,sheets_of_type,file_stem,sheet_width_mm,sheet_height_mm,kerf_mm,joint_mm,"
         "parts,front_parts,"
         "back_parts,parts_per_sheet,part_cut_area_mm2,yield_pct,type_yield_pct,layout,panel_ids\n";
  for (const TypeCuttingPlan& tp : plan.types) {
    for (const SheetLayout& sheet : tp.sheets) {
      const std::string stem = sheet_stem(tp, sheet.number);
      const Drawing drawing = sheet_drawing(package, tp, sheet);
      auto page = drawing.extent();
      const double margin = 20.0;
      page = {page[0] - margin, page[1] - margin, page[2] + margin, page[3] + margin};
      const auto svg = folder / (stem + ".svg"), dxf = folder / (stem + ".dxf");
      // A hairline vanishes when a 6 m sheet fits a screen: the SVG draws cut lines about a pixel
      // wide at that zoom (cutting software reads the geometry, not the stroke).
      SvgColours colours = options.colours;
      colours.cut_stroke_mm = std::max(colours.cut_stroke_mm, std::max(tp.sheet_width_mm, tp.sheet_height_mm) / 1500.0);
      write_file_atomically(svg, internal::svg_document(drawing, page, colours, "tessella " + stem));
      internal::write_dxf_drawing(drawing, dxf, options.dxf_version);
      written.push_back(svg);
      written.push_back(dxf);

      int backs = 0;
      std::string ids;
      for (const PlacedPart& part : sheet.parts) {
        backs += part.is_back ? 1 : 0;
        ids += (ids.empty() ? "" : " ") + part.panel_id;
      }
      csv << csv_field(tp.type_id) << ',' << sheet.number << ',' << tp.sheet_count << ','
          << csv_field(stem) << ',' << fixed(tp.sheet_width_mm, 1) << ','
          << fixed(tp.sheet_height_mm, 1) << ',' << fixed(tp.kerf_mm, 2) << ','
          << fixed(package.job.joint_width_mm, 2) << ',' << sheet.parts.size() << ','
          << sheet.parts.size() - backs << ',' << backs << ',' << tp.parts_per_sheet << ','
          << fixed(tp.cut.cut_area_mm2, 1) << ',' << fixed(sheet.yield_pct, 2) << ','
          << fixed(tp.yield_pct, 2) << ',' << csv_field(tp.layout) << ',' << csv_field(ids) << '\n';
    }
  }
  const auto csv_path = folder / "plan.csv";
  write_file_atomically(csv_path, csv.str());
  written.push_back(csv_path);
  return written;
}

}  // namespace tessella
