// Cases of the second hostile-input probe (issue 20) that are fixed: no command writes over its
// input, NaN in a numeric option is refused, an absurd thread count is capped.
#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::run_tessella;

std::filesystem::path saddle(const std::filesystem::path& dir) {
  const auto file = dir / "saddle.obj";
  EXPECT_EQ(run_tessella("example saddle -o '" + file.string() + "'").exit_code, 0);
  return file;
}

TEST(RobustnessII, fair_refuses_to_write_over_its_own_input_and_leaves_it_as_it_was) {
  const auto dir = fresh_temp_dir("robustness_fair_self");
  const auto input = saddle(dir);
  const std::string before = testing::read_file(input);
  const auto r = run_tessella("fair '" + input.string() + "' -o '" + input.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_file(input), before);
  // …also when it is named another way.
  const auto again = run_tessella("fair '" + (dir / "." / "saddle.obj").string() + "' -o '" + input.string() + "'");
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_EQ(testing::read_file(input), before);
}

TEST(RobustnessII, nan_in_a_numeric_option_is_refused_before_any_work) {
  const auto dir = fresh_temp_dir("robustness_nan");
  const auto input = saddle(dir);
  for (const char* option : {"--alpha nan", "--beta nan", "--fairness nan", "--custom-share nan"}) {
    const auto r = run_tessella("rationalize '" + input.string() + "' " + option + " -o '" + (dir / "run").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "run")) << option;
  }
}

TEST(RobustnessII, an_absurd_thread_count_is_capped_at_the_cores_and_the_run_finishes) {
  const auto dir = fresh_temp_dir("robustness_threads");
  const auto input = saddle(dir);
  const auto r = run_tessella("rationalize '" + input.string() + "' --threads 2147483647 --quiet -o '" +
                              (dir / "run").string() + "'");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "panels.csv"));
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

TEST(RobustnessII, run_with_an_empty_input_path_refuses_instead_of_running_the_example) {
  const auto dir = testing::fresh_temp_dir("robustness_empty_input");
  const auto r = testing::run_tessella("run '' --quiet -o '" + (dir / "pkg").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("INPUT path is empty"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "pkg"));
}

TEST(RobustnessII, a_control_character_in_title_block_text_is_refused_before_any_work) {
  const auto dir = testing::fresh_temp_dir("robustness_project_newline");
  const auto input = dir / "hypar.obj";
  ASSERT_EQ(testing::run_tessella("example hypar -o '" + input.string() + "'").exit_code, 0);
  const auto r = testing::run_tessella("run '" + input.string() + "' --project \"$(printf 'Roof\\nX')\" --quiet -o '" +
                                       (dir / "pkg").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--project"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "pkg"));
}

}  // namespace
}  // namespace tessella
