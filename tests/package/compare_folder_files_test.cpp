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

// Issue 31: a table whose first column repeats (cutting/plan.csv: one row per sheet and type) is
// matched on the leading columns that are its key, with its row count; deleting a type's later
// sheet rows is named.
TEST(CompareFolderFiles, rows_are_matched_on_their_full_key_and_counted) {
  const fs::path dir = testing::fresh_temp_dir("compare_folder_files_positional");
  fs::create_directories(dir / "s");
  fs::create_directories(dir / "r");
  // Quoted fields hold commas (RFC 4180), and "" is a quote.
  write_text(dir / "r" / "plan.csv",
             "type_id,sheet,parts,layout\nT01,1,40,\"a,b\"\nT01,2,12,\"c \"\"x\"\"\"\nT02,1,30,\"d,e\"\n");
  write_text(dir / "s" / "plan.csv", "type_id,sheet,parts,layout\nT01,1,40,\"a,b\"\nT02,1,30,\"d,f\"\n");
  const std::vector<std::string> d = compare_folder_files(dir / "s", dir / "r", {"plan.csv"});
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0], "plan.csv: 2 rows, recomputed 3");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[1], "plan.csv line 3 (T02/1) layout: stored d,f, recomputed d,e");
  EXPECT_EQ(d[2], "plan.csv row T01/2: missing (the recomputed file has it at line 3)");
}

// Issue 31: numbers compare to an absolute tolerance, so a 0.1 mm move of a node placed in a
// national grid (northing 5.4e6 m) is caught, while the last printed digit of the same value agrees.
TEST(CompareFolderFiles, a_tenth_of_a_millimetre_is_caught_on_a_national_grid_coordinate) {
  const fs::path dir = testing::fresh_temp_dir("compare_folder_files_absolute");
  fs::create_directories(dir / "s");
  fs::create_directories(dir / "r");
  write_text(dir / "r" / "nodes.csv", "node,y_m\n0,5400000.123456789\n1,5400001.5\n");
  write_text(dir / "s" / "nodes.csv", "node,y_m\n0,5400000.1234567896\n1,5400001.5001\n");
  const std::vector<std::string> d = compare_folder_files(dir / "s", dir / "r", {"nodes.csv"});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "nodes.csv line 3 (1) y_m: stored 5400001.5001, recomputed 5400001.5");
  write_text(dir / "r" / "a.json", R"({"northing_m": 5400001.5})");
  write_text(dir / "s" / "a.json", R"({"northing_m": 5400001.5001})");
  EXPECT_EQ(compare_folder_files(dir / "s", dir / "r", {"a.json"}).size(), 1u);
}

}  // namespace
}  // namespace tessella
