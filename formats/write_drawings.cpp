#include "formats/write_drawings.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "fabricate/cutting_plan.h"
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
using internal::DrawDimension;
using internal::DrawText;
using internal::fixed;
using internal::TextAlign;
using Vec = Eigen::Vector2d;

constexpr int ids_per_line = 8;

double cross2(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

double corner_angle_rad(const std::array<Vec, 3>& p, int k) {
  const Vec u = (p[(k + 1) % 3] - p[k]).normalized(), v = (p[(k + 2) % 3] - p[k]).normalized();
  return std::acos(std::clamp(u.dot(v), -1.0, 1.0));
}

/// Front-face mark and type ID, single-stroke, inside the cut outline around its incenter: the ID
/// above an arrow pointing c0→c1. Seen from the back the ID reads mirrored and the arrow points
/// the wrong way along the edge named on the drawing.
/// Returns the bounding box of the etching, {min_x, min_y, max_x, max_y}.
std::array<double, 4> add_etching(Drawing& d, const CutTriangle& cut, const std::string& id) {
  // Lay out at cap height 1, then scale so that everything keeps within 75 % of the incircle.
  const auto layout = [&](double h) {
    std::vector<std::vector<Vec>> strokes =
        internal::stroke_text(id, cut.incenter_mm + Vec(0, 0.7 * h), h, true);
    const double half = std::max(internal::stroke_text_width_mm(id, h), 2.0 * h) / 2;
    const Vec tail = cut.incenter_mm + Vec(-half, -0.7 * h),
              tip = cut.incenter_mm + Vec(half, -0.7 * h);
    strokes.push_back({tail, tip});
    strokes.push_back({tip + Vec(-0.4 * h, 0.3 * h), tip, tip + Vec(-0.4 * h, -0.3 * h)});
    return strokes;
  };
  double reach = 0.0;
  for (const auto& stroke : layout(1.0))
    for (const auto& p : stroke) reach = std::max(reach, (p - cut.incenter_mm).norm());
  const double h = std::min(0.75 * cut.cut_inradius_mm / reach, 120.0);
  std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
  for (auto& stroke : layout(h)) {
    for (const auto& q : stroke)
      box = {std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()),
             std::max(box[3], q.y())};
    const bool closed = stroke.size() > 2 && (stroke.front() - stroke.back()).norm() < 1e-9;
    if (closed) stroke.pop_back();
    d.add_path(DrawLayer::etch, stroke, closed);
  }
  return box;
}

// One aligned dimension of a → b (counter-clockwise outline: outward is to the right), its line
// `offset` outside the edge: extension lines, dimension line with 45° ticks, the text above it.
void add_edge_dimension(Drawing& d, const Vec& a, const Vec& b, double offset, const std::string& text, double th) {
  const double gap = 0.6 * th;
  const Vec e = (b - a).normalized();
  const Vec n(e.y(), -e.x());  // outward
  double angle = std::atan2(e.y(), e.x()) * 180.0 / std::numbers::pi;
  if (angle > 90.0 + 1e-9) angle -= 180.0;
  if (angle <= -90.0 + 1e-9) angle += 180.0;
  const double a_rad = angle * std::numbers::pi / 180.0;
  const Vec up(-std::sin(a_rad), std::cos(a_rad));
  const double baseline = offset + 0.5 * th + (up.dot(n) > 0 ? 0.0 : th);
  d.begin_dimension({DrawLayer::dim, a, b, b + offset * n, 0.5 * (a + b) + baseline * n + 0.5 * th * up, text, th,
                     angle});
  d.add_line(DrawLayer::dim, a + gap * n, a + (offset + gap) * n);
  d.add_line(DrawLayer::dim, b + gap * n, b + (offset + gap) * n);
  const Vec da = a + offset * n, db = b + offset * n;
  d.add_line(DrawLayer::dim, da, db);
  const Vec tick = 0.35 * th * (e + n).normalized();
  d.add_line(DrawLayer::dim, da - tick, da + tick);
  d.add_line(DrawLayer::dim, db - tick, db + tick);
  d.add_text({DrawLayer::dim, 0.5 * (a + b) + baseline * n, th, text, angle, TextAlign::centre});
  d.end_dimension();
}

