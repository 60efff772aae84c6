#include "fabricate/key_plan.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace tessella {
namespace {

using Vec2 = Eigen::Vector2d;

// The architect's scales, 1:n.
constexpr std::array<int, 17> standard_scales{10,  20,  25,  50,   75,   100,  125,  200, 250,
                                              500, 750, 1000, 1250, 2000, 2500, 5000, 10000};

// Only steeper panels leave the plan: at 60° a triangle keeps half its width in plan projection.
constexpr double plan_min_normal_z = 0.5;

KeyView view_of(const Eigen::Vector3d& n) {
  if (n.z() >= plan_min_normal_z) return KeyView::plan;
  const std::array<std::pair<double, KeyView>, 5> facing{{{-n.y(), KeyView::south},
                                                          {n.x(), KeyView::east},
                                                          {n.y(), KeyView::north},
                                                          {-n.x(), KeyView::west},
                                                          {-n.z(), KeyView::below}}};
  return std::max_element(facing.begin(), facing.end(),
                          [](const auto& a, const auto& b) { return a.first < b.first; })
      ->second;
}

// The viewer's right and up in model axes.
Vec2 project(KeyView view, const Eigen::Vector3d& p) {
  switch (view) {
    case KeyView::plan:
      return {p.x(), p.y()};
    case KeyView::south:
      return {p.x(), p.z()};
    case KeyView::east:
      return {p.y(), p.z()};
    case KeyView::north:
      return {-p.x(), p.z()};
    case KeyView::west:
      return {-p.y(), p.z()};
    case KeyView::below:
      return {p.x(), -p.y()};
  }
  return {p.x(), p.y()};
}

double inradius(const std::array<Vec2, 3>& t) {
  const double a = (t[1] - t[0]).norm(), b = (t[2] - t[1]).norm(), c = (t[0] - t[2]).norm();
  const Vec2 e = t[1] - t[0], f = t[2] - t[0];
  const double area = 0.5 * std::abs(e.x() * f.y() - e.y() * f.x());
  return a + b + c > 0 ? 2.0 * area / (a + b + c) : 0.0;
}

Vec2 incenter(const std::array<Vec2, 3>& t) {
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  if (a + b + c <= 0) return t[0];
  return (a * t[0] + b * t[1] + c * t[2]) / (a + b + c);
}

int tile_scale(const std::vector<double>& inradii_mm, double room_mm) {
  std::vector<double> r = inradii_mm;
  const size_t k = r.size() / 10;
  std::nth_element(r.begin(), r.begin() + k, r.end());
  const double needed = r[k] / room_mm;  // the largest 1:n that keeps the room
  int scale = standard_scales.front();
  for (const int s : standard_scales)
    if (s <= needed) scale = s;
  return scale;
}

int overview_scale(double width_mm, double height_mm, const KeyPlanOptions& options) {
  for (const int s : standard_scales)
    if (width_mm / s <= options.area_width_mm && height_mm / s <= options.area_height_mm) return s;
  return standard_scales.back();
}

void add_sheets(const KeyPlan& plan, const KeyPlanView& v, const KeyPlanOptions& options,
                std::vector<KeyPlanSheet>& sheets) {
  const double tile_w = options.area_width_mm * v.scale, tile_h = options.area_height_mm * v.scale;
  const double cu = 0.5 * (v.extent_mm[0] + v.extent_mm[2]), cv = 0.5 * (v.extent_mm[1] + v.extent_mm[3]);
  const double u0 = cu - 0.5 * v.tile_columns * tile_w, v_top = cv + 0.5 * v.tile_rows * tile_h;
  std::vector<KeyPlanSheet> grid(static_cast<size_t>(v.tile_columns) * v.tile_rows);
  for (int row = 0; row < v.tile_rows; ++row)
    for (int col = 0; col < v.tile_columns; ++col) {
      KeyPlanSheet& s = grid[row * v.tile_columns + col];
      s.view = v.view, s.tile_column = col, s.tile_row = row;
      s.window_mm = {u0 + col * tile_w, v_top - (row + 1) * tile_h, u0 + (col + 1) * tile_w,
                     v_top - row * tile_h};
    }
  for (const int p : v.panels) {
    const Vec2 c = plan.label_mm[p];
    const int col = std::clamp(static_cast<int>(std::floor((c.x() - u0) / tile_w)), 0, v.tile_columns - 1);
    const int row = std::clamp(static_cast<int>(std::floor((v_top - c.y()) / tile_h)), 0, v.tile_rows - 1);
    grid[row * v.tile_columns + col].panels.push_back(p);
    // Drawn on every window its box touches, for the context across match lines.
    std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& q : plan.projected_mm[p])
      box = {std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()), std::max(box[3], q.y())};
    const int c0 = std::clamp(static_cast<int>(std::floor((box[0] - u0) / tile_w)), 0, v.tile_columns - 1);
    const int c1 = std::clamp(static_cast<int>(std::floor((box[2] - u0) / tile_w)), 0, v.tile_columns - 1);
    const int r0 = std::clamp(static_cast<int>(std::floor((v_top - box[3]) / tile_h)), 0, v.tile_rows - 1);
    const int r1 = std::clamp(static_cast<int>(std::floor((v_top - box[1]) / tile_h)), 0, v.tile_rows - 1);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) grid[row * v.tile_columns + col].drawn.push_back(p);
  }
  for (KeyPlanSheet& s : grid)
    if (!s.panels.empty()) sheets.push_back(std::move(s));
}

}  // namespace

