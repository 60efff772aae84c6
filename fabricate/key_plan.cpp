#include "fabricate/key_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/errors.h"
#include "fabricate/internal/key_plan_labels.h"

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

// Paper room beyond a match line (mm): a panel of the 90th percentile of size, so that panels
// across the line are drawn whole on both sheets (a few long edge panels would take the room of
// many), and its label; at most a fifth of the drawing area's short side.
constexpr double overlap_panel_share = 0.9, overlap_label_gap_mm = 6.0, max_overlap_share = 0.2;

// The tile (inside the match lines) on paper, per axis: the whole area when the view fits it,
// else the area less the overlap on both sides. {tile_w, tile_h} mm.
std::array<double, 2> tile_paper_mm(const KeyPlan& plan, const KeyPlanView& v, const KeyPlanOptions& options) {
  std::vector<double> sizes;
  for (const int p : v.panels) {
    const auto& t = plan.projected_mm[p];
    double size = 0.0;
    for (int axis = 0; axis < 2; ++axis)
      size = std::max(size, std::max({t[0][axis], t[1][axis], t[2][axis]}) - std::min({t[0][axis], t[1][axis], t[2][axis]}));
    sizes.push_back(size);
  }
  const size_t k = std::min(sizes.size() - 1, static_cast<size_t>(overlap_panel_share * sizes.size()));
  std::nth_element(sizes.begin(), sizes.begin() + k, sizes.end());
  const double largest = sizes[k];
  const double overlap = std::min(max_overlap_share * std::min(options.area_width_mm, options.area_height_mm),
                                  largest / v.scale + key_label_half_w_mm + overlap_label_gap_mm);
  const double w = (v.extent_mm[2] - v.extent_mm[0]) / v.scale, h = (v.extent_mm[3] - v.extent_mm[1]) / v.scale;
  return {w <= options.area_width_mm ? options.area_width_mm : options.area_width_mm - 2 * overlap,
          h <= options.area_height_mm ? options.area_height_mm : options.area_height_mm - 2 * overlap};
}

bool boxes_meet(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

void add_sheets(const KeyPlan& plan, const KeyPlanView& v, const KeyPlanOptions& options,
                const std::array<double, 2>& tile_paper, const std::map<int, int>& zone_start,
                const std::vector<int>& zone_of_panel, std::vector<KeyPlanSheet>& sheets) {
  const double tile_w = tile_paper[0] * v.scale, tile_h = tile_paper[1] * v.scale;
  const double reach_u = 0.5 * (options.area_width_mm - tile_paper[0]) * v.scale,
               reach_v = 0.5 * (options.area_height_mm - tile_paper[1]) * v.scale;
  const double cu = 0.5 * (v.extent_mm[0] + v.extent_mm[2]), cv = 0.5 * (v.extent_mm[1] + v.extent_mm[3]);
  const double u0 = cu - 0.5 * v.tile_columns * tile_w, v_top = cv + 0.5 * v.tile_rows * tile_h;
  std::vector<KeyPlanSheet> grid(static_cast<size_t>(v.tile_columns) * v.tile_rows);
  for (int row = 0; row < v.tile_rows; ++row)
    for (int col = 0; col < v.tile_columns; ++col) {
      KeyPlanSheet& s = grid[row * v.tile_columns + col];
      s.view = v.view, s.tile_column = col, s.tile_row = row;
      s.tile_mm = {u0 + col * tile_w, v_top - (row + 1) * tile_h, u0 + (col + 1) * tile_w, v_top - row * tile_h};
      s.window_mm = {s.tile_mm[0] - reach_u, s.tile_mm[1] - reach_v, s.tile_mm[2] + reach_u, s.tile_mm[3] + reach_v};
    }
  // Drawn on every window its box touches, for the context across match lines.
  for (const int p : v.panels) {
    std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& q : plan.projected_mm[p])
      box = {std::min(box[0], q.x()), std::min(box[1], q.y()), std::max(box[2], q.x()), std::max(box[3], q.y())};
    // The windows it touches: the tiles its box, grown by the windows' reach, overlaps.
    const auto column = [&](double u) {
      return std::clamp(static_cast<int>(std::floor((u - u0) / tile_w)), 0, v.tile_columns - 1);
    };
    const auto row_of = [&](double vv) {
      return std::clamp(static_cast<int>(std::floor((v_top - vv) / tile_h)), 0, v.tile_rows - 1);
    };
    for (int row = row_of(box[3] + reach_v); row <= row_of(box[1] - reach_v); ++row)
      for (int col = column(box[0] - reach_u); col <= column(box[2] + reach_u); ++col) {
        KeyPlanSheet& s = grid[row * v.tile_columns + col];
        if (boxes_meet(box, s.window_mm)) s.drawn.push_back(p);
      }
  }
  for (KeyPlanSheet& s : grid) internal::label_sheet(s, plan, v.scale, zone_start, zone_of_panel);
  for (KeyPlanSheet& s : grid)
    if (!s.panels.empty()) sheets.push_back(std::move(s));
}

}  // namespace

const char* key_view_name(KeyView view) {
  // In KeyView's order.
  static constexpr std::array<const char*, 6> names{"Plan",           "South elevation", "East elevation",
                                                    "North elevation", "West elevation", "View from below"};
  static_assert(static_cast<size_t>(KeyView::below) + 1 == names.size(), "a name for every view");
  return names[static_cast<size_t>(view)];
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
    plan.views.push_back(v);
  }
  std::vector<std::array<double, 2>> tiles;
  for (KeyPlanView& v : plan.views) {
    tiles.push_back(tile_paper_mm(plan, v, options));
    const double w = v.extent_mm[2] - v.extent_mm[0], h = v.extent_mm[3] - v.extent_mm[1];
    v.tile_columns = std::max(1, static_cast<int>(std::ceil(w / v.scale / tiles.back()[0] - 1e-9)));
    v.tile_rows = std::max(1, static_cast<int>(std::ceil(h / v.scale / tiles.back()[1] - 1e-9)));
  }
  // Each zone's first panel in the sequence is where its START goes.
  std::map<int, int> zone_start;
  std::vector<int> zone_of_panel(n);
  for (const int p : by_sequence) zone_start.emplace(package.panels[p].zone, p), zone_of_panel[p] = package.panels[p].zone;
  for (size_t i = 0; i < plan.views.size(); ++i)
    add_sheets(plan, plan.views[i], options, tiles[i], zone_start, zone_of_panel, plan.sheets);
  return plan;
}

}  // namespace tessella
