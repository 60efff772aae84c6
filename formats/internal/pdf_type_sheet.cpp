#include <cmath>
#include <numbers>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

using Vec = Eigen::Vector2d;

double angle_deg(const std::array<Vec, 3>& p, int k) {
  const Vec u = (p[(k + 1) % 3] - p[k]).normalized(), v = (p[(k + 2) % 3] - p[k]).normalized();
  return std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

std::string key_plan_numbers(const SetContext& set) {
  std::string first, last;
  for (const SetSheet& s : set.sheets)
    if (s.kind == SetSheet::Kind::key_tile || s.kind == SetSheet::Kind::key_overview) {
      if (first.empty()) first = s.number;
      last = s.number;
    }
  return first == last ? first : first + " to " + last;
}

// Rows of "label: value" text and small tables, down the right-hand column.
struct Column {
  Canvas& canvas;
  double x, y, w, size;
  void heading(const std::string& text) {
    y += 0.6 * size;
    canvas.text({x, y}, 1.25 * size, text, Anchor::left, true);
    y += 1.7 * size;
  }
  void para(const std::string& text) { y = draw_wrapped(canvas, {x, y}, w, size, text) + 0.3 * size; }
  void row(const std::vector<std::string>& cells, const std::vector<double>& at, bool bold = false) {
    for (size_t c = 0; c < cells.size(); ++c) canvas.text({x + at[c] * w, y}, size, cells[c], Anchor::left, bold);
    y += 1.5 * size;
  }
};

// The type at the largest standard scale that fits the left 60 % of the drawing area with 34 mm of
// paper around it for the two dimension chains: fill, nominal and cut outlines, both chains,
// corner names, angles and the etched front-face mark. Returns the scale 1:n.
int draw_type_outline(Canvas& canvas, const SetContext& set, int t, double text_mm) {
  const PanelType& type = set.package.types[t];
  const CutTriangle& cut = set.plan.types[t].cut;
  const auto& nominal = cut.nominal_mm;
  const double room_w = 0.6 * set.area_w, room_h = set.area_h;
  const double margin = 34.0;
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Vec& p : nominal)
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x()), min_y = std::min(min_y, p.y()),
    max_y = std::max(max_y, p.y());
  const int scale = fitting_scale(max_x - min_x, max_y - min_y, room_w - 2 * margin, room_h - 2 * margin);
  const double s = 1.0 / scale;
  const double cx = set.area_x + 0.5 * room_w, cy = set.area_y + 0.5 * room_h;
  const auto map = [&](const Vec& p) {
    return PaperPoint(cx + (p.x() - 0.5 * (min_x + max_x)) * s, cy - (p.y() - 0.5 * (min_y + max_y)) * s);
  };
  std::vector<PaperPoint> nom{map(nominal[0]), map(nominal[1]), map(nominal[2])};
  std::vector<PaperPoint> cutp{map(cut.cut_mm[0]), map(cut.cut_mm[1]), map(cut.cut_mm[2])};
  const PaperPoint centre = map(cut.incenter_mm);
  canvas.fill_polygon(cutp, type_colour(t));
  canvas.stroke_polyline(nom, true, 0.5, black);
  canvas.stroke_polyline(cutp, true, 0.35, red);
  for (int k = 0; k < 3; ++k) {
    const PaperPoint a = nom[k], b = nom[(k + 1) % 3];
    const Vec e = (b - a).normalized(), left(e.y(), -e.x());
    const double side = (0.5 * (a + b) - centre).dot(left) > 0 ? 1.0 : -1.0;  // outward
    draw_dimension(canvas, cutp[k], cutp[(k + 1) % 3], side * (9.0 + std::abs((a - cutp[k]).dot(left))),
                   "cut l" + std::to_string(k) + " = " + fixed((cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm(), 1),
                   text_mm, red);
    draw_dimension(canvas, a, b, side * 20.0,
                   "nominal l" + std::to_string(k) + " = " + fixed((nominal[(k + 1) % 3] - nominal[k]).norm(), 1),
                   text_mm, dim_colour);
    const PaperPoint out = a + (a - centre).normalized() * 6.0;
    canvas.text(out + PaperPoint(0, 0.35 * text_mm), 1.2 * text_mm, "c" + std::to_string(k), Anchor::centre, true);
    const Vec into = ((nom[(k + 1) % 3] - a).normalized() + (nom[(k + 2) % 3] - a).normalized()).normalized();
    const double theta = angle_deg(nominal, k) * std::numbers::pi / 180.0;
    const PaperPoint at = a + into * (std::max(12.0, 3.2 * text_mm / std::sin(theta / 2)));
    canvas.text(at + PaperPoint(0, 0.35 * text_mm), text_mm, "a" + std::to_string(k) + " = " + fixed(angle_deg(nominal, k), 2) + "\u00b0",
                Anchor::centre, false, dim_colour);
  }
  // Front-face mark as etched: the type ID above an arrow c0 → c1.
  const Vec e01 = (nom[1] - nom[0]).normalized();
  canvas.text(centre + PaperPoint(0, -2.0), 1.6 * text_mm, type.id, Anchor::centre, true, blue);
  canvas.arrow(centre + PaperPoint(-8 * e01.x(), 3 - 8 * e01.y()), centre + PaperPoint(8 * e01.x(), 3 + 8 * e01.y()), 0.4,
               blue);
  canvas.text(centre + PaperPoint(0, 3.0 + 1.3 * text_mm), 0.8 * text_mm, "etch, front face", Anchor::centre, false, blue);

  return scale;
}

}  // namespace

