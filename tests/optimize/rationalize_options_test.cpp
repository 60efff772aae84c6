#include "optimize/rationalize_options.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/support/invalid_input.h"

namespace tessella {
namespace {

constexpr int kFaces = 100;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The message check_rationalize_options throws for `options`, or "" when it accepts them.
std::string rejection(const RationalizeOptions& options, int faces = kFaces) {
  return testing::invalid_input_message([&] { check_rationalize_options(options, faces); });
}

TEST(RationalizeOptions, the_defaults_are_what_users_get_and_pass_the_check) {
  const RationalizeOptions defaults;
  EXPECT_EQ(rejection(defaults), "");
  EXPECT_EQ(defaults.max_iterations, 10000);  // the CLI's, Python's and the stubs' cap
  EXPECT_EQ(defaults.stall_iterations, 6);
  EXPECT_EQ(defaults.types, RationalizeLimits::min_types);
}

TEST(RationalizeOptions, counts_outside_one_to_the_face_count_are_rejected_naming_the_field) {
  EXPECT_EQ(rejection({.types = 0}), "RationalizeOptions::types 0 must be between 1 and the face count 100");
  EXPECT_EQ(rejection({.types = kFaces + 1, .max_types = kFaces}),
            "RationalizeOptions::types 101 must be between 1 and the face count 100");
  EXPECT_EQ(rejection({.max_types = kFaces + 1}),
            "RationalizeOptions::max_types 101 must be between 1 and the face count 100");
  EXPECT_EQ(rejection({.types = 8, .max_types = 4}), "RationalizeOptions::max_types 4 is below types 8");
  // A fixed count ignores the cap, so only incremental runs need max_types ≥ types.
  EXPECT_EQ(rejection({.mode = RationalizeMode::fixed, .types = 8, .max_types = 4}), "");
  EXPECT_EQ(rejection({.max_types = kFaces}), "");
}

TEST(RationalizeOptions, every_bound_of_the_limits_is_checked_and_nan_fails_each) {
  using L = RationalizeLimits;
  EXPECT_NE(rejection({.tolerance = {0.0, true}}), "");
  EXPECT_NE(rejection({.tolerance = {kNaN, true}}), "");
  EXPECT_EQ(rejection({.fairness = L::max_fairness}), "");
  EXPECT_EQ(rejection({.fairness = std::nextafter(L::max_fairness, 2.0)}), "RationalizeOptions::fairness must be between 0 and 1");
  EXPECT_NE(rejection({.fairness = std::nextafter(L::min_fairness, -1.0)}), "");
  EXPECT_NE(rejection({.fairness = kNaN}), "");
  EXPECT_EQ(rejection({.custom_share = L::min_custom_share}), "");
  EXPECT_EQ(rejection({.custom_share = L::max_custom_share}), "RationalizeOptions::custom_share must be in [0, 1)");
  EXPECT_NE(rejection({.alpha = -1e-9}), "");
  EXPECT_NE(rejection({.beta = std::numeric_limits<double>::infinity()}), "");
  EXPECT_EQ(rejection({.alpha = L::min_weight, .beta = L::min_weight}), "");
  EXPECT_NE(rejection({.merge_budget = kNaN}), "");
  EXPECT_EQ(rejection({.merge_budget = L::min_merge_budget}), "");
  EXPECT_NE(rejection({.surface_tolerance = {-1.0, false}}), "");
  EXPECT_EQ(rejection({.surface_tolerance = {L::min_surface_tolerance, false}}), "");
  EXPECT_EQ(rejection({.crease_angle_deg = L::min_crease_angle_deg}), "the crease angle must be positive");
}

}  // namespace
}  // namespace tessella
