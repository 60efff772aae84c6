// read_pin_file (tessella fair --pin FILE): indices in file order with commas, blanks and comments;
// every bad file is refused with a one-line message naming the file and line.
#include "package/read_pin_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"
#include "tests/support/invalid_input.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::write_bytes;

std::string rejection(const fs::path& path, int vertex_count) {
  const std::string message = testing::invalid_input_message([&] { read_pin_file(path.string(), vertex_count); });
  if (message.empty()) ADD_FAILURE() << "accepted " << path;
  return message;
}

TEST(ReadPinFile, reads_indices_separated_by_blanks_and_commas_with_comments) {
  const fs::path path = testing::fresh_temp_dir("ReadPinFile.reads") / "pins.txt";
  write_bytes(path, "\xEF\xBB\xBF# corners of the roof\n0, 4,8\r\n\n  +2\t3 # the ridge\n3\n7,");
  EXPECT_EQ(read_pin_file(path.string(), 9), (std::vector<int>{0, 4, 8, 2, 3, 3, 7}));
  write_bytes(path, "");
  EXPECT_TRUE(read_pin_file(path.string(), 9).empty());
}

TEST(ReadPinFile, refuses_bad_tokens_out_of_range_indices_and_utf16) {
  const fs::path dir = testing::fresh_temp_dir("ReadPinFile.refuses");
  const fs::path path = dir / "pins.txt";
  write_bytes(path, "0 1\n2 -1\n");
  EXPECT_EQ(rejection(path, 9), path.string() + ": line 2: '-1' is not a vertex index (0-based integer)");
  write_bytes(path, "1.5\n");
  EXPECT_EQ(rejection(path, 9), path.string() + ": line 1: '1.5' is not a vertex index (0-based integer)");
  write_bytes(path, "0\n9\n");
  EXPECT_EQ(rejection(path, 9), path.string() + ": line 2: vertex 9 is out of range (the input has 9 vertices)");
  write_bytes(path, "4 " + std::string(1'000'000, '9') + "\n");
  const std::string huge = rejection(path, 9);
  EXPECT_NE(huge.find("line 1: vertex '999"), std::string::npos) << huge.substr(0, 200);
  EXPECT_NE(huge.find("is out of range"), std::string::npos) << huge.substr(0, 200);
  EXPECT_LT(huge.size(), path.string().size() + 160);
  write_bytes(path, std::string("\xFF\xFE" "0\0 \0" "1\0", 8));
  EXPECT_EQ(rejection(path, 9), path.string() + ": is UTF-16 text; save it as UTF-8");
  EXPECT_THROW(read_pin_file((dir / "absent.txt").string(), 9), IoError);
  EXPECT_THROW(read_pin_file(dir.string(), 9), IoError);
}

}  // namespace
}  // namespace tessella
