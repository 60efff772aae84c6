#pragma once
#include <Eigen/Core>
#include <array>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace tessella::internal {

/// The layers of every drawing and cutting plan (DESIGN.md §6, issue 9), in output order.
enum class DrawLayer { cut, outline, etch, label, dim };
inline constexpr std::array<DrawLayer, 5> draw_layers{
    DrawLayer::cut, DrawLayer::outline, DrawLayer::etch, DrawLayer::label, DrawLayer::dim};
const char* draw_layer_name(DrawLayer layer);  ///< "CUT", "OUTLINE", "ETCH", "LABEL", "DIM"
int draw_layer_aci(DrawLayer layer);           ///< AutoCAD colour index: 1, 7, 5, 3, 2

enum class TextAlign { left, centre, right };

/// A polyline in mm; two points and open: a line.
struct DrawPath {
  DrawLayer layer = DrawLayer::outline;
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
};

/// Single-line text for people; `position` is on the baseline (left end, centre or right end).
struct DrawText {
  DrawLayer layer = DrawLayer::label;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double height_mm = 3.5;  ///< cap height
  std::string text;        ///< ASCII; "%%d" stands for the degree sign
  double angle_deg = 0.0;
  TextAlign align = TextAlign::left;
};

/// A format-neutral 2D drawing in mm (y up) that the DXF and SVG writers both render, so the two
/// files hold the same entities. Adding drops repeated points, paths that collapse to a point,
/// and exact repeats of an entity already on the same layer: no zero-length or duplicate entities.
class Drawing {
 public:
  void add_path(DrawLayer layer, std::vector<Eigen::Vector2d> points, bool closed);
  void add_line(DrawLayer layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void add_text(const DrawText& text);

  const std::vector<DrawPath>& paths() const { return paths_; }
  const std::vector<DrawText>& texts() const { return texts_; }

  /// Bounding box of the paths and (estimated) text boxes: {min_x, min_y, max_x, max_y}.
  std::array<double, 4> extent() const;

 private:
  using Key = std::tuple<int, bool, std::vector<std::pair<long long, long long>>, std::string>;
  std::vector<DrawPath> paths_;
  std::vector<DrawText> texts_;
  std::set<Key> keys_;
};

/// Width of `text` at cap height `height_mm`, as the drawings estimate it (sans-serif).
double estimated_text_width_mm(const std::string& text, double height_mm);

/// "12.5" style numbers: fixed decimals, trailing zeros kept, "-0.0" printed as "0.0".
std::string fixed(double value, int decimals);

}  // namespace tessella::internal