// The angle at cut corner k as a 3-point angular dimension: an arc inside the corner and its
// text inside where it clears the outline and the etching, else just outside the corner.
void add_angle_dimension(Drawing& d, const CutTriangle& cut, int k, double th, const std::array<double, 4>& etch_box) {
  const auto& p = cut.cut_mm;
  const Vec u = (p[(k + 1) % 3] - p[k]).normalized(), v = (p[(k + 2) % 3] - p[k]).normalized();
  const double theta = corner_angle_rad(p, k);
  const std::string text = "a" + std::to_string(k) + " " + fixed(theta * 180.0 / std::numbers::pi, 2) + "%%d";
  const double half_w = internal::estimated_text_width_mm(text, th) / 2, half_h = 0.75 * th;
  const Vec bisector = (u + v).normalized();
  const double reach = 2.0 * th / std::sin(theta / 2) + half_w;
  Vec centre = p[k] + reach * bisector;
  bool fits = true;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      const Vec q = centre + Vec(sx * half_w, sy * half_h);
      for (int e = 0; e < 3; ++e)  // inside the cut outline, off its edges
        fits = fits && cross2(p[(e + 1) % 3] - p[e], q - p[e]) / (p[(e + 1) % 3] - p[e]).norm() > 0.3 * th;
    }
  const double clear = 0.5 * th;  // keep off the etching's box
  fits = fits && (centre.x() + half_w + clear < etch_box[0] || centre.x() - half_w - clear > etch_box[2] ||
                  centre.y() + half_h + clear < etch_box[1] || centre.y() - half_h - clear > etch_box[3]);
  if (!fits) centre = p[k] - (2.5 * th + half_w) * bisector;
  const double radius = std::min(1.5 * th, 0.25 * std::min((p[(k + 1) % 3] - p[k]).norm(), (p[(k + 2) % 3] - p[k]).norm()));
  const double start = std::atan2(u.y(), u.x());
  std::vector<Vec> arc;
  constexpr int arc_steps = 12;
  for (int i = 0; i <= arc_steps; ++i) {
    const double t = start + theta * i / arc_steps;  // counter-clockwise from u to v
    arc.push_back(p[k] + radius * Vec(std::cos(t), std::sin(t)));
  }
  DrawDimension dim{DrawLayer::dim, p[k] + radius * u, p[k] + radius * v, p[k] + radius * bisector, centre, text, th,
                    0.0};
  dim.is_angular = true;
  dim.vertex = p[k];
  d.begin_dimension(dim);
  // The arc as lines: R12 readers refuse a POLYLINE's SEQEND inside a dimension's block.
  for (size_t i = 0; i + 1 < arc.size(); ++i) d.add_line(DrawLayer::dim, arc[i], arc[i + 1]);
  d.add_text({DrawLayer::dim, centre - Vec(0, 0.5 * th), th, text, 0.0, TextAlign::centre});
  d.end_dimension();
}

/// The cut outline's edges dimensioned "CUT lk" just outside the nominal outline, the nominal
/// edges "NOMINAL lk … REF" outside those, and the corner angles (the same on both outlines).
void add_dimensions(Drawing& d, const CutTriangle& cut, double th, const std::array<double, 4>& etch_box) {
  for (int k = 0; k < 3; ++k) {
    const std::string edge = "l" + std::to_string(k) + " ";
    const Vec& a = cut.cut_mm[k];
    const Vec& b = cut.cut_mm[(k + 1) % 3];
    add_edge_dimension(d, a, b, cut.inset_mm + 3.0 * th, "CUT " + edge + fixed((b - a).norm(), 1), th);
    const Vec& na = cut.nominal_mm[k];
    const Vec& nb = cut.nominal_mm[(k + 1) % 3];
    add_edge_dimension(d, na, nb, 6.5 * th, "NOMINAL " + edge + fixed((nb - na).norm(), 1) + " REF", th);
  }
  for (int k = 0; k < 3; ++k) add_angle_dimension(d, cut, k, th, etch_box);
}

std::vector<std::string> id_lines(const std::vector<std::string>& ids) {
  std::vector<std::string> lines;
  for (size_t i = 0; i < ids.size(); i += ids_per_line) {
    std::string line;
    for (size_t j = i; j < std::min(ids.size(), i + ids_per_line); ++j)
      line += (j > i ? "  " : "") + ids[j];
    lines.push_back(line);
  }
  return lines;
}

// Text height: readable at 1:1 on the table.
double text_height_mm(const CutTriangle& cut) {
  const auto& p = cut.nominal_mm;
  double longest = 0.0;
  for (int k = 0; k < 3; ++k) longest = std::max(longest, (p[(k + 1) % 3] - p[k]).norm());
  return std::clamp(longest / 70.0, 2.5, 40.0);
}

void add_corner_labels(Drawing& d, const CutTriangle& cut, double th) {
  const auto& p = cut.nominal_mm;
  for (int k = 0; k < 3; ++k) {
    const Vec out = (p[k] - cut.incenter_mm).normalized();
    d.add_text({DrawLayer::label, p[k] + 1.6 * th * out - Vec(0, 0.5 * th), th,
                "c" + std::to_string(k), 0.0, TextAlign::centre});
  }
}

// Lines of text flush left at `left`, from `y` down, 1.8 text heights apart.
struct TextColumn {
  Drawing& d;
  double left, y;
  void line(const std::string& text, double height, DrawLayer layer = DrawLayer::label) {
    d.add_text({layer, Vec(left, y), height, text, 0.0, TextAlign::left});
    y -= 1.8 * height;
  }
};

std::string edges_and_angles(const std::array<Vec, 3>& p) {
  std::string text = "Edges";
  for (int k = 0; k < 3; ++k)
    text += " l" + std::to_string(k) + " " + fixed((p[(k + 1) % 3] - p[k]).norm(), 1) +
            (k < 2 ? "," : " mm; angles");
  for (int k = 0; k < 3; ++k)
    text += " a" + std::to_string(k) + " " + fixed(corner_angle_rad(p, k) * 180.0 / std::numbers::pi, 2) +
            "%%d" + (k < 2 ? "," : "");
  return text;
}

