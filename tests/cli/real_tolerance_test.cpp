// Real tolerances through the binary (issue 15): the surface tolerance beside ε, the physical joint
// checks of the audit, the surface-tolerance sweep.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "package/run_folder.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::run_tessella;

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::filesystem::path hypar(const std::filesystem::path& dir) {
  const auto file = dir / "hypar.obj";
  EXPECT_EQ(run_tessella("example hypar -o '" + file.string() + "'").exit_code, 0);
  return file;
}

TEST(RealTolerance, a_joint_narrower_than_the_overlaps_fails_the_audit_as_a_clash_and_audit_says_so) {
  const auto dir = fresh_temp_dir("real_tolerance_clash");
  const auto input = hypar(dir);
  const auto run = dir / "run";
  ASSERT_EQ(run_tessella("rationalize '" + input.string() + "' --quiet -o '" + run.string() + "'").exit_code, 0);
  // ε = 3 mm lets two panels overlap by up to 3 mm: a 1 mm joint cannot take that.
  const auto pkg = dir / "pkg";
  const auto fab = run_tessella("fabricate '" + run.string() + "' --joint 1mm -o '" + pkg.string() + "'");
  EXPECT_EQ(fab.exit_code, 1) << fab.err;
  const nlohmann::json audit = read_json(pkg / "audit.json");
  EXPECT_FALSE(audit["pass"].get<bool>());
  EXPECT_TRUE(audit["checks"]["joint_tolerance"].get<bool>());
  EXPECT_FALSE(audit["checks"]["joint_clash"].get<bool>());
  EXPECT_GT(audit["joint_width"]["clashes"].get<int>(), 0);
  EXPECT_LT(audit["joint_width"]["narrowest"].get<double>(), 0.0);
  const auto check = run_tessella("audit '" + pkg.string() + "'");
  EXPECT_EQ(check.exit_code, 1);
  EXPECT_NE(check.out.find("joint width        FAIL"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("joint tolerance    PASS"), std::string::npos) << check.out;
  // The same run with the default 12 mm joint passes every check.
  const auto good = run_tessella("fabricate '" + run.string() + "' --quiet -o '" + (dir / "good").string() + "'");
  EXPECT_EQ(good.exit_code, 0) << good.err;
}

TEST(RealTolerance, a_sweep_records_every_bound_and_keeps_the_first) {
  const auto dir = fresh_temp_dir("real_tolerance_sweep");
  const auto input = hypar(dir);
  const auto run = dir / "run";
  const auto r = run_tessella("rationalize '" + input.string() + "' --surface-tolerance 20mm,none -o '" + run.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: surface tolerance none"), std::string::npos) << r.err;
  const RunFolder folder = read_run_folder(run.string());
  ASSERT_EQ(folder.info.sweep.size(), 2u);
  EXPECT_TRUE(folder.info.sweep[0].kept);
  EXPECT_FALSE(folder.info.sweep[1].kept);
  EXPECT_DOUBLE_EQ(folder.info.sweep[0].surface_tolerance, 0.020);
  EXPECT_EQ(folder.info.sweep[1].surface_tolerance, 0.0);
  // The kept run is the one the folder holds: within 20 mm, at its class count.
  EXPECT_LE(folder.info.surface_dev_max, 0.020);
  EXPECT_EQ(folder.info.sweep[0].types, static_cast<int>(folder.panelization.types.size()));
  // Holding the surface costs classes: never fewer than the free run.
  EXPECT_GE(folder.info.sweep[0].types, folder.info.sweep[1].types);
  EXPECT_GT(folder.info.sweep[1].surface_dev_max, folder.info.sweep[0].surface_dev_max);
}

TEST(RealTolerance, no_run_ends_above_its_surface_tolerance_with_exit_0) {
  const auto dir = fresh_temp_dir("real_tolerance_bound");
  const auto input = hypar(dir);
  for (const char* bound : {"0.5mm", "5mm", "30mm"}) {
    const auto run = dir / (std::string("run-") + bound);
    const auto r = run_tessella("rationalize '" + input.string() + "' --surface-tolerance " + bound +
                                " --max-types 24 --max-iterations 400 --quiet -o '" + run.string() + "'");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    const RunFolder folder = read_run_folder(run.string());
    const double tolerance = folder.info.surface_tolerance.absolute(folder.info.input_diagonal);
    const bool within = folder.info.surface_dev_max <= tolerance && folder.info.boundary_dev_max <= tolerance;
    EXPECT_EQ(folder.info.met_surface_tolerance, within) << bound;
    if (r.exit_code == 0) { EXPECT_TRUE(within && folder.info.met_joint_tolerance) << bound; }
    if (!within) { EXPECT_EQ(r.exit_code, 1) << bound; }
  }
}

TEST(RealTolerance, a_surface_tolerance_that_cannot_be_parsed_is_refused_before_any_work) {
  const auto dir = fresh_temp_dir("real_tolerance_bad");
  const auto input = hypar(dir);
  const auto r = run_tessella("rationalize '" + input.string() + "' --surface-tolerance 20mm,fast -o '" +
                              (dir / "run").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--surface-tolerance"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
}

}  // namespace
}  // namespace tessella
