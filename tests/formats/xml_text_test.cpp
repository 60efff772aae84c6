#include "formats/internal/xml_text.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/paths.h"

namespace tessella {
namespace {

using internal::xml_escape;
using testing::fresh_temp_dir;
using testing::quoted;
using testing::run_command;

TEST(XmlText, markup_characters_become_entities_and_control_characters_spaces) {
  EXPECT_EQ(xml_escape("a&b<c>\"d'e"), "a&amp;b&lt;c&gt;&quot;d&#39;e");
  EXPECT_EQ(xml_escape("line\nbreak\ttab\x01"), "line break tab ");
  EXPECT_EQ(xml_escape("Stra\xC3\x9F" "e 45\xC2\xB0"), "Stra\xC3\x9F" "e 45\xC2\xB0");  // UTF-8 unchanged
  EXPECT_EQ(xml_escape(""), "");
}

// Every byte a project name could hold, escaped into an attribute and an element: xmllint reads
// the document as well-formed XML and gives the printable text back.
TEST(XmlText, any_text_escaped_makes_well_formed_xml_that_reads_back) {
  std::string text;
  for (int c = 1; c < 128; ++c) text += static_cast<char>(c);
  const std::filesystem::path path = (fresh_temp_dir("xml_text_test") / "t.xml");
  {
    std::ofstream out(path, std::ios::binary);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<t a=\"" << xml_escape(text) << "\">" << xml_escape(text) << "</t>\n";
  }
  ASSERT_EQ(run_command("xmllint --noout " + quoted(path)).exit_code, 0);
  std::string read = run_command("xmllint --xpath 'string(/t)' " + quoted(path)).out;
  if (!read.empty() && read.back() == '\n') read.pop_back();  // xmllint ends its output with one
  std::string expected;
  for (char c : text) expected += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  EXPECT_EQ(read, expected);
}

}  // namespace
}  // namespace tessella
