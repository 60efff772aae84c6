#include "package/compare_folder_files.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(CompareFolderFiles, names_the_file_the_row_and_the_field_of_each_difference) {
  const fs::path dir = testing::fresh_temp_dir("compare_folder_files");
  fs::create_directories(dir / "s");
  fs::create_directories(dir / "r");
  write_text(dir / "r" / "t.csv", "id,x_m,status\nA,1.5,pass\nB,2,pass\nC,3,fail\n");
  write_text(dir / "r" / "a.json", R"({"tol": {"abs": 0.003}, "pass": true, "worst": [1, 2]})");
  write_text(dir / "r" / "b.bin", "abcdef");
  write_text(dir / "r" / "m.csv", "id\n");
  // Equal up to 1e-9 relative: agrees. A changed field, a duplicated row, a missing row.
  write_text(dir / "s" / "t.csv", "id,x_m,status\nA,1.5000000000001,pass\nA,1.5,pass\nC,3,pass\n");
  write_text(dir / "s" / "a.json", R"({"tol": {"abs": 0.03}, "pass": true, "worst": [1], "extra": 0})");
  write_text(dir / "s" / "b.bin", "abcXef");
  const std::vector<std::string> d = compare_folder_files(dir / "s", dir / "r", {"t.csv", "a.json", "b.bin", "m.csv"});
  const std::vector<std::string> expected = {
      "t.csv line 3 (A): the row appears twice (first at line 2)",
      "t.csv line 4 (C) status: stored pass, recomputed fail",
      "t.csv row B: missing (the recomputed file has it at line 3)",
      "a.json tol.abs: stored 0.03, recomputed 0.003",
      "a.json worst: 1 entries, recomputed 2",
      "a.json extra: a key the recomputed file does not have",
      "b.bin: differs from the recomputed file (stored 6 bytes, recomputed 6; first difference at byte 3)",
      "m.csv: missing",
  };
  ASSERT_EQ(d.size(), expected.size()) << (d.empty() ? "" : d.back());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(d[i], expected[i]);
}

}  // namespace
}  // namespace tessella
