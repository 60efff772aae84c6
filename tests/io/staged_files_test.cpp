// StagedFiles: a set of files (tessella fair's four outputs) replaced together or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "tests/support/folder_listing.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::write_bytes;

using testing::names_in;

const std::vector<std::string> kSet = {"a.obj", "a-errors.csv", "a-before.ply"};

TEST(StagedFiles, commit_replaces_the_whole_set_and_leaves_no_temporaries) {
  const fs::path dir = testing::fresh_temp_dir("StagedFiles.commit");
  write_bytes(dir / "a.obj", "old obj");  // one of the set exists, the others are new
  {
    StagedFiles staged;
    for (const std::string& name : kSet) {
      const fs::path path = staged.stage(dir / name);
      EXPECT_EQ(path.parent_path(), dir);
      EXPECT_EQ(path.extension(), fs::path(name).extension()) << path;  // writers go by extension
      write_bytes(path, "new " + name);
    }
    EXPECT_EQ(read_bytes(dir / "a.obj"), "old obj");  // nothing visible before commit
    EXPECT_FALSE(fs::exists(dir / "a-errors.csv"));
    staged.commit();
  }
  for (const std::string& name : kSet) EXPECT_EQ(read_bytes(dir / name), "new " + name);
  std::vector<std::string> expected = kSet;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names_in(dir), expected);
}

TEST(StagedFiles, without_commit_nothing_changes) {
  const fs::path dir = testing::fresh_temp_dir("StagedFiles.abandon");
  for (const std::string& name : kSet) write_bytes(dir / name, "old " + name);
  {
    StagedFiles staged;
    write_bytes(staged.stage(dir / kSet[0]), "new");
    write_bytes(staged.stage(dir / kSet[1]), "new");
    // the writer of the third file fails: the set is abandoned
  }
  for (const std::string& name : kSet) EXPECT_EQ(read_bytes(dir / name), "old " + name);
  EXPECT_EQ(names_in(dir).size(), kSet.size());
}

TEST(StagedFiles, a_failed_rename_puts_back_the_files_already_replaced) {
  const fs::path dir = testing::fresh_temp_dir("StagedFiles.rollback");
  write_bytes(dir / kSet[0], "old " + kSet[0]);
  write_bytes(dir / kSet[1], "old " + kSet[1]);
  StagedFiles staged;
  for (const std::string& name : kSet) write_bytes(staged.stage(dir / name), "new " + name);
  // Something takes the last name as a non-empty folder after staging: its rename must fail.
  fs::create_directories(dir / kSet[2] / "inside");
  EXPECT_THROW(staged.commit(), IoError);
  EXPECT_EQ(read_bytes(dir / kSet[0]), "old " + kSet[0]);
  EXPECT_EQ(read_bytes(dir / kSet[1]), "old " + kSet[1]);
  EXPECT_TRUE(fs::is_directory(dir / kSet[2] / "inside"));
}

TEST(StagedFiles, staging_refuses_a_folder_and_a_missing_parent) {
  const fs::path dir = testing::fresh_temp_dir("StagedFiles.refuses");
  fs::create_directory(dir / "taken.csv");
  StagedFiles staged;
  EXPECT_THROW(staged.stage(dir / "taken.csv"), IoError);
  EXPECT_THROW(staged.stage(dir / "absent" / "a.csv"), IoError);
}

}  // namespace
}  // namespace tessella