std::string draw_type_sheet(Canvas& canvas, const SetContext& set, int t) {
  const Package& package = set.package;
  const JobInfo& job = package.job;
  const PanelType& type = package.types[t];
  const CutTriangle& cut = set.plan.types[t].cut;
  const auto& nominal = cut.nominal_mm;
  const bool large = set.format.width_mm > 600;
  const double text_mm = large ? 3.0 : 2.4;
  const int scale = draw_type_outline(canvas, set, t, text_mm);

  // Right column: quantities, sizes, glass, face and hand.
  Column col{canvas, set.area_x + 0.62 * set.area_w, set.area_y + 2 * text_mm, 0.38 * set.area_w, text_mm};
  canvas.text({col.x, col.y + text_mm}, 2.4 * text_mm, "Type " + type.id, Anchor::left, true);
  col.y += 3.2 * text_mm;
  col.para("Quantity " + std::to_string(type.count) + ": " + std::to_string(type.front_count) +
           " installed front face out (F), " + std::to_string(type.back_count) +
           " installed turned over, back face out (B). All are cut alike, front face up.");
  col.heading("Edges (mm)");
  const std::vector<double> at{0.0, 0.16, 0.36, 0.62};
  col.row({"Edge", "Corners", "Nominal", "Cut (nominal - " + fixed(job.joint_width_mm, 1) + " mm joint)"}, at, true);
  for (int k = 0; k < 3; ++k)
    col.row({"l" + std::to_string(k), "c" + std::to_string(k) + " - c" + std::to_string((k + 1) % 3),
             fixed((nominal[(k + 1) % 3] - nominal[k]).norm(), 1),
             fixed((cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm(), 1)},
            at);
  col.heading("Corner angles (nominal = cut)");
  for (int k = 0; k < 3; ++k)
    col.row({"a" + std::to_string(k), "at c" + std::to_string(k), fixed(angle_deg(nominal, k), 2) + "\u00b0"}, at);
  col.heading("Areas and weight");
  const double cut_m2 = cut.cut_area_mm2 / 1e6;
  col.para("Nominal " + fixed(cut.nominal_area_mm2 / 1e6, 4) + " m2, cut " + fixed(cut_m2, 4) + " m2; " +
           fixed(cut_m2 * job.glass_thickness_mm * 2.5, 1) + " kg per panel at 2500 kg/m3.");
  col.heading("Glass make-up");
  col.para(glass_makeup(job) + ".");
  col.heading("Face and hand");
  col.para("F panels: front face out; the etched ID reads correctly and its arrow points c0 to c1 when seen from "
           "outside. B panels: the same part turned over about c0-c1 before installation; seen from outside the "
           "etching reads mirrored.");
  col.para(mirror_policy(job));
  col.heading("Where they go");
  col.para("Positions, face marks and sequence of every " + type.id + " panel: key plans " + key_plan_numbers(set) +
           "; the full list is the Panels sheet of schedule.xlsx.");
  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "Black = nominal outline (joint centre lines); red = cut outline, the nominal inset by " +
                   fixed(cut.inset_mm, 1) + " mm on every edge. Dimensions in mm. Tolerances per the glass "
                   "specification. 1:1 DXF and SVG of this type in drawings/" + type.id + ".dxf / .svg.");
  return "1:" + std::to_string(scale);
}

}  // namespace tessella::internal
