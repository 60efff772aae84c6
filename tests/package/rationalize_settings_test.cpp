#include "package/rationalize_settings.h"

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
