#include <algorithm>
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
                   "CUT l" + std::to_string(k) + " = " + fixed((cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm(), 1),
                   text_mm, red);
    draw_dimension(canvas, a, b, side * 20.0,
                   "NOMINAL l" + std::to_string(k) + " = " + fixed((nominal[(k + 1) % 3] - nominal[k]).norm(), 1) + " REF",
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

// One type filling the sheet (`--type-sheets one`): the outline on the left, the tables right.
std::string draw_single_type(Canvas& canvas, const SetContext& set, int t) {
  const Package& package = set.package;
  const JobInfo& job = package.job;
  const PanelType& type = package.types[t];
  const CutTriangle& cut = set.plan.types[t].cut;
  const auto& nominal = cut.nominal_mm;
  const bool large = set.format.width_mm > 600;
  const double text_mm = large ? 3.0 : 2.4;
  const int scale = draw_type_outline(canvas, set, t, text_mm);

  // Right column: quantities, sizes, glass, the face mark.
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
  col.heading("Face mark");
  col.para("F panels: front face out; the etched ID reads correctly and its arrow points c0 to c1 when seen from "
           "outside. B panels: the same part turned over about c0-c1 before installation; seen from outside the "
           "etching reads mirrored.");
  col.para(mirror_policy(job));
  col.heading("Where they go");
  col.para("Positions, face marks and sequence of every " + type.id + " panel: key plans " + set.key_sheets_of_type[t] +
           "; the full list is the Panels sheet of schedule.xlsx.");
  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "Black = nominal outline (joint centre lines); red = cut outline, the nominal inset by " +
                   fixed(cut.inset_mm, 1) + " mm on every edge. Dimensions in mm. Tolerances per the glass "
                   "specification. 1:1 DXF and SVG of this type in drawings/" + type.id + ".dxf / .svg.");
  return "1:" + std::to_string(scale);
}

struct CellBox {
  double x, y, w, h;
};

std::string edge_text(const std::array<Vec, 3>& p, int k) { return fixed((p[(k + 1) % 3] - p[k]).norm(), 1); }

// Inside its corner where the text clears both edges short of the incircle, else outside the corner.
void corner_angle(Canvas& canvas, const std::array<PaperPoint, 3>& nom, const PaperPoint& centre, int k, double angle,
                  double tx) {
  const PaperPoint a = nom[k];
  const Vec into = ((nom[(k + 1) % 3] - a).normalized() + (nom[(k + 2) % 3] - a).normalized()).normalized();
  const std::string text = fixed(angle, 2) + "\u00b0";
  const double half = 0.5 * canvas.text_width(text, tx) + 0.4 * tx;
  const double reach = half / std::sin(0.5 * angle * std::numbers::pi / 180.0) + 0.3 * tx;
  const bool inside = reach < 0.8 * (centre - a).norm();
  const PaperPoint at = inside ? PaperPoint(a + into * reach) : PaperPoint(a - into * 3.4 * tx);
  canvas.text(at + PaperPoint(0, 0.36 * tx), tx, text, Anchor::centre, false, dim_colour);
}

// The front-face mark as etched, the type ID above an arrow c0 → c1 (+x in the drawing frame),
// inside the cut outline when its incircle holds it, else beside the header's ID.
void face_mark(Canvas& canvas, const std::string& id, const PaperPoint& centre, double inradius, const PaperPoint& header,
               double tx) {
  const bool inside = inradius >= 2.4 * tx;
  const PaperPoint at = inside ? centre : header;
  const double half = inside ? std::min(4.0 * tx, 0.8 * inradius) : 3.0 * tx;
  if (inside) canvas.text(at + PaperPoint(0, -0.25 * tx), 1.1 * tx, id, Anchor::centre, true, blue);
  canvas.arrow(at + PaperPoint(-half, 0.75 * tx), at + PaperPoint(half, 0.75 * tx), 0.35, blue);
}

