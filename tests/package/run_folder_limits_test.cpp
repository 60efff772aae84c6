// read_run_folder on hostile text (issue 8): million-character cells and numbers are quoted short
// in the one-line message, UTF-16 files get a message that says so, a UTF-8 byte-order mark (as
// spreadsheets write) is accepted, and JSON integers beyond int are refused rather than wrapped.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/errors.h"
#include "package/run_folder.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/invalid_input.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::write_bytes;

fs::path written_run(const std::string& name) {
  RunFolder run;
  run.panelization = testing::flat_staircase({3, 2}, {1.0, 0.5});
  run.info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.input_sha256 = std::string(64, 'b');
  const fs::path dir = testing::fresh_temp_dir(name);
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  return dir;
}

// The message of read_run_folder's InvalidInput; fails the test when it does not throw one.
std::string rejection(const fs::path& dir) {
  const std::string message = testing::invalid_input_message([&] { read_run_folder(dir.string()); });
  if (message.empty()) ADD_FAILURE() << "accepted " << dir;
  return message;
}

void replace_first(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_bytes(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << file;
  text.replace(at, from.size(), to);
  write_bytes(file, text);
}

std::string utf16(const std::string& ascii, bool little_endian, bool mark) {
  std::string out = mark ? (little_endian ? "\xFF\xFE" : "\xFE\xFF") : "";
  for (const char c : ascii) {
    if (!little_endian) out += '\0';
    out += c;
    if (little_endian) out += '\0';
  }
  return out;
}

constexpr std::size_t kHuge = 1'000'000;

TEST(RunFolderLimits, a_million_digit_cell_is_quoted_short) {
  const fs::path dir = written_run("RunFolderLimits.cell");
  // The first panel row's mesh_triangle column (a number) becomes a million digits.
  replace_first(dir / "panels.csv", ",0,", "," + std::string(kHuge, '7') + ",");
  const std::string message = rejection(dir);
  EXPECT_EQ(message.rfind((dir / "panels.csv").string() + ": line 2: column mesh_triangle is not an integer", 0), 0u)
      << message.substr(0, 300);
  EXPECT_NE(message.find("(1000000 characters)"), std::string::npos) << message.substr(0, 300);
  EXPECT_LT(message.size(), dir.string().size() + 160);
}

TEST(RunFolderLimits, a_million_character_type_id_is_quoted_short) {
  const fs::path dir = written_run("RunFolderLimits.type_id");
  replace_first(dir / "panels.csv", ",T01,", "," + std::string(kHuge, 'T') + ",");
  const std::string message = rejection(dir);
  EXPECT_NE(message.find("unknown type_id 'TTTT"), std::string::npos) << message.substr(0, 300);
  EXPECT_LT(message.size(), dir.string().size() + 160);
}

TEST(RunFolderLimits, a_million_digit_json_number_is_quoted_short) {
  const fs::path dir = written_run("RunFolderLimits.json_number");
  replace_first(dir / "rationalization.json", "\"diagonal\": ", "\"diagonal\": 1." + std::string(kHuge, '5') + "e");
  const std::string message = rejection(dir);
  EXPECT_EQ(message.rfind((dir / "rationalization.json").string() + ": not valid JSON: ", 0), 0u)
      << message.substr(0, 300);
  EXPECT_LT(message.size(), dir.string().size() + 250);
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(RunFolderLimits, utf16_files_are_named_as_utf16) {
  for (const char* file : {"panels.csv", "types.csv", "rationalization.json"}) {
    for (const bool little_endian : {true, false}) {
      for (const bool mark : {true, false}) {
        const fs::path dir = written_run("RunFolderLimits.utf16");
        write_bytes(dir / file, utf16(read_bytes(dir / file), little_endian, mark));
        EXPECT_EQ(rejection(dir), (dir / file).string() + ": is UTF-16 text; save it as UTF-8")
            << file << (little_endian ? " LE" : " BE") << (mark ? " with BOM" : "");
      }
    }
  }
}

TEST(RunFolderLimits, a_nul_byte_is_binary_data) {
  const fs::path dir = written_run("RunFolderLimits.nul");
  replace_first(dir / "types.csv", "T01,", std::string("T01\0,", 5));
  const std::string message = rejection(dir);
  EXPECT_EQ(message.rfind((dir / "types.csv").string() + ": contains a NUL byte at offset ", 0), 0u) << message;
}

TEST(RunFolderLimits, a_utf8_byte_order_mark_is_accepted) {
  const fs::path dir = written_run("RunFolderLimits.bom");
  const RunFolder plain = read_run_folder(dir.string());
  for (const char* file : {"panels.csv", "types.csv", "rationalization.json"})
    write_bytes(dir / file, "\xEF\xBB\xBF" + read_bytes(dir / file));
  const RunFolder marked = read_run_folder(dir.string());
  EXPECT_EQ(marked.panelization.type_of_face, plain.panelization.type_of_face);
  EXPECT_EQ(marked.panelization.panel_corners, plain.panelization.panel_corners);
  EXPECT_EQ(marked.info.input_sha256, plain.info.input_sha256);
}

TEST(RunFolderLimits, json_integers_beyond_int_are_refused_not_wrapped) {
  const fs::path dir = written_run("RunFolderLimits.wrap");
  const long faces = read_run_folder(dir.string()).panelization.surface.F.rows();
  // 2^32 + faces would read as `faces` after a cast to int.
  replace_first(dir / "rationalization.json", "\"faces\": " + std::to_string(faces),
                "\"faces\": " + std::to_string((1LL << 32) + faces));
  EXPECT_EQ(rejection(dir),
            (dir / "rationalization.json").string() + ": 'input.faces' is not an integer within ±2147483647");
}

}  // namespace
}  // namespace tessella
