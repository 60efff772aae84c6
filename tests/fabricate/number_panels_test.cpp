#include "fabricate/number_panels.h"

#include <algorithm>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "fabricate/build_package.h"
#include "fabricate/installation_sequence.h"
#include "fabricate/numbered_id.h"
#include "fabricate/order_types.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

// Strips of 3, 5, 5 and 2 quads with heights 1.0, 0.5, 0.8, 0.5: the type of height 0.5 has 14
// panels, 0.8 has 10 and 1.0 has 6, so count alone decides, against the order of area.
Panelization staircase() { return testing::flat_staircase({3, 5, 5, 2}, {1.0, 0.5, 0.8, 0.5}); }

TEST(NumberedId, pads_to_a_common_width_that_grows_with_the_largest_number) {
  EXPECT_EQ(numbered_id("T", 3, 2, 12), "T03");
  EXPECT_EQ(numbered_id("T", 3, 2, 100), "T003");
  EXPECT_EQ(numbered_id("T01-", 127, 4, 9999), "T01-0127");
  EXPECT_EQ(numbered_id("T01-", 127, 4, 10000), "T01-00127");
}

TEST(OrderTypes, orders_by_count_then_area) {
  const Panelization p = staircase();  // types in first-appearance order: h = 1.0, 0.5, 0.8
  EXPECT_EQ(order_types(p), (std::vector<int>{1, 2, 0}));
  // Equal counts: the larger panel first.
  const Panelization q = testing::flat_staircase({2, 2, 2}, {0.3, 0.9, 0.6});
  EXPECT_EQ(order_types(q), (std::vector<int>{1, 2, 0}));
}

TEST(NumberPanels, ids_are_unique_well_formed_and_numbered_along_the_sequence) {
  const Panelization p = staircase();
  const Topology topology = build_topology(p.surface);
  const PanelNumbering numbering = number_panels(p, topology);
  const std::set<std::string> unique(numbering.panel_id.begin(), numbering.panel_id.end());
  EXPECT_EQ(unique.size(), numbering.panel_id.size());
  const std::regex pattern("T0[1-3]-00[0-9][0-9]");
  for (const std::string& id : numbering.panel_id) EXPECT_TRUE(std::regex_match(id, pattern)) << id;
  EXPECT_EQ(numbering.type_id, (std::vector<std::string>{"T03", "T01", "T02"}));
  // Within a type, the number grows with the sequence and starts at 1 without gaps.
  for (int t = 0; t < 3; ++t) {
    std::vector<std::pair<int, std::string>> panels;
    for (size_t f = 0; f < p.type_of_face.size(); ++f)
      if (p.type_of_face[f] == t) panels.emplace_back(numbering.sequence[f], numbering.panel_id[f]);
    std::sort(panels.begin(), panels.end());
    for (size_t i = 0; i < panels.size(); ++i)
      EXPECT_EQ(panels[i].second, numbered_id(numbering.type_id[t] + "-", static_cast<int>(i) + 1, 4, 0));
  }
}

TEST(NumberPanels, ids_are_stable_across_runs) {
  const Panelization p = staircase();
  const PanelNumbering first = number_panels(p, build_topology(p.surface));
  const PanelNumbering second = number_panels(staircase(), build_topology(staircase().surface));
  EXPECT_EQ(first.panel_id, second.panel_id);
  EXPECT_EQ(first.sequence, second.sequence);
  EXPECT_EQ(first.zone, second.zone);
}

TEST(BuildPackage, types_and_panels_follow_the_numbering) {
  const Panelization p = staircase();
  const Package package = build_package(p, {});
  ASSERT_EQ(package.types.size(), 3u);
  EXPECT_EQ(package.types[0].id, "T01");
  EXPECT_EQ(package.types[0].count, 14);
  EXPECT_EQ(package.types[1].count, 10);
  EXPECT_EQ(package.types[2].count, 6);
  for (size_t t = 1; t < package.types.size(); ++t) {
    const PanelType& a = package.types[t - 1];
    const PanelType& b = package.types[t];
    EXPECT_TRUE(a.count > b.count || (a.count == b.count && a.area >= b.area));
  }
  for (const Panel& panel : package.panels) {
    const PanelType& type = package.types[panel.type];
    EXPECT_EQ(panel.id.substr(0, 3), type.id);
    EXPECT_EQ(package.panelization.type_of_face[panel.face], panel.type);
    EXPECT_NEAR(canonical_area(package.panelization.types[panel.type]), panel.area, 1e-15);
    // The panel is its type moved rigidly: corner k = R · drawing corner + T.
    const Eigen::Matrix3d drawing = canonical_corners(type.shape);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d placed =
          panel.rotation * drawing.row(panel.drawing_corner[k]).transpose() + panel.translation;
      EXPECT_LT((placed - panel.corners.row(k).transpose()).norm(), 1e-12);
    }
  }
  // Type panel lists are in sequence order.
  for (const PanelType& type : package.types)
    for (size_t i = 1; i < type.panels.size(); ++i)
      EXPECT_LT(package.panels[type.panels[i - 1]].sequence, package.panels[type.panels[i]].sequence);
}

}  // namespace
}  // namespace tessella