// The longest run of the ", "-separated `list`'s first items that fits `width` with ", …" after
// it (all of it when it fits; "…" alone when not even the first does).
std::string fitting_list(const Canvas& canvas, const std::string& list, double tx, double width) {
  if (canvas.text_width(list, tx) <= width) return list;
  std::string fitting = "\u2026";
  for (size_t cut = list.find(", "); cut != std::string::npos; cut = list.find(", ", cut + 2)) {
    const std::string shorter = list.substr(0, cut) + ", \u2026";
    if (canvas.text_width(shorter, tx) > width) break;
    fitting = shorter;
  }
  return fitting;
}

// One type in its cell at the sheet's scale: header (ID, quantity, F/B), the outline with the
// cut edges dimensioned CUT, the nominal edges as reference, corner names and angles, the face
// mark, and a table of the same figures below with the key plan sheets its panels are on.
void draw_type_cell(Canvas& canvas, const SetContext& set, int t, const CellBox& box, int scale,
                    const TypeCellRoom& room) {
  const double tx = room.text_mm, pad = 0.7 * tx, s = 1.0 / scale;
  const PanelType& type = set.package.types[t];
  const CutTriangle& cut = set.plan.types[t].cut;
  canvas.rectangle(box.x, box.y, box.w, box.h, 0.18, grey);
  const double header_y = box.y + 1.75 * tx;
  canvas.text({box.x + pad, header_y}, 1.5 * tx, type.id, Anchor::left, true);
  canvas.text({box.x + box.w - pad, header_y}, tx,
              std::to_string(type.count) + " panels: " + std::to_string(type.front_count) + " F, " +
                  std::to_string(type.back_count) + " B",
              Anchor::right);
  const auto drawing = type_cell_drawing_room(box.w, box.h, room);
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Vec& p : cut.nominal_mm)
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x()), min_y = std::min(min_y, p.y()),
    max_y = std::max(max_y, p.y());
  const double cx = box.x + 0.5 * box.w, cy = box.y + (room.header_text + room.dimension_text) * tx + 0.5 * drawing[1];
  const auto map = [&](const Vec& p) {
    return PaperPoint(cx + (p.x() - 0.5 * (min_x + max_x)) * s, cy - (p.y() - 0.5 * (min_y + max_y)) * s);
  };
  const std::array<PaperPoint, 3> nom{map(cut.nominal_mm[0]), map(cut.nominal_mm[1]), map(cut.nominal_mm[2])};
  const std::array<PaperPoint, 3> cutp{map(cut.cut_mm[0]), map(cut.cut_mm[1]), map(cut.cut_mm[2])};
  const PaperPoint centre = map(cut.incenter_mm);
  canvas.fill_polygon({cutp.begin(), cutp.end()}, type_colour(t));
  canvas.stroke_polyline({nom.begin(), nom.end()}, true, 0.35, black);
  canvas.stroke_polyline({cutp.begin(), cutp.end()}, true, 0.3, red);
  for (int k = 0; k < 3; ++k) {
    const PaperPoint a = nom[k], b = nom[(k + 1) % 3];
    const Vec e = (b - a).normalized(), left(e.y(), -e.x());
    const double side = (0.5 * (a + b) - centre).dot(left) > 0 ? 1.0 : -1.0;  // outward
    const double gap = std::abs((a - cutp[k]).dot(left));
    draw_dimension(canvas, cutp[k], cutp[(k + 1) % 3], side * (gap + 1.9 * tx), "CUT " + edge_text(cut.cut_mm, k), tx,
                   red);
    draw_dimension(canvas, a, b, side * 4.0 * tx, "NOMINAL (" + edge_text(cut.nominal_mm, k) + ")", tx, dim_colour);
    canvas.text(a + (a - centre).normalized() * 1.5 * tx + PaperPoint(0, 0.36 * tx), tx, "c" + std::to_string(k),
                Anchor::centre, true);
    corner_angle(canvas, nom, centre, k, angle_deg(cut.nominal_mm, k), tx);
  }
  face_mark(canvas, type.id, centre, cut.cut_inradius_mm * s,
            {box.x + pad + canvas.text_width(type.id, 1.5 * tx, true) + 4.5 * tx, header_y - 0.9 * tx}, tx);

  const std::array<double, 4> at{0.0, 0.27, 0.515, 0.76};
  const double x = box.x + pad, w = box.w - 2 * pad;
  double y = box.y + box.h - (room.table_text - 1.1) * tx;
  const auto row = [&](const std::array<std::string, 4>& cells, Rgb colour) {
    for (size_t c = 0; c < cells.size(); ++c) canvas.text({x + at[c] * w, y}, tx, cells[c], Anchor::left, c == 0, colour);
    y += 1.4 * tx;
  };
  std::array<std::string, 4> cut_row{"CUT"}, nominal_row{"NOMINAL"}, angle_row{"ANGLES"};
  for (int k = 0; k < 3; ++k) {
    const std::string l = "l" + std::to_string(k) + " ";
    cut_row[k + 1] = l + edge_text(cut.cut_mm, k);
    nominal_row[k + 1] = l + "(" + edge_text(cut.nominal_mm, k) + ")";
    angle_row[k + 1] = "a" + std::to_string(k) + " " + fixed(angle_deg(cut.nominal_mm, k), 2) + "\u00b0";
  }
  row(cut_row, red);
  row(nominal_row, dim_colour);
  row(angle_row, black);
  canvas.text({x, y}, tx, "KEY PLANS", Anchor::left, true);
  // A type on more sheets than the cell's width lists: the first that fit, then "…" (the
  // schedule's Panels sheet has every panel).
  canvas.text({x + at[1] * w, y}, tx, fitting_list(canvas, set.key_sheets_of_type[t], tx, (1.0 - at[1]) * w));
}

}  // namespace

