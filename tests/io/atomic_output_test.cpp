#include "io/atomic_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "tests/support/folder_listing.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::fresh_temp_dir;
using testing::read_bytes;
using testing::write_bytes;

using testing::names_in;

// pid_max is at most 2^22 on Linux: this process id never runs.
constexpr const char* kDeadPid = "99999999";

TEST(AtomicOutput, existing_file_is_untouched_when_the_writer_throws_midway) {
  const auto dir = fresh_temp_dir("AtomicOutput.throws");
  write_bytes(dir / "out.txt", "old content\n");
  EXPECT_THROW(write_file_atomically(dir / "out.txt",
                                     [](std::ostream& out) {
                                       out << std::string(1 << 20, 'x');  // past any buffer
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_bytes(dir / "out.txt"), "old content\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicOutput, complete_write_replaces_the_file_and_leaves_no_temporary) {
  const auto dir = fresh_temp_dir("AtomicOutput.replaces");
  write_bytes(dir / "out.txt", "old\n");
  // A loose file under a staging-like name proves nothing: it may be a user's, and is kept.
  const std::string loose = std::string(".out.txt.tmp-") + kDeadPid + "-3";
  write_bytes(dir / loose, "stale");
  write_file_atomically(dir / "out.txt", std::string("new\n"));
  EXPECT_EQ(read_bytes(dir / "out.txt"), "new\n");
  write_file_atomically(
      dir / "bin.dat", [](std::ostream& out) { out.write("\0\r\n", 3); }, true);
  EXPECT_EQ(read_bytes(dir / "bin.dat"), std::string("\0\r\n", 3));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{loose, "bin.dat", "out.txt"}));
}

TEST(AtomicOutput, missing_folder_and_folder_targets_are_io_errors) {
  const auto dir = fresh_temp_dir("AtomicOutput.errors");
  try {
    write_file_atomically(dir / "nope" / "out.txt", std::string("x"));
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "nope" / "out.txt").string() + ": ", 0), 0u);
  }
  fs::create_directory(dir / "sub");
  EXPECT_THROW(write_file_atomically(dir / "sub", std::string("x")), IoError);
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"sub"});
}

TEST(StagedFolder, replaces_an_existing_folder_whole_only_on_commit) {
  const auto dir = fresh_temp_dir("StagedFolder.commit");
  fs::create_directory(dir / "pkg");
  write_bytes(dir / "pkg" / "old.txt", "old");
  {
    StagedFolder staged(dir / "pkg");
    EXPECT_EQ(staged.staging().parent_path(), dir);
    write_file_atomically(staged.staging() / "new.txt", std::string("new"));
    EXPECT_EQ(names_in(dir / "pkg"), std::vector<std::string>{"old.txt"});  // not yet
    staged.commit();
  }
  EXPECT_EQ(names_in(dir / "pkg"), std::vector<std::string>{"new.txt"});
  EXPECT_EQ(read_bytes(dir / "pkg" / "new.txt"), "new");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"pkg"});  // no .tmp or .old left
}

TEST(StagedFolder, without_commit_removes_what_it_staged_and_keeps_the_old_folder) {
  const auto dir = fresh_temp_dir("StagedFolder.abandon");
  fs::create_directory(dir / "pkg");
  write_bytes(dir / "pkg" / "old.txt", "old");
  try {
    StagedFolder staged(dir / "pkg");
    write_file_atomically(staged.staging() / "half.txt", std::string("half"));
    throw std::runtime_error("the fabrication step failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"pkg"});
  EXPECT_EQ(names_in(dir / "pkg"), std::vector<std::string>{"old.txt"});
}

// Issue 31: only a staging folder tessella's records prove its own is removed: its name carries a
// dead process's id and a token, and it holds the marker naming it. A user's backups under
// look-alike names, a marker-less folder with anything in it and a live process's folder are left
// alone.
TEST(StagedFolder, creates_a_new_folder_and_removes_only_the_proven_staging_of_dead_processes) {
  const auto dir = fresh_temp_dir("StagedFolder.stale");
  const std::string token = "0123456789abcdef";
  const auto made = [&](const std::string& name, bool marked) {
    fs::create_directory(dir / name);
    write_bytes(dir / name / "x", "x");
    if (marked) write_bytes(dir / name / kStagingMarker, name + "\n");
  };
  made(std::string(".run.tmp-") + kDeadPid + "-" + token, true);          // removed
  made(std::string(".run.old-") + kDeadPid + "-" + token + "-set0", true);  // removed
  const std::vector<std::string> kept = {
      std::string(".other.tmp-") + kDeadPid + "-" + token,   // another target's
      std::string(".run.old-") + kDeadPid + "-" + token + "x",  // the marker names another folder
      ".run.old-2024",                                        // a user's backup: no token
      std::string(".run.old-31337"),
      ".run.tmp-1-" + token,                                  // pid 1 (init) is alive
      std::string(".run.tmp-") + kDeadPid + "-fedcba9876543210",  // no marker
  };
  made(kept[0], true);
  made(kept[1], false);
  write_bytes(dir / kept[1] / kStagingMarker, std::string(".run.old-") + kDeadPid + "-" + token + "\n");
  made(kept[2], true);
  made(kept[3], false);
  made(kept[4], true);
  made(kept[5], false);
  // A dead process killed between making its folder and writing the marker left it empty, or with
  // the marker half written: nothing of anyone's is in it, and it goes.
  fs::create_directory(dir / (std::string(".run.tmp-") + kDeadPid + "-" + token + "-run"));
  const std::string half_marked = std::string(".run.tmp-") + kDeadPid + "-" + token + "-0";
  fs::create_directory(dir / half_marked);
  write_bytes(dir / half_marked / kStagingMarker, ".run.tm");
  {
    StagedFolder staged(dir / "run");
    EXPECT_EQ(staged.staging().filename(), ".run.tmp-" + std::to_string(::getpid()) + "-" + staging_token());
    EXPECT_EQ(read_bytes(staged.staging() / kStagingMarker), staged.staging().filename().string() + "\n");
    write_file_atomically(staged.staging() / "surface.obj", std::string("v 0 0 0\n"));
    staged.commit();
  }
  std::vector<std::string> expected = kept;
  expected.push_back("run");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names_in(dir), expected);
  EXPECT_EQ(names_in(dir / "run"), std::vector<std::string>{"surface.obj"});  // the marker left at commit
}

TEST(StagedFolder, refuses_a_file_in_the_way_and_a_missing_parent) {
  const auto dir = fresh_temp_dir("StagedFolder.refuses");
  write_bytes(dir / "pkg", "a file");
  EXPECT_THROW(StagedFolder(dir / "pkg"), IoError);
  EXPECT_THROW(StagedFolder(dir / "missing" / "pkg"), IoError);
  EXPECT_EQ(read_bytes(dir / "pkg"), "a file");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"pkg"});
}

}  // namespace
}  // namespace tessella
