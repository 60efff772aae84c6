#include "fabricate/internal/key_plan_labels.h"

#include <algorithm>
#include <cmath>

namespace tessella::internal {

namespace {

using Vec2 = Eigen::Vector2d;

// The polygon's part on the inner side of the line u = value (axis 0) or v = value (axis 1).
std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& polygon, int axis, double value, bool keep_above) {
  std::vector<Vec2> out;
  const auto inside = [&](const Vec2& p) { return keep_above ? p[axis] >= value : p[axis] <= value; };
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) {
      const double s = (value - a[axis]) / (b[axis] - a[axis]);
      out.push_back(a + s * (b - a));
    }
  }
  return out;
}

double signed_area(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

struct Box {
  Vec2 centre;
  double half_w, half_h;
  double overlap(const Box& o) const {
    const double w = std::min(centre.x() + half_w, o.centre.x() + o.half_w) -
                     std::max(centre.x() - half_w, o.centre.x() - o.half_w);
    const double h = std::min(centre.y() + half_h, o.centre.y() + o.half_h) -
                     std::max(centre.y() - half_h, o.centre.y() - o.half_h);
    return w > 0 && h > 0 ? w * h : 0.0;
  }
};

// A part below this share of its triangle is a sliver of rounding, not a reach into the window.
constexpr double least_part_share = 1e-6;
// START candidates: 8 directions, 1 … 4 steps of a label and a START box from the panel's label.
constexpr int start_rings = 4;

Vec2 clamp_into(const Vec2& p, const std::array<double, 4>& window, double half_w, double half_h) {
  const double u0 = window[0] + half_w, u1 = window[2] - half_w, v0 = window[1] + half_h, v1 = window[3] - half_h;
  return {u0 <= u1 ? std::clamp(p.x(), u0, u1) : 0.5 * (window[0] + window[2]),
          v0 <= v1 ? std::clamp(p.y(), v0, v1) : 0.5 * (window[1] + window[3])};
}

KeyPlanStart place_start(int zone, int panel, const Vec2& label, const std::vector<Box>& labels,
                         const std::array<double, 4>& window, double scale) {
  const double sw = key_start_half_w_mm * scale, sh = key_start_half_h_mm * scale;
  const double lw = key_label_half_w_mm * scale, lh = key_label_half_h_mm * scale;
  constexpr std::array<std::pair<double, double>, 8> directions{
      {{0, 1}, {0, -1}, {1, 0}, {-1, 0}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};
  KeyPlanStart best{zone, panel, label, label};
  double least = 1e300;
  for (int ring = 1; ring <= start_rings; ++ring)
    for (const auto& [du, dv] : directions) {
      const Vec2 at = clamp_into(label + ring * Vec2(du * (lw + sw), dv * (lh + sh)), window, sw, sh);
      const Box box{at, sw, sh};
      double overlap = 0.0;
      for (const Box& other : labels) overlap += box.overlap(other);
      if (overlap < least) least = overlap, best.text_mm = at;
      if (overlap == 0.0) return best;
    }
  return best;
}

}  // namespace

std::vector<Vec2> clip_to_window(const std::array<Vec2, 3>& t, const std::array<double, 4>& window) {
  std::vector<Vec2> polygon(t.begin(), t.end());
  polygon = clip_half_plane(polygon, 0, window[0], true);
  if (!polygon.empty()) polygon = clip_half_plane(polygon, 0, window[2], false);
  if (!polygon.empty()) polygon = clip_half_plane(polygon, 1, window[1], true);
  if (!polygon.empty()) polygon = clip_half_plane(polygon, 1, window[3], false);
  return polygon;
}

void label_sheet(KeyPlanSheet& sheet, const KeyPlan& plan, int scale, const std::map<int, int>& zone_start,
                 const std::vector<int>& zone_of_panel) {
  const double half_w = key_label_half_w_mm * scale, half_h = key_label_half_h_mm * scale;
  std::vector<Box> boxes;
  for (const int p : sheet.drawn) {
    const std::vector<Vec2> part = clip_to_window(plan.projected_mm[p], sheet.tile_mm);
    const double whole = std::abs(signed_area({plan.projected_mm[p].begin(), plan.projected_mm[p].end()}));
    if (part.size() < 3 || std::abs(signed_area(part)) <= least_part_share * whole) continue;
    const Vec2 at = clamp_into(plan.label_mm[p], sheet.window_mm, half_w, half_h);
    sheet.panels.push_back(p);
    sheet.label_mm.push_back(at);
    boxes.push_back({at, half_w, half_h});
  }
  for (size_t i = 0; i < sheet.panels.size(); ++i) {
    const auto it = zone_start.find(zone_of_panel[sheet.panels[i]]);
    if (it != zone_start.end() && it->second == sheet.panels[i])
      sheet.starts.push_back(place_start(it->first, sheet.panels[i], sheet.label_mm[i], boxes, sheet.window_mm, scale));
  }
}

}  // namespace tessella::internal
