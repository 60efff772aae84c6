#include "formats/internal/step_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "tests/support/paths.h"
#include "tests/support/step_reader.h"

namespace tessella {
namespace {

using internal::ifc_global_id;
using internal::step_real;
using internal::step_string;

constexpr char kIfcAlphabet[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";

TEST(StepFile, reals_read_back_exactly_and_always_have_a_decimal_point_and_an_upper_case_exponent) {
  EXPECT_EQ(step_real(1.0), "1.");
  EXPECT_EQ(step_real(-2.0), "-2.");
  EXPECT_EQ(step_real(0.0), "0.");
  EXPECT_EQ(step_real(-0.0), "0.");
  EXPECT_EQ(step_real(0.1), "0.1");
  EXPECT_EQ(step_real(1e-7), "1.E-07");
  EXPECT_EQ(step_real(1e22), "1.E+22");
  EXPECT_EQ(step_real(-2.5e-300), "-2.5E-300");
  EXPECT_THROW(step_real(std::numeric_limits<double>::quiet_NaN()), InvalidInput);
  EXPECT_THROW(step_real(std::numeric_limits<double>::infinity()), InvalidInput);
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 20000; ++i) {
    const double value = std::ldexp(mantissa(random), exponent(random));
    const std::string text = step_real(value);
    ASSERT_NE(text.find('.'), std::string::npos) << text;
    ASSERT_EQ(text.find('e'), std::string::npos) << text;
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), value) << text;  // shortest round trip: exact
  }
}

TEST(StepFile, strings_escape_quotes_backslashes_and_everything_outside_printable_ascii) {
  EXPECT_EQ(step_string("plain"), "'plain'");
  EXPECT_EQ(step_string("it's"), "'it''s'");
  EXPECT_EQ(step_string("a\\b"), "'a\\\\b'");
  EXPECT_EQ(step_string("D\xC3\xB4me"), "'D\\X2\\00F4\\X0\\me'");
  EXPECT_EQ(step_string("\xE2\x82\xAC\xC3\xA9"), "'\\X2\\20AC00E9\\X0\\'");  // one bracket per run
  EXPECT_EQ(step_string("\xF0\x9F\x98\x80"), "'\\X4\\0001F600\\X0\\'");
  EXPECT_EQ(step_string("tab\there"), "'tab\\X2\\0009\\X0\\here'");
  EXPECT_EQ(step_string("bad \xFF byte"), "'bad \\X2\\FFFD\\X0\\ byte'");
  EXPECT_EQ(step_string("\xC0\x80"), "'\\X2\\FFFD\\X0\\'");  // overlong NUL: one replacement
  // The strict reader decodes them back to the UTF-8 that went in.
  const std::string name = "Roof 'North' \\ D\xC3\xB4me \xE2\x82\xAC \xF0\x9F\x98\x80";
  const testing::StepFileContent content =
      testing::read_step_file("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=IFCLABEL(" +
                              step_string(name) + ");\nENDSEC;\nEND-ISO-10303-21;\n");
  ASSERT_TRUE(content.errors.empty()) << content.errors.front();
  EXPECT_EQ(content.entities.at(1).attributes.at(0).text, name);
}

// The 22 characters back to 128 bits: 2 in the first, 6 in each further one.
std::string global_id_hex(const std::string& id) {
  unsigned __int128 bits = 0;
  for (char c : id) bits = (bits << 6) | static_cast<unsigned>(std::string(kIfcAlphabet).find(c));
  std::string hex;
  for (int k = 31; k >= 0; --k)
    hex += "0123456789abcdef"[static_cast<unsigned>(bits >> (4 * k)) & 0xF];
  return hex;
}

TEST(StepFile, global_ids_are_the_first_128_bits_of_sha256_in_ifc_base64) {
  const std::string id = ifc_global_id("tessella\nIfcPlate\nT01-0001");
  // coreutils' sha256sum as the independent hash.
  const testing::CommandResult sha =
      testing::run_command("{ printf 'tessella\\nIfcPlate\\nT01-0001' | sha256sum; }");
  ASSERT_EQ(sha.exit_code, 0);
  EXPECT_EQ(global_id_hex(id), sha.out.substr(0, 32));
  std::set<std::string> ids;
  for (int i = 0; i < 50000; ++i) {
    const std::string g = ifc_global_id("P" + std::to_string(i));
    ASSERT_EQ(g.size(), 22u);
    ASSERT_NE(std::string("0123").find(g[0]), std::string::npos) << g;
    ASSERT_EQ(g.find_first_not_of(kIfcAlphabet), std::string::npos) << g;
    ids.insert(g);
  }
  EXPECT_EQ(ids.size(), 50000u);
  EXPECT_EQ(ifc_global_id("same"), ifc_global_id("same"));
}

TEST(StepFile, numbers_lines_in_order_and_refuses_a_wrong_attribute_count) {
  std::ostringstream out;
  internal::StepFile file(out);
  const internal::StepRef a = file.begin("IFCCARTESIANPOINT", 1).reals({0.0, 1.5, -2.0}).end();
  const internal::StepRef b = file.begin("IFCSIUNIT", 4)
                                  .derived()
                                  .enumeration("LENGTHUNIT")
                                  .unset()
                                  .enumeration("METRE")
                                  .end();
  file.begin("IFCX", 3)
      .ref(a)
      .begin_list()
      .ref(b)
      .ref(a)
      .end_list()
      .typed_boolean("IFCBOOLEAN", true)
      .end();
  EXPECT_THROW(file.begin("IFCDIRECTION", 1).end(), std::logic_error);  // no attribute given
  file.discard();
  EXPECT_THROW(file.begin("IFCY", 2).begin_list().ref({}), std::logic_error);  // $ inside a list
  file.discard();
  file.flush();
  EXPECT_EQ(out.str(),
            "#1=IFCCARTESIANPOINT((0.,1.5,-2.));\n#2=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);\n"
            "#3=IFCX(#1,(#2,#1),IFCBOOLEAN(.T.));\n");
}

}  // namespace
}  // namespace tessella
