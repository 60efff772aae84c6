// `tessella remesh` and `tessella run --remesh` (issue 27, docs/design.md §3.8): the layout file
// says what it is on its first line, refusals are one line with exit 2 and nothing written, and a
// remeshed run records both layouts at the same tolerances.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

fs::path membrane_obj(const fs::path& dir) {
  const testing::CommandResult r = testing::run_tessella("example membrane -o " + testing::quoted(dir / "membrane.obj"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "membrane.obj";
}

TEST(RemeshCommand, writes_a_layout_whose_first_line_says_it_is_remeshed) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_layout");
  const fs::path input = membrane_obj(dir);
  const testing::CommandResult r =
      testing::run_tessella("remesh " + testing::quoted(input) + " --edge 1.2m --json -o " + testing::quoted(dir / "layout.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream file(dir / "layout.obj");
  std::string first;
  std::getline(file, first);
  EXPECT_EQ(first, "# layout: remeshed at 1.2 m from " + input.string());
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["layout"], "layout: remeshed at 1.2 m from " + input.string());
  EXPECT_NEAR(j["remeshed"]["edge"]["mean"].get<double>(), 1.2, 0.06);
  EXPECT_EQ(j["input_layout"]["faces"], 1280);
  EXPECT_LT(j["remeshed"]["boundary_dev_max"].get<double>(), 1e-9);
  EXPECT_EQ(j["candidates"].size() % 18, 0u);  // 6 directions × 3 offsets per flattening tried
  EXPECT_FALSE(j["flattening"]["method"].get<std::string>().empty());
}

TEST(RemeshCommand, the_layout_is_the_same_bytes_on_a_rerun_and_on_one_thread) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_determinism");
  const fs::path input = membrane_obj(dir);
  for (const char* run : {"a", "b"}) {
    const std::string threads = std::string(run) == "a" ? "" : " --threads 1";
    const testing::CommandResult r = testing::run_tessella("remesh " + testing::quoted(input) + threads + " --quiet -o " +
                                                           testing::quoted(dir / (std::string(run) + ".obj")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(testing::read_file(dir / "a.obj"), testing::read_file(dir / "b.obj"));
}

TEST(RemeshCommand, a_remeshed_run_lays_its_lattice_in_the_direction_given) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_direction");
  const fs::path input = membrane_obj(dir);
  const testing::CommandResult r =
      testing::run_tessella("rationalize " + testing::quoted(input) + " --remesh 1.2m --remesh-direction 10 --no-compare" +
                            " --tolerance 6mm --quiet -o " + testing::quoted(dir / "run"));
  ASSERT_LE(r.exit_code, 1) << r.err;
  std::ifstream file(dir / "run" / "rationalization.json");
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_EQ(j["layout"]["direction_deg"], 10.0);
  EXPECT_TRUE(j["layout"]["architect"].is_null());
}

TEST(RemeshCommand, an_edge_larger_than_the_shape_or_beyond_max_faces_is_refused_with_nothing_written) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_refusals");
  const fs::path input = membrane_obj(dir);
  for (const std::string& options : {std::string("--edge 40m"), std::string("--edge 5mm --max-faces 100000"), std::string("--edge 3")}) {
    const testing::CommandResult r =
        testing::run_tessella("remesh " + testing::quoted(input) + " " + options + " -o " + testing::quoted(dir / "layout.obj"));
    EXPECT_EQ(r.exit_code, 2) << options << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "layout.obj")) << options;
  }
  const testing::CommandResult torus = testing::run_tessella("example torus -o " + testing::quoted(dir / "torus.obj"));
  ASSERT_EQ(torus.exit_code, 0);
  const testing::CommandResult closed =
      testing::run_tessella("remesh " + testing::quoted(dir / "torus.obj") + " -o " + testing::quoted(dir / "layout.obj"));
  EXPECT_EQ(closed.exit_code, 2);
  EXPECT_NE(closed.err.find("torus.obj: the surface is closed"), std::string::npos) << closed.err;
}

TEST(RemeshCommand, a_remeshed_run_records_both_layouts_and_keeps_the_design_surface_within_its_tolerance) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_run");
  const fs::path input = membrane_obj(dir);
  const testing::CommandResult r = testing::run_tessella("rationalize " + testing::quoted(input) +
                                                         " --remesh 1m --tolerance 6mm --quiet -o " + testing::quoted(dir / "run"));
  ASSERT_LE(r.exit_code, 1) << r.err;
  std::ifstream file(dir / "run" / "rationalization.json");
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(file);
  EXPECT_EQ(j.begin().key(), "layout");  // said first
  const auto& layout = j["layout"];
  EXPECT_EQ(layout["note"], "layout: remeshed at 1 m from " + input.string());
  EXPECT_EQ(layout["architect"]["faces"], 1280);
  EXPECT_EQ(layout["remeshed"]["types"], j["types"].size());
  // The surface deviation of a remeshed run is measured against the design: met means within 50 mm of it.
  EXPECT_EQ(layout["remeshed"]["met_tolerance"], r.exit_code == 0);
  EXPECT_EQ(layout["remeshed"]["met_tolerance"], layout["remeshed"]["surface_dev_max"].get<double>() <= 0.05 &&
                                                     layout["remeshed"]["max_joint_dev"].get<double>() <= 0.006);
  for (const char* which : {"remeshed", "architect"}) {
    const double share = layout[which]["repeat_share"];
    EXPECT_GE(share, 0.0);
    EXPECT_LE(share, 1.0);
  }
}

// `tessella run --remesh` of the built-in example (issue 27): the note names the example as the
// run folder does (not the scratch file it was read from, whose name holds the process id), the
// package's audit.json says it first, and the audit rebuilds the package and finds every file equal.
TEST(RemeshCommand, a_remeshed_package_of_the_built_in_example_states_its_layout_and_audits_as_it_was_written) {
  const fs::path dir = testing::fresh_temp_dir("remesh_command_package");
  const testing::CommandResult r =
      testing::run_tessella("run --remesh 1.5m --no-compare --quiet -o " + testing::quoted(dir / "pkg"));
  ASSERT_LE(r.exit_code, 1) << r.err;
  const std::string note = "layout: remeshed at 1.5 m from built-in example 'membrane'";
  const nlohmann::ordered_json audit_json = nlohmann::ordered_json::parse(testing::read_file(dir / "pkg" / "audit.json"));
  EXPECT_EQ(audit_json.begin().key(), "layout");
  EXPECT_EQ(audit_json["layout"], note);
  const nlohmann::ordered_json run = nlohmann::ordered_json::parse(testing::read_file(dir / "pkg" / "rationalization.json"));
  EXPECT_EQ(run["layout"]["note"], note);
  EXPECT_TRUE(run["layout"]["architect"].is_null());  // --no-compare
  EXPECT_NE(testing::read_file(dir / "pkg" / "report.html").find("not compared"), std::string::npos);
  const testing::CommandResult audit = testing::run_tessella("audit --json " + testing::quoted(dir / "pkg"));
  ASSERT_LE(audit.exit_code, 1) << audit.err;
  const nlohmann::json j = nlohmann::json::parse(audit.out);
  EXPECT_EQ(j["matches_stored"], true) << audit.out;
  EXPECT_EQ(audit.exit_code, r.exit_code);  // a miss of the run's tolerance is the audit's too, nothing else
}

}  // namespace
}  // namespace tessella
