// Safe writes (issue 8): `tessella fabricate` and `tessella run` are killed with SIGKILL while they
// write a large package (20 000 panels, ~70 MB; 7 200 under the sanitizers) over an existing one.
// The previous package must stay byte for byte as it was, and the next successful run must leave
// no temporary or staging file behind (.NAME.tmp-*, .NAME.old-*, .NAME.run-*, *.tmp) for later runs to trip on.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/spawn_tessella.h"

#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

extern char** environ;

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;
using Clock = std::chrono::steady_clock;


struct Watched {
  bool started_writing = false;  ///< `writing(pid)` became true while the process ran
  bool killed = false;           ///< ended by our SIGKILL (not by itself)
  int exit_code = -1;            ///< when it ended by itself
  double seconds_writing = 0;    ///< from `writing` becoming true to the end
};

// Runs tessella; once `writing(pid)` holds, waits `delay` (a negative delay: until the end) and
// kills it with SIGKILL.
Watched run_and_kill(const std::vector<std::string>& arguments, const std::function<bool(pid_t)>& writing,
                     std::chrono::milliseconds delay) {
  Watched watched;
  const pid_t pid = testing::spawn_tessella(arguments);
  if (pid < 0) return watched;
  int status = 0;
  Clock::time_point began{};
  while (true) {
    if (::waitpid(pid, &status, WNOHANG) == pid) break;  // ended by itself
    if (!watched.started_writing && writing(pid)) {
      watched.started_writing = true;
      began = Clock::now();
    }
    if (watched.started_writing && delay.count() >= 0 && Clock::now() - began >= delay) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  watched.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  if (WIFEXITED(status)) watched.exit_code = WEXITSTATUS(status);
  if (watched.started_writing) watched.seconds_writing = std::chrono::duration<double>(Clock::now() - began).count();
  return watched;
}

std::set<std::string> entries(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// The sheet's side in vertices: 20 000 triangles; under the sanitizers, whose writes are several
// times slower, 7 200 give a write as long as the kills need (every kill point is a share of it).
#ifdef TESSELLA_SANITIZED_BUILD
constexpr int kSheetSide = 61;
#else
constexpr int kSheetSide = 101;
#endif

TEST(SafeWrites, a_package_killed_mid_write_leaves_the_previous_one_intact_and_the_next_run_cleans_up) {
  const fs::path dir = testing::fresh_temp_dir("safe_write");
  const fs::path input = dir / "sheet.obj", run = dir / "run", pkg = dir / "pkg";
  write_file(input, wavy_sheet_obj(kSheetSide));
  ASSERT_EQ(testing::run_tessella("cluster '" + input.string() + "' --types 8 --quiet -o '" + run.string() + "'")
                .exit_code,
            0);
  const auto package_staging = [&](pid_t pid) { return has_staging_entry(dir, pkg.filename().string(), pid); };

  // The first package, timed from the moment its staging folder appears.
  const std::vector<std::string> fabricate = {"fabricate", run.string(), "--quiet", "-o", pkg.string()};
  const Watched first = run_and_kill(fabricate, package_staging, std::chrono::milliseconds(-1));
  ASSERT_EQ(first.exit_code, 0);
  ASSERT_TRUE(first.started_writing);
  const FolderSnapshot previous = snapshot_folder(pkg);
  ASSERT_GT(previous.size(), 10u);
  const double write_seconds = first.seconds_writing;
  RecordProperty("package_write_seconds", std::to_string(write_seconds));

  // Another package (other joint width: every drawing differs) over it, killed at several points.
  std::vector<std::string> refabricate = fabricate;
  refabricate.insert(refabricate.begin() + 2, {"--joint", "10mm"});
  int killed_mid_write = 0;
  FolderSnapshot last_complete = previous;  // what a killed write must leave in place
  for (const double share : {0.0, 0.1, 0.3, 0.6}) {
    const auto delay = std::chrono::milliseconds(static_cast<long>(1000 * share * write_seconds));
    const Watched w = run_and_kill(refabricate, package_staging, delay);
    SCOPED_TRACE("fabricate killed " + std::to_string(delay.count()) + " ms into writing");
    ASSERT_TRUE(w.started_writing);
    if (!w.killed) {  // it finished first: its package is now the one to keep
      last_complete = snapshot_folder(pkg);
      continue;
    }
    const FolderSnapshot after_kill = snapshot_folder(pkg);
    if (snapshot_difference(last_complete, after_kill) != "") {
      // On a loaded machine the kill can land after the new package was swapped in, while the old
      // one is still being removed: then the folder must be the new package, whole — what a run
      // to the end writes there (outputs are deterministic).
      ASSERT_EQ(run_and_kill(refabricate, package_staging, std::chrono::milliseconds(-1)).exit_code, 0);
      EXPECT_EQ(snapshot_difference(snapshot_folder(pkg), after_kill), "") << "a killed write left a mixed package";
      last_complete = after_kill;
      continue;
    }
    ++killed_mid_write;
    EXPECT_FALSE(leftover_temporaries(dir).empty()) << "the kill left no staging folder: did it land mid-write?";
  }
  EXPECT_GE(killed_mid_write, 3);

  // `tessella run` killed while rationalize writes its run folder, then while the package is staged.
  const std::vector<std::string> whole_run = {"run",   input.string(), "--mode", "fixed", "--types", "8",
                                              "--max-iterations", "2",  "--tolerance", "5%", "--quiet",
                                              "-o",    pkg.string()};
  // The run folder staged inside run's scratch folder (.pkg.tmp-PID-TOKEN-run/.run.tmp-PID-TOKEN).
  const auto run_folder_staging = [&](pid_t pid) {
    std::error_code error;
    for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error))
      if (fs::is_directory(it->path()) && has_staging_entry(it->path(), "run", pid)) return true;
    return false;
  };
  const Watched during_rationalize = run_and_kill(whole_run, run_folder_staging, std::chrono::milliseconds(0));
  EXPECT_TRUE(during_rationalize.killed);
  EXPECT_EQ(snapshot_difference(last_complete, snapshot_folder(pkg)), "");
  const Watched during_package =
      run_and_kill(whole_run, package_staging, std::chrono::milliseconds(static_cast<long>(400 * write_seconds)));
  EXPECT_TRUE(during_package.killed);
  EXPECT_EQ(snapshot_difference(last_complete, snapshot_folder(pkg)), "");
  EXPECT_GE(leftover_temporaries(dir).size(), 2u);  // both dead runs' staging folders

  // The next run completes, replaces the package and removes every dead process's leftovers.
  const Watched next = run_and_kill(whole_run, package_staging, std::chrono::milliseconds(-1));
  EXPECT_TRUE(next.exit_code == 0 || next.exit_code == 1) << next.exit_code;  // 1: ε not met, still written
  EXPECT_NE(snapshot_difference(last_complete, snapshot_folder(pkg)), "");
  EXPECT_TRUE(fs::is_regular_file(pkg / "audit.json"));
  EXPECT_EQ(leftover_temporaries(dir), std::vector<std::string>{});
  EXPECT_EQ(entries(dir), (std::set<std::string>{"pkg", "run", "sheet.obj"}));
}

}  // namespace
}  // namespace tessella
