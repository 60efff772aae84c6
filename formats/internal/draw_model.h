#pragma once
#include "formats/internal/number_text.h"  // fixed(): the drawings' numbers
#include <Eigen/Core>
#include <array>
#include <unordered_set>
#include <string>
#include <tuple>
#include <vector>

namespace tessella::internal {

/// The layers of every drawing and cutting plan (docs/architecture.md §5.12, issue 9), in output order,
/// and SCORE: the numbered cut sequence of a stock sheet, in a file only when something is on it.
enum class DrawLayer { cut, outline, etch, label, dim, score };
inline constexpr std::array<DrawLayer, 5> draw_layers{
    DrawLayer::cut, DrawLayer::outline, DrawLayer::etch, DrawLayer::label, DrawLayer::dim};
const char* draw_layer_name(DrawLayer layer);  ///< "CUT", "OUTLINE", "ETCH", "LABEL", "DIM", "SCORE"
int draw_layer_aci(DrawLayer layer);           ///< AutoCAD colour index: 1, 7, 5, 3, 2, 6

enum class TextAlign { left, centre, right };

/// A polyline in mm; two points and open: a line.
struct DrawPath {
  DrawLayer layer = DrawLayer::outline;
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
  int dimension = -1;  ///< index of the DrawDimension it draws; -1: a plain path
};

/// Single-line text for people; `position` is on the baseline (left end, centre or right end).
struct DrawText {
  DrawLayer layer = DrawLayer::label;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double height_mm = 3.5;  ///< cap height
  std::string text;        ///< ASCII; "%%d" stands for the degree sign
  double angle_deg = 0.0;
  TextAlign align = TextAlign::left;
  int dimension = -1;  ///< index of the DrawDimension it labels; -1: plain text
};

/// An aligned dimension between a and b, or the angle at `vertex` from a to b: DXF writes it as
/// one DIMENSION entity (aligned, or 3-point angular), SVG draws the paths and texts added inside
/// its scope (Drawing::begin_dimension … end_dimension).
struct DrawDimension {
  DrawLayer layer = DrawLayer::dim;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  ///< measured points
  /// Aligned: where the dimension line meets the extension line of b; angular: a point on the arc.
  Eigen::Vector2d line_point = Eigen::Vector2d::Zero();
  Eigen::Vector2d text_point = Eigen::Vector2d::Zero();  ///< middle of the text
  std::string text;        ///< as shown ("l0 800.0")
  double height_mm = 3.5;
  double text_angle_deg = 0.0;
  bool is_angular = false;  ///< the angle at `vertex` between the rays to a and to b
  Eigen::Vector2d vertex = Eigen::Vector2d::Zero();
};

/// A format-neutral 2D drawing in mm (y up) that the DXF and SVG writers both render, so the two
/// files hold the same entities. Adding drops repeated points, paths that collapse to a point,
/// and exact repeats of an entity already on the same layer: no zero-length or duplicate entities.
class Drawing {
 public:
  void add_path(DrawLayer layer, std::vector<Eigen::Vector2d> points, bool closed);
  void add_line(DrawLayer layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void add_text(const DrawText& text);
  /// Paths and texts added until end_dimension() draw this dimension (they carry its index).
  void begin_dimension(const DrawDimension& dimension);
  void end_dimension() { scope_ = -1; }

  const std::vector<DrawPath>& paths() const { return paths_; }
  const std::vector<DrawText>& texts() const { return texts_; }
  const std::vector<DrawDimension>& dimensions() const { return dimensions_; }

  /// Bounding box of the paths and (estimated) text boxes: {min_x, min_y, max_x, max_y}.
  std::array<double, 4> extent() const;

 private:
  using Key = std::tuple<int, bool, std::vector<std::pair<long long, long long>>, std::string>;
  struct KeyHash {
    size_t operator()(const Key& key) const;
  };
  std::vector<DrawPath> paths_;
  std::vector<DrawText> texts_;
  std::vector<DrawDimension> dimensions_;
  int scope_ = -1;
  std::unordered_set<Key, KeyHash> keys_;  ///< only asked whether a key is in: no order needed
};

/// The layers a drawing's file lists, in drawing order: SCORE first when a path or text is on it
/// (so that the cut outlines are drawn over the cuts along them), then draw_layers.
std::vector<DrawLayer> file_layers(const Drawing& drawing);

/// Width of `text` at cap height `height_mm`, as the drawings estimate it (sans-serif).
double estimated_text_width_mm(const std::string& text, double height_mm);

}  // namespace tessella::internal
