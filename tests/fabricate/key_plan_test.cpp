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

// Every panel is labelled on exactly one sheet, the one whose window holds its label point, and
// drawn on that sheet too.
void expect_each_panel_labelled_once(const Package& package, const KeyPlan& key) {
  std::vector<int> labelled(package.panels.size(), 0);
  for (const KeyPlanSheet& sheet : key.sheets) {
    const std::set<int> drawn(sheet.drawn.begin(), sheet.drawn.end());
    for (const int p : sheet.panels) {
      ++labelled[p];
      EXPECT_TRUE(drawn.count(p)) << p;
      EXPECT_EQ(key.view_of_panel[p], sheet.view);
    }
  }
  for (size_t p = 0; p < labelled.size(); ++p) EXPECT_EQ(labelled[p], 1) << "panel " << p;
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
  expect_each_panel_labelled_once(package, key);
}

TEST(KeyPlan, a_large_roof_is_split_into_sheet_windows_that_tile_its_extent) {
  const Package package = grid_package(30, 30, 1.0);
  const KeyPlan key = key_plan(package, {.area_width_mm = 380, .area_height_mm = 217});  // A3
  ASSERT_EQ(key.views.size(), 1u);
  const KeyPlanView& v = key.views[0];
  EXPECT_GT(v.tile_columns * v.tile_rows, 1);
  EXPECT_GT(v.overview_scale, v.scale);
  EXPECT_LE((v.extent_mm[2] - v.extent_mm[0]) / v.overview_scale, 380.0);
  for (const KeyPlanSheet& sheet : key.sheets) {
    EXPECT_NEAR(sheet.window_mm[2] - sheet.window_mm[0], 380.0 * v.scale, 1e-6);
    EXPECT_NEAR(sheet.window_mm[3] - sheet.window_mm[1], 217.0 * v.scale, 1e-6);
  }
  expect_each_panel_labelled_once(package, key);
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
  expect_each_panel_labelled_once(package, key);
}

TEST(KeyPlan, refuses_an_empty_paper_area) {
  EXPECT_THROW(key_plan(grid_package(2, 2, 1.0), {.area_width_mm = 0}), InvalidInput);
}

}  // namespace
}  // namespace tessella
