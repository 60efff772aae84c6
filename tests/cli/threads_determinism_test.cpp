// Issue 7: the same outputs, byte for byte, with `--threads 1` and `--threads 2`. The parallel loops
// (cluster assignment, canonical fits, closest points) write per-face slots only and reduce in a
// fixed order; these tests run the real binary twice and compare the run folders' files.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::run_tessella;

// Runs `command INPUT ARGS --threads N -o DIR/tN` for N = 1 and 2 and compares the run files.
void expect_same_with_one_and_two_threads(const std::filesystem::path& dir, const std::string& command,
                                          const std::string& input, const std::string& arguments) {
  for (const char* threads : {"1", "2"}) {
    const auto r = run_tessella(command + " '" + input + "' " + arguments + " --quiet --threads " + threads + " -o '" +
                                (dir / (std::string("t") + threads)).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << command << " --threads " << threads << ": " << r.err;
  }
  for (const char* file : {"surface.obj", "panels.csv", "types.csv"}) {
    const std::string one = testing::read_file(dir / "t1" / file), two = testing::read_file(dir / "t2" / file);
    ASSERT_FALSE(one.empty()) << file << " missing or empty";
    EXPECT_TRUE(one == two) << file << " differs between --threads 1 and --threads 2 (" << one.size() << " vs "
                            << two.size() << " bytes)";
  }
}

std::string membrane_file(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "membrane.obj";
  const auto r = run_tessella("example membrane -o '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return file.string();
}

TEST(ThreadsDeterminism, rationalize_run_folder_is_byte_identical_with_one_and_two_threads) {
  const auto dir = fresh_temp_dir("threads_determinism_rationalize");
  // The membrane (1,280 triangles) meets 0.1 % in a few dozen iterations, adding classes on the way,
  // so assignment, refits, closest points and the solve all run many times under each setting.
  expect_same_with_one_and_two_threads(dir, "rationalize", membrane_file(dir), "--tolerance 0.1%");
}

TEST(ThreadsDeterminism, cluster_run_folder_is_byte_identical_with_one_and_two_threads) {
  const auto dir = fresh_temp_dir("threads_determinism_cluster");
  expect_same_with_one_and_two_threads(dir, "cluster", membrane_file(dir), "--types 12");
}

}  // namespace
}  // namespace tessella
