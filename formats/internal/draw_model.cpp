#include "formats/internal/draw_model.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace tessella::internal {

namespace {

// Points closer than this are one point: far below a cutting table's resolution, far above the
// rounding of mm coordinates of a few metres.
constexpr double same_point_mm = 1e-6;

std::pair<long long, long long> grid(const Eigen::Vector2d& p) {
  return {std::llround(p.x() / same_point_mm), std::llround(p.y() / same_point_mm)};
}

// Each layer's name and AutoCAD colour index, in DrawLayer's order.
struct LayerStyle {
  const char* name;
  int aci;
};
constexpr std::array<LayerStyle, 6> layer_styles{
    {{"CUT", 1}, {"OUTLINE", 7}, {"ETCH", 5}, {"LABEL", 3}, {"DIM", 2}, {"SCORE", 6}}};
static_assert(static_cast<size_t>(DrawLayer::score) + 1 == layer_styles.size(), "a style for every layer");

}  // namespace

const char* draw_layer_name(DrawLayer layer) { return layer_styles[static_cast<size_t>(layer)].name; }

int draw_layer_aci(DrawLayer layer) { return layer_styles[static_cast<size_t>(layer)].aci; }

std::vector<DrawLayer> file_layers(const Drawing& drawing) {
  std::vector<DrawLayer> layers(draw_layers.begin(), draw_layers.end());
  const bool scored =
      std::any_of(drawing.paths().begin(), drawing.paths().end(), [](const DrawPath& p) { return p.layer == DrawLayer::score; }) ||
      std::any_of(drawing.texts().begin(), drawing.texts().end(), [](const DrawText& t) { return t.layer == DrawLayer::score; });
  if (scored) layers.insert(layers.begin(), DrawLayer::score);  // first: drawn under the cut outlines
  return layers;
}

size_t Drawing::KeyHash::operator()(const Key& key) const {
  // FNV-1a over the key's fields: cheap, and only equal keys must collide.
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(static_cast<std::uint64_t>(std::get<0>(key))), mix(std::get<1>(key) ? 1 : 0);
  for (const auto& [x, y] : std::get<2>(key)) mix(static_cast<std::uint64_t>(x)), mix(static_cast<std::uint64_t>(y));
  mix(std::hash<std::string>{}(std::get<3>(key)));
  return static_cast<size_t>(h);
}

void Drawing::add_path(DrawLayer layer, std::vector<Eigen::Vector2d> points, bool closed) {
  std::vector<Eigen::Vector2d> kept;
  for (const auto& p : points)
    if (kept.empty() || (p - kept.back()).norm() > same_point_mm) kept.push_back(p);
  if (closed && kept.size() > 1 && (kept.front() - kept.back()).norm() <= same_point_mm)
    kept.pop_back();
  if (kept.size() < 2) return;
  if (kept.size() == 2) closed = false;  // a closed two-point path is a line drawn twice
  // The same point set on the same layer is a duplicate whatever the start or direction.
  std::vector<std::pair<long long, long long>> key_points;
  for (const auto& p : kept) key_points.push_back(grid(p));
  std::sort(key_points.begin(), key_points.end());
  if (!keys_.insert(Key{static_cast<int>(layer), closed, key_points, ""}).second) return;
  paths_.push_back({layer, std::move(kept), closed, scope_});
}

void Drawing::add_line(DrawLayer layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  add_path(layer, {a, b}, false);
}

void Drawing::add_text(const DrawText& text) {
  if (text.text.empty()) return;
  if (!keys_
           .insert(Key{100 + static_cast<int>(text.layer), false, {grid(text.position)}, text.text})
           .second)
    return;
  texts_.push_back(text);
  texts_.back().dimension = scope_;
}

void Drawing::begin_dimension(const DrawDimension& dimension) {
  dimensions_.push_back(dimension);
  scope_ = static_cast<int>(dimensions_.size()) - 1;
}

double estimated_text_width_mm(const std::string& text, double height_mm) {
  double units = 0.0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, "%%d") == 0) {
      units += 0.5;
      i += 2;
      continue;
    }
    units += (text[i] == ' ' || text[i] == '.' || text[i] == ',') ? 0.45 : 0.9;
  }
  return units * height_mm;
}

std::array<double, 4> Drawing::extent() const {
  std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
  const auto grow = [&](const Eigen::Vector2d& p) {
    box[0] = std::min(box[0], p.x()), box[1] = std::min(box[1], p.y());
    box[2] = std::max(box[2], p.x()), box[3] = std::max(box[3], p.y());
  };
  for (const auto& path : paths_)
    for (const auto& p : path.points) grow(p);
  for (const auto& t : texts_) {
    const double w = estimated_text_width_mm(t.text, t.height_mm);
    const double x0 = t.align == TextAlign::left ? 0.0 : t.align == TextAlign::centre ? -w / 2 : -w;
    const double a = t.angle_deg * 3.14159265358979323846 / 180.0;
    const Eigen::Vector2d ux(std::cos(a), std::sin(a)), uy(-std::sin(a), std::cos(a));
    for (const double dx : {x0, x0 + w})
      for (const double dy : {-0.3 * t.height_mm, 1.2 * t.height_mm})
        grow(t.position + dx * ux + dy * uy);
  }
  if (box[0] > box[2]) return {0.0, 0.0, 1.0, 1.0};
  return box;
}


}  // namespace tessella::internal
