// core/units: the tolerance forms every command takes (absolute with a unit, relative to the
// diagonal) and a refusal; only forms that issue 20's rework of the parser keeps.
#include "core/units.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace tessella {
namespace {

TEST(Units, millimetres_are_converted_to_the_model_unit) {
  const Tolerance in_metres = parse_tolerance("3mm", LengthUnit::m);
  EXPECT_FALSE(in_metres.is_relative);
  EXPECT_NEAR(in_metres.value, 0.003, 1e-15);
  const Tolerance in_mm = parse_tolerance("3mm", LengthUnit::mm);
  EXPECT_NEAR(in_mm.value, 3.0, 1e-12);
  EXPECT_NEAR(in_metres.absolute(100.0), 0.003, 1e-15);  // absolute: the diagonal does not enter
}

TEST(Units, centimetres_are_converted_to_the_model_unit) {
  const Tolerance t = parse_tolerance("2.5cm", LengthUnit::m);
  EXPECT_FALSE(t.is_relative);
  EXPECT_NEAR(t.value, 0.025, 1e-15);
  EXPECT_NEAR(parse_tolerance("2.5cm", LengthUnit::mm).value, 25.0, 1e-12);
}

TEST(Units, a_percentage_is_relative_to_the_diagonal) {
  const Tolerance t = parse_tolerance("0.05%", LengthUnit::m);
  EXPECT_TRUE(t.is_relative);
  EXPECT_NEAR(t.value, 0.0005, 1e-15);
  EXPECT_NEAR(t.absolute(20.0), 0.01, 1e-14);
  EXPECT_NEAR(t.relative(20.0), 0.0005, 1e-15);
}

TEST(Units, refuses_text_that_is_no_tolerance) {
  EXPECT_THROW(parse_tolerance("abc", LengthUnit::m), InvalidInput);
}

// Issue 31: every message names the option and the form it accepts; a length too large for a
// double in millimetres is refused, never carried on as inf.
TEST(Units, messages_name_the_option_and_the_accepted_form) {
  const auto message = [](auto&& parse) {
    try {
      parse();
    } catch (const InvalidInput& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message([] { parse_length_option("--joint", "3MM", false); }),
            "--joint '3MM': unknown length unit 'MM' (expected m, mm, cm, in or ft), e.g. 3mm");
  EXPECT_EQ(message([] { parse_tolerance_option("--tolerance", "3mm3", LengthUnit::m); }),
            "--tolerance '3mm3': unknown length unit 'mm3' (expected m, mm, cm, in or ft), e.g. 3mm");
  EXPECT_EQ(message([] { parse_length_option("--kerf", "1e308m", false); }),
            "--kerf '1e308m' is too large to be a length");
  EXPECT_EQ(message([] { parse_tolerance_option("--tolerance", "1e308m", LengthUnit::mm); }),
            "--tolerance '1e308m' is too large to be a length");
  EXPECT_EQ(message([] { parse_length_option("--joint", "nan", false); }), "--joint 'nan' is not a number with a unit");
}

}  // namespace
}  // namespace tessella