void add_notes(TextColumn& column, const Package& package, const PanelType& type, const CutTriangle& cut,
               double th) {
  const JobInfo& job = package.job;
  std::vector<std::string> front, back;
  for (const int i : type.panels)
    (package.panels.at(i).is_back ? back : front).push_back(package.panels[i].id);
  column.line("Type " + type.id, 2.0 * th);
  column.line("Quantity " + std::to_string(type.count) + ": front " + std::to_string(type.front_count) +
                  ", back " + std::to_string(type.back_count) + " (back panels are installed turned over)",
              th);
  column.line("Area nominal " + fixed(cut.nominal_area_mm2 / 1e6, 4) + " m2, cut " +
                  fixed(cut.cut_area_mm2 / 1e6, 4) + " m2",
              th);
  column.line("Cut outline (red) = nominal outline inset by " + fixed(cut.inset_mm, 1) + " mm (half of the " +
                  fixed(job.joint_width_mm, 1) + " mm joint)",
              th);
  column.line("Cut to: " + edges_and_angles(cut.cut_mm), th, DrawLayer::dim);
  column.line("Nominal (joint centre lines, reference): " + edges_and_angles(cut.nominal_mm), th, DrawLayer::dim);
  column.line("Front face up: etched ID reads correctly, arrow points c0 -> c1", th);
  column.line("Front panels (" + std::to_string(front.size()) + "):", th);
  for (const auto& text : id_lines(front)) column.line("  " + text, th);
  column.line("Back panels (" + std::to_string(back.size()) + "), turned over:", th);
  for (const auto& text : id_lines(back)) column.line("  " + text, th);
  column.line(job.allow_mirror ? "Mirror policy: turned-over panels only for uncoated monolithic glass; else "
                                 "rationalize with --no-mirror"
                               : "Mirror policy: no turned-over panels (the run used --no-mirror)",
              th);
}

// The title block's lines in a frame, below the notes.
void add_title_block(TextColumn& column, const JobInfo& job, const PanelType& type, double th) {
  column.y -= 0.5 * th;
  const double top = column.y;
  column.y -= 1.5 * th;
  const std::vector<std::string> title{"Project: " + job.project_name,
                                       "Drawing: type " + type.id + " shop drawing",
                                       "Units: drawing mm (model " + unit_name(job.units) + ")",
                                       "Scale: 1:1", "Tool: tessella " + job.tool_version};
  double width = 0.0;
  for (const auto& text : title) {
    column.line(text, th);
    width = std::max(width, internal::estimated_text_width_mm(text, th));
  }
  const double bottom = column.y + 1.2 * th, right = column.left + width + 0.75 * th,
               frame_left = column.left - 0.75 * th;
  column.d.add_path(DrawLayer::label,
                    {Vec(frame_left, bottom), Vec(right, bottom), Vec(right, top), Vec(frame_left, top)}, true);
}

Drawing type_drawing(const Package& package, const PanelType& type, const CutTriangle& cut) {
  const double th = text_height_mm(cut);
  Drawing d;
  d.add_path(DrawLayer::cut, {cut.cut_mm.begin(), cut.cut_mm.end()}, true);
  if (cut.inset_mm > 0.0) d.add_path(DrawLayer::outline, {cut.nominal_mm.begin(), cut.nominal_mm.end()}, true);
  const auto etch_box = add_etching(d, cut, type.id);
  add_dimensions(d, cut, th, etch_box);
  add_corner_labels(d, cut, th);

  // Notes and title block below everything drawn so far, flush left.
  const auto box = d.extent();
  TextColumn column{d, box[0], box[1] - 3.0 * th};
  add_notes(column, package, type, cut, th);
  add_title_block(column, package.job, type, th);
  return d;
}

std::array<double, 4> page_of(const Drawing& d, double margin) {
  auto box = d.extent();
  return {box[0] - margin, box[1] - margin, box[2] + margin, box[3] + margin};
}

}  // namespace

std::vector<std::filesystem::path> write_drawings(const Package& package,
                                                  const std::filesystem::path& folder,
                                                  const DrawingOptions& options) {
  internal::check_package_references(package, "drawings");
  // Every drawing is built before the first file is written: a bad type leaves no partial set.
  std::vector<Drawing> drawings;
  for (const PanelType& type : package.types)
    drawings.push_back(type_drawing(package, type, cut_triangle(type, package.job)));
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw IoError(folder.string() + ": cannot create the folder");
  std::vector<std::filesystem::path> written;
  for (size_t t = 0; t < package.types.size(); ++t) {
    const std::string& id = package.types[t].id;
    const auto svg = folder / (id + ".svg"), dxf = folder / (id + ".dxf");
    write_file_atomically(svg, internal::svg_document(drawings[t], page_of(drawings[t], 20.0),
                                                      options.colours, "tessella " + id));
    internal::write_dxf_drawing(drawings[t], dxf, options.dxf_version);
    written.push_back(svg);
    written.push_back(dxf);
  }
  return written;
}

}  // namespace tessella
