#include "fabricate/repeat_share.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "optimize/cluster_triangles.h"
#include "optimize/place_panels.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

// Faces listed type by type: `sizes[t]` faces of type t.
std::vector<int> faces_in_types(const std::vector<int>& sizes) {
  std::vector<int> type_of_face;
  for (size_t t = 0; t < sizes.size(); ++t)
    type_of_face.insert(type_of_face.end(), sizes[t], static_cast<int>(t));
  return type_of_face;
}

TEST(RepeatShare, ten_panels_in_types_of_four_three_two_and_one) {
  // Types of 4, 3 and 2 panels repeat; the type of 1 is a unique panel: 9 of 10 panels repeat.
  const RepeatShare r = repeat_share(faces_in_types({4, 3, 2, 1}), 4);
  EXPECT_EQ(r.types_repeated, 3);
  EXPECT_EQ(r.unique_panels, 1);
  EXPECT_DOUBLE_EQ(r.repeat_share, 0.9);
}

TEST(RepeatShare, the_order_of_the_faces_does_not_matter) {
  const RepeatShare r =
      repeat_share({3, 0, 1, 0, 2, 1, 0, 2, 0, 1}, 4);  // the example above, shuffled
  EXPECT_EQ(r.types_repeated, 3);
  EXPECT_EQ(r.unique_panels, 1);
  EXPECT_DOUBLE_EQ(r.repeat_share, 0.9);
}

TEST(RepeatShare, every_panel_unique_repeats_nothing) {
  const RepeatShare r = repeat_share(faces_in_types({1, 1, 1, 1, 1}), 5);
  EXPECT_EQ(r.types_repeated, 0);
  EXPECT_EQ(r.unique_panels, 5);
  EXPECT_EQ(r.repeat_share, 0.0);
}

TEST(RepeatShare, one_type_repeats_every_panel) {
  const RepeatShare r = repeat_share(faces_in_types({7}), 1);
  EXPECT_EQ(r.types_repeated, 1);
  EXPECT_EQ(r.unique_panels, 0);
  EXPECT_EQ(r.repeat_share, 1.0);
  // One panel of one type is unique, not repeated.
  const RepeatShare single = repeat_share({0}, 1);
  EXPECT_EQ(single.types_repeated, 0);
  EXPECT_EQ(single.unique_panels, 1);
  EXPECT_EQ(single.repeat_share, 0.0);
}

TEST(RepeatShare, a_type_without_panels_counts_as_neither_and_no_panels_give_zero) {
  const RepeatShare r = repeat_share({0, 0, 2}, 3);  // type 1 has no panel
  EXPECT_EQ(r.types_repeated, 1);
  EXPECT_EQ(r.unique_panels, 1);
  EXPECT_DOUBLE_EQ(r.repeat_share, 2.0 / 3.0);
  const RepeatShare none = repeat_share({}, 0);
  EXPECT_EQ(none.types_repeated, 0);
  EXPECT_EQ(none.unique_panels, 0);
  EXPECT_EQ(none.repeat_share, 0.0);
}

TEST(RepeatShare, type_indices_out_of_range_are_refused) {
  EXPECT_THROW(repeat_share({0, 1}, 1), InvalidInput);
  EXPECT_THROW(repeat_share({0, -1}, 2),
               InvalidInput);  // CongruenceClasses' custom mark is not a type
  EXPECT_THROW(repeat_share({}, -1), InvalidInput);
}

// Custom panels leave the classes as types of one panel each (place_panels): they are unique.
TEST(RepeatShare, custom_panels_of_the_placed_panelization_count_as_unique) {
  const Panelization grid = testing::flat_equilateral_grid(2, 2);  // 8 equilateral faces
  CongruenceClasses classes;
  classes.set_surface(grid.surface);
  classes.reset_to_one_class();
  std::vector<char> is_custom(8, 0);
  is_custom[1] = is_custom[6] = 1;
  classes.set_custom_faces(is_custom);
  const Panelization placed = place_panels(grid.surface, classes);
  ASSERT_EQ(placed.types.size(), 3u);  // the class and two custom types
  const RepeatShare r = repeat_share(placed.type_of_face, static_cast<int>(placed.types.size()));
  EXPECT_EQ(r.types_repeated, 1);
  EXPECT_EQ(r.unique_panels, 2);
  EXPECT_DOUBLE_EQ(r.repeat_share, 6.0 / 8.0);
}

// The package's audit carries the figures of its own types.
TEST(RepeatShare, a_built_package_s_audit_carries_the_figures_of_its_types) {
  // Strips of 3 and 5 quads (6 and 10 congruent right triangles), then two of the 16 faces custom.
  Panelization p = testing::flat_staircase({3, 5}, {1.0, 0.5});
  testing::make_custom_panel(p, 0);
  testing::make_custom_panel(p, 9);
  const Package package = build_package(p, {.tolerance = {.value = 0.01, .is_relative = false}});
  const RepeatShare& r = package.audit.repeat;
  EXPECT_EQ(r.types_repeated, 2);
  EXPECT_EQ(r.unique_panels, 2);
  EXPECT_DOUBLE_EQ(r.repeat_share, 14.0 / 16.0);
  int repeated = 0, unique = 0;
  for (const PanelType& type : package.types)
    repeated += type.count >= 2, unique += type.count == 1;
  EXPECT_EQ(repeated, r.types_repeated);
  EXPECT_EQ(unique, r.unique_panels);
}

}  // namespace
}  // namespace tessella
