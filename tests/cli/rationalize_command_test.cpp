// End-to-end checks of `tessella cluster`, `tessella rationalize` and `tessella run` through the
// real binary: outputs read back, recomputed, and compared byte for byte across reruns.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "package/run_folder.h"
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
    const RunRecord& info = runs[merge].info;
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

// The panels' types tallied from the run folder: {types repeated, unique panels}.
std::pair<int, int> tally_repeats(const std::vector<int>& type_of_face) {
  std::map<int, int> panels_of_type;
  for (int t : type_of_face) ++panels_of_type[t];
  std::pair<int, int> tally{0, 0};
  for (const auto& [type, count] : panels_of_type) tally.first += count >= 2, tally.second += count == 1;
  return tally;
}

// Options under which the membrane keeps custom panels (25 of its 1,280 at 2 %) and some classes
// of one panel: both count as unique.
const std::string kWithCustomPanels = " --tolerance 0.05% --custom-share 0.02";

// Beside the class count, the summary line and --json say how many types and panels repeat: the
// figures panels.csv gives again.
TEST(RationalizeCommand, the_summary_states_how_many_types_and_panels_repeat) {
  const auto dir = fresh_temp_dir("rationalize_repeat_share");
  const auto input = example_file(dir, "membrane");
  const auto r = run_tessella("rationalize '" + input.string() + "'" + kWithCustomPanels + " --json -o '" +
                              (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunFolder run = read_run_folder((dir / "run").string());
  const auto [repeated, unique] = tally_repeats(run.panelization.type_of_face);
  const int panels = static_cast<int>(run.panelization.type_of_face.size());
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["types_repeated"], repeated);
  EXPECT_EQ(j["unique_panels"], unique);
  EXPECT_DOUBLE_EQ(j["repeat_share"].get<double>(), static_cast<double>(panels - unique) / panels);
  EXPECT_GT(j["custom_panels"].get<int>(), 0);
  EXPECT_GE(unique, j["custom_panels"].get<int>());
  char stated[160];
  std::snprintf(stated, sizeof stated, "%d custom (%d type%s repeated, %d unique panel%s, %.1f %% of panels repeat), ",
                j["custom_panels"].get<int>(), repeated, repeated == 1 ? "" : "s", unique, unique == 1 ? "" : "s",
                100.0 * (panels - unique) / panels);
  EXPECT_NE(r.err.find(stated), std::string::npos) << stated << "\n" << r.err;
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

// `run` states the repeat figures twice, for the rationalized classes and for the package, and its
// --json carries them: the package's audit.json figures.
TEST(RunCommand, the_summary_and_json_state_the_repeat_figures_of_audit_json) {
  const auto dir = fresh_temp_dir("run_command_repeat_share");
  const auto input = example_file(dir, "membrane");
  // Joints wide enough for the deviations a 0.05 % ε allows on this 32 m membrane.
  const auto r = run_tessella("run '" + input.string() + "'" + kWithCustomPanels +
                              " --joint 80mm --joint-max 120mm --no-ifc --json -o '" + (dir / "pkg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json counts =
      nlohmann::json::parse(testing::read_file(dir / "pkg" / "audit.json"))["counts"];
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"types_repeated", "unique_panels", "repeat_share"}) EXPECT_EQ(j[key], counts[key]) << key;
  EXPECT_GT(counts["unique_panels"].get<int>(), 0);
  char stated[160];
  std::snprintf(stated, sizeof stated, "(%d type%s repeated, %d unique panel%s, %.1f %% of panels repeat)",
                counts["types_repeated"].get<int>(), counts["types_repeated"] == 1 ? "" : "s",
                counts["unique_panels"].get<int>(), counts["unique_panels"] == 1 ? "" : "s",
                counts["repeat_share"].get<double>() * 100.0);
  // The package's types are the rationalized classes and custom panels, renamed: the same figures.
  EXPECT_NE(r.err.find(" custom " + std::string(stated) + ", max joint dev"), std::string::npos) << stated << "\n" << r.err;
  EXPECT_NE(r.err.find(std::to_string(counts["types"].get<int>()) + " types " + stated + ", audit PASS"),
            std::string::npos)
      << stated << "\n" << r.err;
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
