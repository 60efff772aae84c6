#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

struct _cairo;

namespace tessella::internal {

/// Paper millimetres, y down from the sheet's top-left corner (cairo's own orientation).
using PaperPoint = Eigen::Vector2d;

enum class Anchor { left, centre, right };

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// Polygons or polylines gathered into one path, so that one fill or one stroke draws them all:
/// a key plan or cutting sheet of 100k panels is otherwise hundreds of thousands of operations
/// that cairo records and replays one by one when the page is shown.
class PathBatch {
 public:
  void add(const std::vector<PaperPoint>& points, bool closed);
  void add_line(const PaperPoint& a, const PaperPoint& b) { add({a, b}, false); }
  bool empty() const { return starts_.empty(); }

 private:
  friend class Canvas;
  std::vector<PaperPoint> points_;
  std::vector<size_t> starts_;  ///< into points_, one per polyline
  std::vector<char> closed_;
};

/// Thin drawing helpers over one cairo context whose user unit is the paper millimetre; every
/// page of the drawing set draws through them, so line weights and lettering stay uniform.
/// Text is real PDF text in DejaVu Sans Condensed (searchable, what pdftotext reads).
class Canvas {
 public:
  explicit Canvas(_cairo* cr) : cr_(cr) {}
  _cairo* context() const { return cr_; }

  void stroke_polyline(const std::vector<PaperPoint>& points, bool closed, double width_mm, Rgb colour,
                       double dash_mm = 0.0);
  void line(const PaperPoint& a, const PaperPoint& b, double width_mm, Rgb colour, double dash_mm = 0.0);
  void fill_polygon(const std::vector<PaperPoint>& points, Rgb colour);
  /// Every polygon of the batch filled, as fill_polygon fills each: their union (each is laid
  /// counter-clockwise, so that overlaps add up under the nonzero rule instead of cancelling).
  void fill(const PathBatch& polygons, Rgb colour);
  /// Every polyline of the batch stroked, as stroke_polyline strokes each.
  void stroke(const PathBatch& polylines, double width_mm, Rgb colour, double dash_mm = 0.0);
  void rectangle(double x, double y, double w, double h, double width_mm, Rgb colour);
  /// Text with its baseline at y; `size_mm` is the font size (cap height ≈ 0.73 of it).
  void text(const PaperPoint& at, double size_mm, const std::string& text, Anchor anchor = Anchor::left,
            bool bold = false, Rgb colour = {}, double angle_deg = 0.0);
  double text_width(const std::string& text, double size_mm, bool bold = false) const;
  /// Arrow head at `tip` pointing along tip − from.
  void arrow(const PaperPoint& from, const PaperPoint& tip, double width_mm, Rgb colour);

  void clip_to(double x, double y, double w, double h);
  void reset_clip();

 private:
  void font(double size_mm, bool bold) const;
  void trace(const PathBatch& batch, bool counter_clockwise);
  _cairo* cr_;
};

/// A dimension between a and b (paper mm), drawn `offset_mm` to the left of a→b with extension
/// lines from the points, oblique ticks and `label` centred above the dimension line.
void draw_dimension(Canvas& canvas, const PaperPoint& a, const PaperPoint& b, double offset_mm,
                    const std::string& label, double text_mm, Rgb colour);

/// `text` word-wrapped to `width_mm` from baseline y; returns the baseline after the last line.
double draw_wrapped(Canvas& canvas, const PaperPoint& at, double width_mm, double size_mm,
                    const std::string& text, Rgb colour = {});

}  // namespace tessella::internal