TypeCellRoom type_cell_room(const SheetFormat& format) {
  return {.text_mm = format.width_mm > 600 ? 3.5 : 2.5};
}

std::string draw_type_sheet(Canvas& canvas, const SetContext& set, int sheet) {
  const TypeGrid& grid = set.type_grid;
  if (grid.scales[sheet] == 0) return draw_single_type(canvas, set, grid.sheets[sheet].front());
  const TypeCellRoom room = type_cell_room(set.format);
  const std::vector<int>& types = grid.sheets[sheet];
  for (size_t i = 0; i < types.size(); ++i) {
    const int column = static_cast<int>(i) % grid.columns, row = static_cast<int>(i) / grid.columns;
    const CellBox box{set.area_x + column * grid.cell_w_mm, set.area_y + row * grid.cell_h_mm, grid.cell_w_mm,
                      grid.cell_h_mm};
    draw_type_cell(canvas, set, types[i], box, grid.scales[sheet], room);
  }
  const Strip strip = notes_strip(set);
  const JobInfo& job = set.package.job;
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, set.format.width_mm > 600 ? 2.5 : 2.0,
               "All types on this sheet at " + std::string("1:") + std::to_string(grid.scales[sheet]) +
                   ", dimensions in mm. Cut each panel to the red CUT outline and its CUT dimensions: the nominal "
                   "outline (black, the joint centre lines) inset by " + fixed(job.joint_width_mm / 2, 1) +
                   " mm on every edge; NOMINAL dimensions (in brackets) are for reference only. Corner angles are "
                   "those of both outlines. Every part is cut front face up and etched with its ID and an arrow c0 "
                   "to c1 on the front face; F panels are installed front face out, B panels turned over. "
                   "Positions: key plans " + key_plan_numbers(set) + "; glass: " + glass_makeup(job) + ". " +
                   mirror_policy(job) + " 1:1 DXF and SVG per type in drawings/.");
  return "1:" + std::to_string(grid.scales[sheet]);
}

}  // namespace tessella::internal
