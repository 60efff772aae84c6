// The grid of a design sweep (issue 30, docs/design.md §9.1): the product of the swept axes in a
// fixed order, every value checked before any run, and the spec's JSON round trip.
#include "package/sweep_grid.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/support/invalid_input.h"

namespace tessella {
namespace {

SweepSpec spec_with(const std::function<void(SweepSpec&)>& edit) {
  SweepSpec spec;
  spec.input = "roof.obj";
  edit(spec);
  return spec;
}

// The message of the InvalidInput sweep_grid throws ("" when it does not throw).
std::string refusal(const std::function<void(SweepSpec&)>& edit) {
  return testing::invalid_input_message([&] { sweep_grid(spec_with(edit)); });
}

TEST(SweepGrid, is_the_product_of_the_axes_with_the_first_axis_slowest) {
  const SweepGrid grid = sweep_grid(spec_with([](SweepSpec& s) {
    s.tolerance = "2mm,3mm,4mm";
    s.surface_tolerance = "20mm,none";
  }));
  ASSERT_EQ(grid.axes.size(), 2u);
  EXPECT_EQ(grid.axes[0].flag, "--tolerance");
  EXPECT_EQ(grid.axes[1].flag, "--surface-tolerance");
  ASSERT_EQ(grid.variants.size(), 6u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"2mm", "20mm"}, {"2mm", "none"}, {"3mm", "20mm"}, {"3mm", "none"}, {"4mm", "20mm"}, {"4mm", "none"}};
  for (size_t i = 0; i < expected.size(); ++i) {
    const SweepVariant& v = grid.variants[i];
    EXPECT_EQ(v.index, static_cast<int>(i));
    EXPECT_EQ(v.name, "variant-0" + std::to_string(i + 1));
    EXPECT_EQ(v.values, (std::vector<std::string>{expected[i].first, expected[i].second}));
    EXPECT_EQ(v.settings.tolerance, expected[i].first);
    EXPECT_EQ(v.settings.surface_tolerance, expected[i].second);
  }
}

TEST(SweepGrid, unswept_axes_keep_the_base_settings_and_names_grow_digits_with_the_count) {
  const SweepGrid one = sweep_grid(spec_with([](SweepSpec& s) { s.base.max_iterations = 77; }));
  ASSERT_EQ(one.variants.size(), 1u);  // nothing swept: the base run alone
  EXPECT_EQ(one.variants[0].settings.tolerance, "3mm");
  EXPECT_EQ(one.variants[0].settings.max_iterations, 77);
  std::string many;
  for (int mm = 1; mm <= 120; ++mm) many += (mm > 1 ? "," : "") + std::to_string(mm) + "mm";
  const SweepGrid grid = sweep_grid(spec_with([&](SweepSpec& s) { s.tolerance = many; }));
  EXPECT_EQ(grid.variants.front().name, "variant-001");
  EXPECT_EQ(grid.variants.back().name, "variant-120");
}

TEST(SweepGrid, remesh_types_and_joint_axes_set_what_each_variant_runs_with) {
  const SweepGrid grid = sweep_grid(spec_with([](SweepSpec& s) {
    s.base.mode = "fixed";
    s.remesh = "architect,1.5m";
    s.types = "8,16";
    s.joint = "10mm";
  }));
  ASSERT_EQ(grid.variants.size(), 4u);
  EXPECT_EQ(grid.variants[0].settings.remesh, "");  // the architect's layout
  EXPECT_EQ(grid.variants[2].settings.remesh, "1.5m");
  EXPECT_EQ(grid.variants[1].settings.types, 16);
  EXPECT_EQ(grid.variants[3].joint, "10mm");
}

TEST(SweepGrid, bad_lists_are_refused_naming_the_flag_and_the_text) {
  EXPECT_NE(refusal([](SweepSpec& s) { s.tolerance = "3mm,,4mm"; }).find("--tolerance '3mm,,4mm': an empty value"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.tolerance = ","; }).find("--tolerance"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.tolerance = "3mm,3mm"; }).find("3mm is 3mm again"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.tolerance = "3mm,0.003m"; }).find("0.003m is 3mm again"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.tolerance = "3mm,4"; }).find("--tolerance"), std::string::npos);  // no unit
  EXPECT_NE(refusal([](SweepSpec& s) { s.surface_tolerance = "20mm,abc"; }).find("--surface-tolerance 'abc'"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.surface_tolerance = "none,none"; }).find("again"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.remesh = "architect,architect"; }).find("--remesh"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.types = "8,16"; }).find("needs --mode fixed"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) {
              s.base.mode = "fixed";
              s.types = "8,0";
            }).find("--types '0'"),
            std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.joint = "12mm,-1mm"; }).find("--joint"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.input = ""; }).find("give an input"), std::string::npos);
  EXPECT_NE(refusal([](SweepSpec& s) { s.base.custom_share = 2.0; }).find("--custom-share"), std::string::npos);
}

TEST(SweepGrid, a_grid_larger_than_the_cap_is_refused_before_any_variant_is_made) {
  SweepSpec spec = spec_with([](SweepSpec& s) {
    s.tolerance = "1mm,2mm,3mm,4mm";
    s.surface_tolerance = "10mm,20mm,30mm";
  });
  EXPECT_EQ(sweep_grid(spec, 12).variants.size(), 12u);
  EXPECT_THROW(sweep_grid(spec, 11), InvalidInput);
}

TEST(SweepSpecJson, round_trips_every_setting_and_axis) {
  SweepSpec spec = spec_with([](SweepSpec& s) {
    s.load.units = "mm";
    s.load.weld = "off";
    s.load.triangulate = true;
    s.base.mode = "fixed";
    s.base.types = 12;
    s.base.max_iterations = 321;
    s.base.no_mirror = true;
    s.base.custom_share = 0.05;
    s.base.crease_angle = 45.0;
    s.base.remesh_direction = 15.0;
    s.base.compare_layouts = false;
    s.tolerance = "2mm,3mm";
    s.types = "8,16";
    s.joint = "10mm,12mm";
  });
  const SweepSpec back = sweep_spec_from_json(sweep_spec_json(spec));
  EXPECT_EQ(sweep_spec_json(back), sweep_spec_json(spec));
  EXPECT_EQ(back.load.units, "mm");
  EXPECT_TRUE(back.load.triangulate);
  EXPECT_EQ(back.base.types, 12);
  EXPECT_TRUE(back.base.no_mirror);
  EXPECT_EQ(back.base.remesh_direction, 15.0);
  EXPECT_FALSE(back.base.compare_layouts);
  EXPECT_EQ(back.joint, "10mm,12mm");
  EXPECT_THROW(sweep_spec_from_json("{\"input\": \"x\"}"), InvalidInput);
  EXPECT_THROW(sweep_spec_from_json("not json"), InvalidInput);
}

}  // namespace
}  // namespace tessella
