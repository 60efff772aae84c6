// `tessella fair --surface-tolerance` (issue 19): the default keeps every vertex within 2 % of the
// diagonal and says so; a tolerance is read like rationalize's; a bad one is refused before any
// work with one line naming the option, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

nlohmann::json fair_json(const std::string& test, const std::string& options, int expected_exit = 0) {
  const fs::path dir = testing::fresh_temp_dir(test);
  const auto r = testing::run_tessella("fair " + testing::quoted(testing::source_dir() / "examples/obj/saddle.obj") +
                                       " " + options + " --json --quiet -o " + testing::quoted(dir / "out.obj"));
  EXPECT_EQ(r.exit_code, expected_exit) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(FairSurfaceTolerance, the_default_bounds_every_vertex_by_two_percent_of_the_diagonal) {
  const nlohmann::json j = fair_json("fair_tolerance_default", "");
  EXPECT_EQ(j["surface_tolerance"], "2%");
  EXPECT_TRUE(j["met_surface_tolerance"].get<bool>());
  EXPECT_NEAR(j["surface_tolerance_absolute"].get<double>(), 0.02 * j["diagonal"].get<double>(), 1e-12);
  EXPECT_LE(j["surface_dev"]["max_relative"].get<double>(), 0.02);
  EXPECT_LT(j["ratio"].get<double>(), 0.01);
}

TEST(FairSurfaceTolerance, an_absolute_tolerance_holds_and_none_frees_the_surface) {
  const nlohmann::json held = fair_json("fair_tolerance_100mm", "--surface-tolerance 100mm");
  EXPECT_TRUE(held["met_surface_tolerance"].get<bool>());
  EXPECT_NEAR(held["surface_tolerance_absolute"].get<double>(), 0.1, 1e-12);  // the patch is in metres
  EXPECT_LE(held["surface_dev"]["max"].get<double>(), 0.1);
  const nlohmann::json free = fair_json("fair_tolerance_none", "--surface-tolerance none");
  EXPECT_EQ(free["surface_tolerance_absolute"].get<double>(), 0.0);
  EXPECT_GT(free["surface_dev"]["max"].get<double>(), 0.1);  // this draw's free fairing goes farther
}

TEST(FairSurfaceTolerance, a_bad_tolerance_is_refused_before_any_work) {
  const fs::path dir = testing::fresh_temp_dir("fair_tolerance_bad");
  const auto r = testing::run_tessella("fair " + testing::quoted(testing::source_dir() / "examples/obj/saddle.obj") +
                                       " --surface-tolerance abc -o " + testing::quoted(dir / "out.obj"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--surface-tolerance"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.obj"));
}

}  // namespace
}  // namespace tessella
