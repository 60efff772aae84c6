// `tessella fair` (issue 8): its four files are one set, written together (no temporaries left,
// a rerun replaces all four), and a bad pin file is refused before any work with one line naming
// the pin file, leaving the previous set untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;

const char* const kOutputs[] = {"out.obj", "out-errors.csv", "out-errors-before.ply", "out-errors-after.ply"};

TEST(FairOutputs, the_four_files_are_written_as_one_set_and_a_rerun_replaces_them_all) {
  const fs::path dir = testing::fresh_temp_dir("fair_outputs_set");
  write_file(dir / "sheet.obj", wavy_sheet_obj(6));
  write_file(dir / "pins.txt", "# two corners\n0, 5\n30 35\n");
  const std::string command = "fair " + testing::quoted(dir / "sheet.obj") + " --pin " +
                              testing::quoted(dir / "pins.txt") + " --iterations 5 --quiet -o " +
                              testing::quoted(dir / "out.obj");
  const testing::CommandResult first = testing::run_tessella(command);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2 + 4);  // the inputs and the four outputs: no temporaries, no backups
  for (const char* name : kOutputs) EXPECT_GT(fs::file_size(dir / name), 0u) << name;

  const testing::CommandResult rerun = testing::run_tessella(command);  // its own files: replaced
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  // Files that are not fair's (issue 31) are replaced only with --force; -o names the mesh itself.
  for (const char* name : kOutputs) write_file(dir / name, "stale");
  EXPECT_EQ(testing::run_tessella(command).exit_code, 2);
  EXPECT_EQ(testing::read_file(dir / "out-errors.csv"), "stale");
  const testing::CommandResult second = testing::run_tessella(command + " --force");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  for (const char* name : kOutputs) EXPECT_NE(testing::read_file(dir / name), "stale") << name;
}

TEST(FairOutputs, a_bad_pin_file_is_refused_before_any_work_and_changes_nothing) {
  const fs::path dir = testing::fresh_temp_dir("fair_outputs_bad_pins");
  write_file(dir / "sheet.obj", wavy_sheet_obj(6));  // 36 vertices
  for (const char* name : kOutputs) write_file(dir / name, "previous");
  const std::pair<std::string, std::string> cases[] = {
      {"0 36\n", "line 1: vertex 36 is out of range (the input has 36 vertices)"},
      {"0\nten\n", "line 2: 'ten' is not a vertex index (0-based integer)"},
      {std::string("\xFF\xFE" "1\0", 4), "is UTF-16 text; save it as UTF-8"}};
  for (const auto& [content, problem] : cases) {
    write_file(dir / "pins.txt", content);
    const FolderSnapshot before = snapshot_folder(dir);
    const testing::CommandResult r =
        testing::run_tessella("fair " + testing::quoted(dir / "sheet.obj") + " --pin " +
                              testing::quoted(dir / "pins.txt") + " --force -o " + testing::quoted(dir / "out.obj"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "tessella: error: " + (dir / "pins.txt").string() + ": " + problem + "\n");
    EXPECT_EQ(snapshot_difference(before, snapshot_folder(dir)), "");
  }
}

}  // namespace
}  // namespace tessella
