// End-to-end checks of `tessella cluster`, `tessella rationalize` and `tessella run` through the
// real binary: outputs read back, recomputed, and compared byte for byte across reruns.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "formats/run_folder.h"
#include "optimize/place_panels.h"
#include "tests/support/export_readers.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::run_tessella;

std::filesystem::path example_file(const std::filesystem::path& dir, const std::string& name) {
  const std::filesystem::path file = dir / (name + ".obj");
  const auto r = run_tessella("example " + name + " -o '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return file;
}

TEST(RationalizeCommand, reported_max_joint_deviation_equals_the_one_recomputed_from_panels_csv) {
  const auto dir = fresh_temp_dir("rationalize_recompute");
  const auto input = example_file(dir, "membrane");
  const auto r = run_tessella("rationalize '" + input.string() + "' --tolerance 0.1% --json -o '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunFolder run = read_run_folder((dir / "run").string());
  const Topology topology = build_topology(run.panelization.surface);
  const double recomputed = joint_deviations(run.panelization, topology).max;
  const auto at = r.out.find("\"max_joint_dev\":");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double reported = std::stod(r.out.substr(at + 16));
  EXPECT_NEAR(recomputed, reported, 1e-9 * run.info.input_diagonal);
  EXPECT_LE(recomputed, 0.001 * run.info.input_diagonal * (1 + 1e-12));
  EXPECT_TRUE(run.info.met_tolerance);
  EXPECT_EQ(run.info.history.size(), static_cast<size_t>(run.info.iterations));
}

// Class merging is the default; --no-merge keeps growth alone. Both are recorded in the run
// folder, and status.result_iteration names the history entry of the panels written.
TEST(RationalizeCommand, no_merge_keeps_every_grown_class_and_the_run_folder_says_which_iterate_it_holds) {
  const auto dir = fresh_temp_dir("rationalize_merge");
  const auto input = example_file(dir, "membrane");
  RunFolder runs[2];
  for (int merge = 0; merge < 2; ++merge) {
    const auto out = dir / (merge ? "merged" : "grown");
    const auto r = run_tessella("rationalize '" + input.string() + "' --tolerance 0.1% --quiet" +
                                (merge ? "" : " --no-merge") + " -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    runs[merge] = read_run_folder(out.string());
    const RunInfo& info = runs[merge].info;
    EXPECT_NE(info.options_json.find(merge ? "\"merge_types\":true" : "\"merge_types\":false"), std::string::npos)
        << info.options_json;
    ASSERT_GE(info.result_iteration, 1);
    ASSERT_LE(info.result_iteration, static_cast<int>(info.history.size()));
    const IterationRecord& kept = info.history[info.result_iteration - 1];
    EXPECT_EQ(kept.types, static_cast<int>(runs[merge].panelization.types.size()));
    const double recomputed =
        joint_deviations(runs[merge].panelization, build_topology(runs[merge].panelization.surface)).max;
    EXPECT_NEAR(kept.max_joint_dev, recomputed, 1e-9 * info.input_diagonal);
    EXPECT_NEAR(info.max_joint_dev, recomputed, 1e-9 * info.input_diagonal);
    EXPECT_LE(recomputed, 0.001 * info.input_diagonal * (1 + 1e-12));
  }
  EXPECT_LE(runs[1].panelization.types.size(), runs[0].panelization.types.size());
  EXPECT_EQ(runs[0].info.result_iteration, static_cast<int>(runs[0].info.history.size()));
}

TEST(RationalizeCommand, same_input_and_options_give_byte_identical_outputs) {
  const auto dir = fresh_temp_dir("rationalize_determinism");
  const auto input = example_file(dir, "dome");
  for (const char* run : {"a", "b"}) {
    const auto r = run_tessella("rationalize '" + input.string() + "' --tolerance 0.2% --max-types 6 --quiet -o '" +
                                (dir / run).string() + "'");
    ASSERT_LE(r.exit_code, 1) << r.err;
  }
  for (const char* file : {"surface.obj", "panels.csv", "types.csv"})
    EXPECT_EQ(testing::read_file(dir / "a" / file), testing::read_file(dir / "b" / file)) << file;
}

TEST(RationalizeCommand, tolerance_not_met_writes_the_best_iterate_and_exits_1) {
  const auto dir = fresh_temp_dir("rationalize_not_met");
  const auto input = example_file(dir, "dome");
  const auto r = run_tessella("rationalize '" + input.string() +
                              "' --tolerance 0.0001% --max-types 2 --max-iterations 40 --quiet -o '" + (dir / "run").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const RunFolder run = read_run_folder((dir / "run").string());
  EXPECT_FALSE(run.info.met_tolerance);
  EXPECT_LE(run.panelization.types.size(), 2u);
}

// A run that does not meet ε says which cap ended it and which options give it room, under the
// summary line; a run that meets ε says nothing of the kind.
TEST(RationalizeCommand, a_run_that_misses_epsilon_names_the_cap_that_ended_it) {
  const auto dir = fresh_temp_dir("rationalize_advice");
  const auto input = example_file(dir, "membrane");  // its triangles do not repeat: growth from one class
  const std::string tight = "rationalize '" + input.string() + "' --tolerance 0.0001% ";
  const auto at_class_cap = run_tessella(tight + "--max-types 2 -o '" + (dir / "a").string() + "'");
  EXPECT_EQ(at_class_cap.exit_code, 1) << at_class_cap.err;
  EXPECT_NE(at_class_cap.err.find("ε not met: the run reached the class cap (--max-types 2;"), std::string::npos)
      << at_class_cap.err;
  const auto at_iteration_cap = run_tessella(tight + "--max-iterations 5 -o '" + (dir / "b").string() + "'");
  EXPECT_EQ(at_iteration_cap.exit_code, 1) << at_iteration_cap.err;
  EXPECT_NE(at_iteration_cap.err.find("ε not met: the run used all 5 iterations of --max-iterations"), std::string::npos)
      << at_iteration_cap.err;
  const auto fixed = run_tessella(tight + "--mode fixed --types 3 -o '" + (dir / "c").string() + "'");
  EXPECT_EQ(fixed.exit_code, 1) << fixed.err;
  EXPECT_NE(fixed.err.find("ε not met: the loop stalled at its fixed 3 classes; give it more (--types)"), std::string::npos)
      << fixed.err;
  const auto met = run_tessella("rationalize '" + input.string() + "' --tolerance 1% -o '" + (dir / "d").string() + "'");
  EXPECT_EQ(met.exit_code, 0) << met.err;
  EXPECT_EQ(met.err.find("ε not met"), std::string::npos) << met.err;
}

TEST(RationalizeCommand, bad_options_exit_2_and_write_nothing) {
  const auto dir = fresh_temp_dir("rationalize_bad_options");
  const auto input = example_file(dir, "dome");
  const std::string out = (dir / "run").string();
  for (const std::string& options : {std::string("--tolerance -1%"), std::string("--tolerance abc"),
                                     std::string("--types 100000"), std::string("--types 5 --max-types 2")}) {
    const auto r = run_tessella("rationalize '" + input.string() + "' " + options + " -o '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << options << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << options;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto missing = run_tessella("rationalize '" + (dir / "missing.obj").string() + "' -o '" + out + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.obj"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ClusterCommand, writes_the_unchanged_surface_and_congruent_panels) {
  const auto dir = fresh_temp_dir("cluster_command");
  const auto input = example_file(dir, "hypar");
  const auto r = run_tessella("cluster '" + input.string() + "' --types 8 --json -o '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunFolder run = read_run_folder((dir / "run").string());
  EXPECT_EQ(run.panelization.types.size(), 8u);
  // The surface is the input's: vertex for vertex (OBJ written at round-trip precision).
  const auto original = run_tessella("example hypar -o '" + (dir / "again.obj").string() + "'");
  ASSERT_EQ(original.exit_code, 0);
  EXPECT_EQ(testing::read_file(dir / "run" / "surface.obj"), testing::read_file(dir / "again.obj"));
}

// The demo: `tessella run` with every default (ε 3 mm, surface tolerance 50 mm, 12 mm joints)
// must give a package that passes every check it states.
TEST(RunCommand, with_no_input_runs_the_built_in_example_into_a_package) {
  const auto dir = fresh_temp_dir("run_command");
  const auto r = run_tessella("run --quiet -o '" + (dir / "pkg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"surface.obj", "panels.csv", "types.csv", "rationalization.json", "joints.csv", "audit.json",
                           "assembly.ifc"})
    EXPECT_TRUE(std::filesystem::exists(dir / "pkg" / file)) << file;
  // Nothing temporary is left beside the package.
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().rfind(".pkg", 0), std::string::npos) << entry.path();
  const auto audit = run_tessella("audit '" + (dir / "pkg").string() + "'");
  EXPECT_EQ(audit.exit_code, 0) << audit.err;
}

TEST(RunCommand, writes_an_assembly_ifc_web_ifc_reads_whole_unless_told_no_ifc) {
  const auto dir = fresh_temp_dir("run_command_ifc");
  const auto r = run_tessella("run --tolerance 0.1% --joint 80mm --joint-max 120mm --quiet -o '" + (dir / "pkg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json ifc = testing::validate_ifc(dir / "pkg" / "assembly.ifc");
  ASSERT_FALSE(ifc.is_null());
  const std::string panels = testing::read_file(dir / "pkg" / "panels.csv");
  const long rows = std::count(panels.begin(), panels.end(), '\n') - 1;  // less the header
  EXPECT_EQ(ifc["counts"]["IfcPlate"].get<long>(), rows);
  int without_geometry = 0;
  for (const nlohmann::json& e : ifc["elements"]) without_geometry += e["triangles"].get<int>() > 0 ? 0 : 1;
  EXPECT_EQ(without_geometry, 0);  // every plate, member and node tessellates in web-ifc
  const auto skipped = run_tessella("run --tolerance 0.1% --joint 80mm --joint-max 120mm --quiet --no-ifc -o '" + (dir / "pkg2").string() + "'");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "pkg2" / "assembly.glb"));
  EXPECT_FALSE(std::filesystem::exists(dir / "pkg2" / "assembly.ifc"));
}

}  // namespace
}  // namespace tessella