const char* key_view_name(KeyView view) {
  switch (view) {
    case KeyView::plan:
      return "Plan";
    case KeyView::south:
      return "South elevation";
    case KeyView::east:
      return "East elevation";
    case KeyView::north:
      return "North elevation";
    case KeyView::west:
      return "West elevation";
    case KeyView::below:
      return "View from below";
  }
  return "Plan";
}

KeyPlan key_plan(const Package& package, const KeyPlanOptions& options) {
  if (!(options.area_width_mm > 0) || !(options.area_height_mm > 0) || !(options.label_room_mm > 0))
    throw InvalidInput("key_plan: area_width_mm, area_height_mm and label_room_mm must be positive");
  const double mm = metres_per_unit(package.job.units) * 1000.0;
  const int n = static_cast<int>(package.panels.size());
  KeyPlan plan;
  plan.view_of_panel.resize(n);
  plan.projected_mm.resize(n);
  plan.label_mm.resize(n);
  std::vector<int> by_sequence(n);
  for (int p = 0; p < n; ++p) by_sequence[p] = p;
  std::sort(by_sequence.begin(), by_sequence.end(),
            [&](int a, int b) { return package.panels[a].sequence < package.panels[b].sequence; });
  std::array<KeyPlanView, key_views.size()> views;
  for (const int p : by_sequence) {
    const Panel& panel = package.panels[p];
    const KeyView view = view_of(panel.normal);
    plan.view_of_panel[p] = view;
    for (int k = 0; k < 3; ++k)
      plan.projected_mm[p][k] = project(view, panel.corners.row(k).transpose() * mm);
    plan.label_mm[p] = incenter(plan.projected_mm[p]);
    views[static_cast<int>(view)].panels.push_back(p);
  }
  for (size_t i = 0; i < views.size(); ++i) {
    KeyPlanView& v = views[i];
    if (v.panels.empty()) continue;
    v.view = key_views[i];
    v.extent_mm = {1e300, 1e300, -1e300, -1e300};
    std::vector<double> radii;
    for (const int p : v.panels) {
      for (const Vec2& q : plan.projected_mm[p])
        v.extent_mm = {std::min(v.extent_mm[0], q.x()), std::min(v.extent_mm[1], q.y()),
                       std::max(v.extent_mm[2], q.x()), std::max(v.extent_mm[3], q.y())};
      radii.push_back(inradius(plan.projected_mm[p]));
    }
    const double w = v.extent_mm[2] - v.extent_mm[0], h = v.extent_mm[3] - v.extent_mm[1];
    v.overview_scale = overview_scale(w, h, options);
    v.scale = std::min(tile_scale(radii, options.label_room_mm), v.overview_scale);
    v.tile_columns = std::max(1, static_cast<int>(std::ceil(w / v.scale / options.area_width_mm - 1e-9)));
    v.tile_rows = std::max(1, static_cast<int>(std::ceil(h / v.scale / options.area_height_mm - 1e-9)));
    plan.views.push_back(v);
  }
  for (const KeyPlanView& v : plan.views) add_sheets(plan, v, options, plan.sheets);
  return plan;
}

}  // namespace tessella
