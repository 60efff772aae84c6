#include "package/rationalize_settings.h"

#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace tessella {
namespace {

TEST(RationalizeSettings, surface_tolerances_parse_as_a_sweep_with_none_as_no_bound) {
  const std::vector<Tolerance> sweep = parse_surface_tolerances("20mm,0.1%,none", LengthUnit::m);
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_DOUBLE_EQ(sweep[0].value, 0.02);
  EXPECT_FALSE(sweep[0].is_relative);
  EXPECT_DOUBLE_EQ(sweep[1].value, 0.001);
  EXPECT_TRUE(sweep[1].is_relative);
  EXPECT_EQ(sweep[2].value, 0.0);
  EXPECT_DOUBLE_EQ(parse_surface_tolerance("50mm", LengthUnit::mm).value, 50.0);  // model units
  EXPECT_EQ(parse_surface_tolerance("none", LengthUnit::m).value, 0.0);
  try {
    parse_surface_tolerances("20mm,wide", LengthUnit::m);
    FAIL() << "accepted 'wide'";
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("--surface-tolerance", 0), 0u) << message;
    EXPECT_NE(message.find("(or give none)"), std::string::npos) << message;
  }
}

TEST(RationalizeSettings, options_carry_every_setting_and_cap_the_class_count_at_the_faces) {
  RationalizeSettings s;
  s.crease_angle = 45.0;
  s.no_mirror = true;
  s.weights = "cotangent";
  const RationalizeOptions small = rationalize_options(s, {0.003, false}, 40, "roof.obj");
  EXPECT_EQ(small.crease_angle_deg, 45.0);
  EXPECT_FALSE(small.allow_mirror);
  EXPECT_EQ(small.gradient_weights, GradientWeights::cotangent);
  EXPECT_EQ(small.max_types, 40);  // the default 64 caps nothing on 40 faces
  EXPECT_EQ(rationalize_options(s, {0.003, false}, 1000, "roof.obj").max_types, 250);  // a quarter
  s.types = 41;
  EXPECT_THROW(rationalize_options(s, {0.003, false}, 40, "roof.obj"), InvalidInput);
}

TEST(RationalizeSettings, the_options_json_records_the_crease_angle_in_its_fixed_key_order) {
  RationalizeSettings s;
  s.crease_angle = 12.5;
  const nlohmann::ordered_json json =
      nlohmann::ordered_json::parse(rationalize_options_json(s, "mm"));
  EXPECT_EQ(json["crease_angle_deg"], 12.5);
  EXPECT_EQ(json["units"], "mm");
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  const auto at = [&](const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) - keys.begin();
  };
  EXPECT_EQ(at("crease_angle_deg"), at("surface_tolerance") + 1);  // rationalization.json's order
  EXPECT_EQ(keys.back(), "units");
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

// One range per setting (package/setting_ranges.h): the defaults lie inside, and a value just past
// a bound, NaN or an unknown name is refused naming the CLI flag — the words Python users get too.
TEST(RationalizeSettings, every_setting_is_checked_against_its_range_naming_the_flag) {
  EXPECT_NO_THROW(check_rationalize_settings(RationalizeSettings{}));
  const auto refused = [](auto edit, const std::string& message) {
    RationalizeSettings s;
    edit(s);
    try {
      check_rationalize_settings(s);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(std::string(error.what()).rfind(message, 0), 0u) << error.what();
    }
  };
  refused([](auto& s) { s.fairness = 1.5; }, "--fairness 1.5 must be at least 0 and at most 1");
  refused([](auto& s) { s.custom_share = 1.0; }, "--custom-share 1 must be at least 0 and below 1");
  refused([](auto& s) { s.alpha = std::nan(""); }, "--alpha nan must be at least 0");
  refused([](auto& s) { s.beta = -0.001; }, "--beta -0.001 must be at least 0");
  refused([](auto& s) { s.merge_budget = INFINITY; }, "--merge-budget inf must be at least 0");
  refused([](auto& s) { s.crease_angle = 0.5; }, "--crease-angle 0.5 must be at least 1 and at most 180");
  refused([](auto& s) { s.stall_iterations = 100001; }, "--stall-iterations 100001 must be between 1 and 100000");
  refused([](auto& s) { s.max_iterations = 0; }, "--max-iterations 0 must be at least 1");
  refused([](auto& s) { s.types = 0; }, "--types 0 must be at least 1");
  refused([](auto& s) { s.max_types = -3; }, "--max-types -3 must be at least 1");
  refused([](auto& s) { s.remesh_direction = 400.0; }, "--remesh-direction 400 must be at least -360 and at most 360");
  refused([](auto& s) { s.mode = "greedy"; }, "--mode 'greedy' must be incremental or fixed");
  refused([](auto& s) { s.weights = "random"; }, "--weights 'random' must be uniform or cotangent");
}

// The settings' defaults are the library's, but for ε and the surface tolerance (a contractor's).
TEST(RationalizeSettings, defaults_are_the_library_s) {
  const RationalizeSettings s;
  const RationalizeOptions o;
  EXPECT_EQ(s.max_iterations, o.max_iterations);
  EXPECT_EQ(s.max_iterations, 10000);
  EXPECT_EQ(s.stall_iterations, o.stall_iterations);
  EXPECT_EQ(s.types, o.types);
  EXPECT_EQ(s.fairness, o.fairness);
  EXPECT_EQ(s.alpha, o.alpha);
  EXPECT_EQ(s.beta, o.beta);
  EXPECT_EQ(s.merge_budget, o.merge_budget);
  EXPECT_EQ(s.custom_share, o.custom_share);
  EXPECT_EQ(s.crease_angle, o.crease_angle_deg);
  EXPECT_EQ(s.tolerance, "3mm");
  EXPECT_EQ(s.surface_tolerance, "50mm");
}

}  // namespace
}  // namespace tessella
