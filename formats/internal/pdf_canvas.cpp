#include "formats/internal/pdf_canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessella::internal {

void Canvas::font(double size_mm, bool bold) const {
  cairo_select_font_face(cr_, "DejaVu Sans Condensed", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size_mm);
}

void Canvas::stroke_polyline(const std::vector<PaperPoint>& points, bool closed, double width_mm,
                             Rgb colour, double dash_mm) {
  PathBatch one;
  one.add(points, closed);
  stroke(one, width_mm, colour, dash_mm);
}

void Canvas::line(const PaperPoint& a, const PaperPoint& b, double width_mm, Rgb colour, double dash_mm) {
  stroke_polyline({a, b}, false, width_mm, colour, dash_mm);
}

void Canvas::fill_polygon(const std::vector<PaperPoint>& points, Rgb colour) {
  if (points.size() < 3) return;
  PathBatch one;
  one.add(points, true);
  fill(one, colour);
}

void PathBatch::add(const std::vector<PaperPoint>& points, bool closed) {
  if (points.size() < 2) return;
  starts_.push_back(points_.size());
  closed_.push_back(closed ? 1 : 0);
  points_.insert(points_.end(), points.begin(), points.end());
}

void Canvas::trace(const PathBatch& batch, bool counter_clockwise) {
  for (size_t i = 0; i < batch.starts_.size(); ++i) {
    const size_t begin = batch.starts_[i], end = i + 1 < batch.starts_.size() ? batch.starts_[i + 1] : batch.points_.size();
    double twice_area = 0.0;  // paper y runs down: counter-clockwise on paper is a negative sum here
    for (size_t k = begin; counter_clockwise && k < end; ++k) {  // strokes keep their direction
      const PaperPoint& a = batch.points_[k];
      const PaperPoint& b = batch.points_[k + 1 < end ? k + 1 : begin];
      twice_area += a.x() * b.y() - a.y() * b.x();
    }
    const bool reverse = twice_area > 0.0;
    for (size_t n = 0; n < end - begin; ++n) {
      const PaperPoint& p = batch.points_[reverse ? end - 1 - n : begin + n];
      n == 0 ? cairo_move_to(cr_, p.x(), p.y()) : cairo_line_to(cr_, p.x(), p.y());
    }
    if (batch.closed_[i]) cairo_close_path(cr_);
  }
}

void Canvas::fill(const PathBatch& polygons, Rgb colour) {
  if (polygons.empty()) return;
  trace(polygons, true);
  cairo_set_source_rgb(cr_, colour.r, colour.g, colour.b);
  cairo_fill(cr_);
}

void Canvas::stroke(const PathBatch& polylines, double width_mm, Rgb colour, double dash_mm) {
  if (polylines.empty()) return;
  trace(polylines, false);
  cairo_set_source_rgb(cr_, colour.r, colour.g, colour.b);
  cairo_set_line_width(cr_, width_mm);
  if (dash_mm > 0) {
    const double dashes[2] = {dash_mm, 0.6 * dash_mm};
    cairo_set_dash(cr_, dashes, 2, 0.0);
  }
  cairo_stroke(cr_);
  if (dash_mm > 0) cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::rectangle(double x, double y, double w, double h, double width_mm, Rgb colour) {
  stroke_polyline({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, true, width_mm, colour);
}

double Canvas::text_width(const std::string& text, double size_mm, bool bold) const {
  font(size_mm, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  return extents.x_advance;
}

void Canvas::text(const PaperPoint& at, double size_mm, const std::string& text, Anchor anchor, bool bold,
                  Rgb colour, double angle_deg) {
  if (text.empty()) return;
  font(size_mm, bold);
  double shift = 0.0;
  if (anchor != Anchor::left) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr_, text.c_str(), &extents);
    shift = anchor == Anchor::centre ? extents.x_advance / 2 : extents.x_advance;
  }
  cairo_save(cr_);
  cairo_translate(cr_, at.x(), at.y());
  if (angle_deg != 0.0) cairo_rotate(cr_, -angle_deg * std::numbers::pi / 180.0);
  cairo_move_to(cr_, -shift, 0.0);
  cairo_set_source_rgb(cr_, colour.r, colour.g, colour.b);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
}

void Canvas::arrow(const PaperPoint& from, const PaperPoint& tip, double width_mm, Rgb colour) {
  const Eigen::Vector2d d = (tip - from).normalized(), n(-d.y(), d.x());
  const double size = 2.5;
  line(from, tip, width_mm, colour);
  fill_polygon({tip, tip - size * d + 0.35 * size * n, tip - size * d - 0.35 * size * n}, colour);
}

void Canvas::clip_to(double x, double y, double w, double h) {
  cairo_save(cr_);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_clip(cr_);
}

void Canvas::reset_clip() { cairo_restore(cr_); }

void draw_dimension(Canvas& canvas, const PaperPoint& a, const PaperPoint& b, double offset_mm,
                    const std::string& label, double text_mm, Rgb colour) {
  const Eigen::Vector2d e = (b - a).normalized();
  const Eigen::Vector2d n(e.y(), -e.x());  // left of a→b on paper (y down)
  const PaperPoint da = a + offset_mm * n, db = b + offset_mm * n;
  const double sign = offset_mm >= 0 ? 1.0 : -1.0;
  canvas.line(a + sign * 1.0 * n, da + sign * 1.5 * n, 0.13, colour);
  canvas.line(b + sign * 1.0 * n, db + sign * 1.5 * n, 0.13, colour);
  canvas.line(da, db, 0.18, colour);
  const Eigen::Vector2d tick = 1.2 * (e - n).normalized();
  canvas.line(da - tick, da + tick, 0.35, colour);
  canvas.line(db - tick, db + tick, 0.35, colour);
  // Text reads left to right or bottom to top, on the side of the line away from the points.
  double angle = -std::atan2(e.y(), e.x()) * 180.0 / std::numbers::pi;  // counter-clockwise on paper
  if (angle > 90.0 + 1e-9) angle -= 180.0;
  if (angle <= -90.0 + 1e-9) angle += 180.0;
  const double a_rad = angle * std::numbers::pi / 180.0;
  const Eigen::Vector2d text_up(-std::sin(a_rad), -std::cos(a_rad));  // the rotated text's "up"
  const Eigen::Vector2d out = sign * n, mid = 0.5 * (da + db);
  const PaperPoint at = text_up.dot(out) >= 0 ? PaperPoint(mid + 0.8 * text_up)
                                              : PaperPoint(mid - (0.8 + 0.73 * text_mm) * text_up);
  canvas.text(at, text_mm, label, Anchor::centre, false, colour, angle);
}

double draw_wrapped(Canvas& canvas, const PaperPoint& at, double width_mm, double size_mm,
                    const std::string& text, Rgb colour) {
  double y = at.y();
  std::string line;
  size_t i = 0;
  while (i <= text.size()) {
    const size_t end = std::min(text.find(' ', i), text.size());
    const std::string word = text.substr(i, end - i);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && canvas.text_width(longer, size_mm) > width_mm) {
      canvas.text({at.x(), y}, size_mm, line, Anchor::left, false, colour);
      y += 1.45 * size_mm;
      line = word;
    } else {
      line = longer;
    }
    i = end + 1;
  }
  if (!line.empty()) {
    canvas.text({at.x(), y}, size_mm, line, Anchor::left, false, colour);
    y += 1.45 * size_mm;
  }
  return y;
}

}  // namespace tessella::internal
