#include "fabricate/key_plan.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

Package grid_package(int rows, int cols, double edge) {
  return build_package(testing::flat_equilateral_grid(rows, cols, edge), {});
}

// Every panel is labelled on every sheet whose tile (inside the match lines) its triangle reaches
// into — on one sheet when it lies inside one tile, on each sheet when it crosses a match line —
// and drawn there; its label's room (key_label_half_*_mm at the view's scale) lies inside the
// sheet's window, and every START text's room inside the window and clear of every label's.
void expect_labels_on_every_sheet_they_reach(const Package& package, const KeyPlan& key) {
  std::vector<int> labelled(package.panels.size(), 0);
  for (const KeyPlanSheet& sheet : key.sheets) {
    int scale = 0;
    for (const KeyPlanView& v : key.views)
      if (v.view == sheet.view) scale = v.scale;
    const std::set<int> drawn(sheet.drawn.begin(), sheet.drawn.end());
    ASSERT_EQ(sheet.label_mm.size(), sheet.panels.size());
    const double w = key_label_half_w_mm * scale, h = key_label_half_h_mm * scale;
    const auto& win = sheet.window_mm;
    const double slack = 1e-6 * scale;  // rounding of the clamp, mm
    for (size_t i = 0; i < sheet.panels.size(); ++i) {
      const int p = sheet.panels[i];
      ++labelled[p];
      EXPECT_TRUE(drawn.count(p)) << p;
      EXPECT_EQ(key.view_of_panel[p], sheet.view);
      const Eigen::Vector2d& at = sheet.label_mm[i];
      EXPECT_TRUE(at.x() - w >= win[0] - slack && at.x() + w <= win[2] + slack && at.y() - h >= win[1] - slack &&
                  at.y() + h <= win[3] + slack)
          << "label of panel " << p << " leaves its sheet";
    }
    for (const KeyPlanStart& start : sheet.starts) {
      const double sw = key_start_half_w_mm * scale, sh = key_start_half_h_mm * scale;
      EXPECT_TRUE(start.text_mm.x() - sw >= win[0] - slack && start.text_mm.x() + sw <= win[2] + slack);
      for (const Eigen::Vector2d& label : sheet.label_mm)
        EXPECT_FALSE(std::abs(start.text_mm.x() - label.x()) < sw + w && std::abs(start.text_mm.y() - label.y()) < sh + h)
            << "START Z" << start.zone << " over a label";
    }
  }
  for (size_t p = 0; p < labelled.size(); ++p) EXPECT_GE(labelled[p], 1) << "panel " << p;
}

TEST(KeyPlan, a_flat_roof_is_one_plan_view_at_a_scale_that_keeps_labels_legible) {
  const Package package = grid_package(6, 6, 1.0);  // 1 m panels: inradius 289 mm
  const KeyPlan key = key_plan(package, {.area_width_mm = 800, .area_height_mm = 500, .label_room_mm = 7});
  ASSERT_EQ(key.views.size(), 1u);
  EXPECT_EQ(key.views[0].view, KeyView::plan);
  // 1:25 keeps 289 / 25 = 11.5 mm ≥ 7 (1:50 would give 5.8 mm); the 6 m roof even fits one sheet at
  // 1:20, the larger of the two.
  EXPECT_EQ(key.views[0].scale, 20);
  EXPECT_EQ(key.sheets.size(), 1u);
  expect_labels_on_every_sheet_they_reach(package, key);
}

TEST(KeyPlan, a_large_roof_is_split_into_sheet_windows_that_tile_its_extent) {
  const Package package = grid_package(30, 30, 1.0);
  const KeyPlan key = key_plan(package, {.area_width_mm = 380, .area_height_mm = 217});  // A3
  ASSERT_EQ(key.views.size(), 1u);
  const KeyPlanView& v = key.views[0];
  EXPECT_GT(v.tile_columns * v.tile_rows, 1);
  EXPECT_GT(v.overview_scale, v.scale);
  EXPECT_LE((v.extent_mm[2] - v.extent_mm[0]) / v.overview_scale, 380.0);
  int straddling = 0;
  for (const KeyPlanSheet& sheet : key.sheets) {
    EXPECT_NEAR(sheet.window_mm[2] - sheet.window_mm[0], 380.0 * v.scale, 1e-6);
    EXPECT_NEAR(sheet.window_mm[3] - sheet.window_mm[1], 217.0 * v.scale, 1e-6);
    // The tile inside the window, the window reaching past it by the same room on both sides.
    EXPECT_NEAR(sheet.tile_mm[0] - sheet.window_mm[0], sheet.window_mm[2] - sheet.tile_mm[2], 1e-6);
    EXPECT_NEAR(sheet.tile_mm[1] - sheet.window_mm[1], sheet.window_mm[3] - sheet.tile_mm[3], 1e-6);
    EXPECT_GT(sheet.tile_mm[0], sheet.window_mm[0]);
  }
  // A panel that crosses a tile edge is labelled on both sheets.
  std::map<int, int> sheets_of_panel;
  for (const KeyPlanSheet& sheet : key.sheets)
    for (const int p : sheet.panels) ++sheets_of_panel[p];
  for (const KeyPlanSheet& sheet : key.sheets)
    for (const int p : sheet.drawn) {
      int inside = 0, outside = 0;  // corners strictly inside and strictly outside the tile (1 mm)
      const auto& t = sheet.tile_mm;
      for (const Eigen::Vector2d& q : key.projected_mm[p]) {
        inside += q.x() > t[0] + 1 && q.x() < t[2] - 1 && q.y() > t[1] + 1 && q.y() < t[3] - 1;
        outside += q.x() < t[0] - 1 || q.x() > t[2] + 1 || q.y() < t[1] - 1 || q.y() > t[3] + 1;
      }
      if (inside > 0 && outside > 0) {
        ++straddling;
        EXPECT_GE(sheets_of_panel[p], 2) << p;
      }
    }
  EXPECT_GT(straddling, 0);
  expect_labels_on_every_sheet_they_reach(package, key);
}

TEST(KeyPlan, steep_panels_go_to_the_elevation_they_face) {
  // The octahedron's faces lean 54.7°: the upper ones stay on the plan (n_z = 0.577 ≥ 0.5); the
  // lower ones face down and sideways equally, and go to a view they face.
  const Package package = build_package(testing::octahedron_panelization(), {});
  const KeyPlan key = key_plan(package);
  for (size_t p = 0; p < package.panels.size(); ++p) {
    const double nz = package.panels[p].normal.z();
    EXPECT_EQ(key.view_of_panel[p] == KeyView::plan, nz >= 0.5) << p;
    const Eigen::Vector3d n = package.panels[p].normal;
    const std::map<KeyView, double> facing{{KeyView::south, -n.y()}, {KeyView::east, n.x()}, {KeyView::north, n.y()},
                                           {KeyView::west, -n.x()},  {KeyView::below, -n.z()}};
    if (nz < 0.5) { EXPECT_GT(facing.at(key.view_of_panel[p]), 0.5) << p; }
  }
  expect_labels_on_every_sheet_they_reach(package, key);
}

TEST(KeyPlan, refuses_an_empty_paper_area) {
  EXPECT_THROW(key_plan(grid_package(2, 2, 1.0), {.area_width_mm = 0}), InvalidInput);
}

}  // namespace
}  // namespace tessella
