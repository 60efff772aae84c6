#include "package/audit_package.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/file_sha256.h"
#include "package/run_folder.h"
#include "tests/support/export_shapes.h"
#include "tests/support/consistent_run.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::run_tessella;

// A run folder dir/run holding `panelization`, with an ε of 3 mm (and `layout`: a remeshed run's).
void write_hand_built_run(const fs::path& dir, const Panelization& panelization,
                          const std::optional<LayoutRecord>& layout = std::nullopt) {
  RunFolder run;
  run.panelization = panelization;
  run.info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.input_diagonal = bounding_box_diagonal(run.panelization.surface);
  run.info.input_sha256 = std::string(64, '1');
  run.info.tolerance = {.value = 0.003, .is_relative = false};
  run.info.surface_dev_max = 0.0007;
  run.info.surface_dev_mean = 0.0002;
  run.info.layout = layout;
  fs::create_directories(dir / "run");
  testing::record_joint_figures(run);
  write_run_folder((dir / "run").string(), run, panel_table(run.panelization));
}

// A package made by the binary from a hand-built run: an equilateral grid whose panels were moved
// by up to `jiggle_m`, audited against 3 mm.
fs::path fabricated_package(const fs::path& dir, double jiggle_m) {
  Panelization panelization = testing::flat_equilateral_grid(5, 6, 1.0);
  testing::jiggle_panels(panelization, jiggle_m, jiggle_m, 29);  // radians ≈ metres on 1 m panels
  write_hand_built_run(dir, panelization);
  const testing::CommandResult made = run_tessella("fabricate " + testing::quoted(dir / "run") + " -o " + testing::quoted(dir / "pkg"));
  EXPECT_TRUE(made.exit_code == 0 || made.exit_code == 1) << made.err;
  return dir / "pkg";
}

TEST(AuditCommand, recomputed_audit_equals_the_package_s_audit_json) {
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_equals"), 0.002);
  const nlohmann::json stored = nlohmann::json::parse(testing::read_file(pkg / "audit.json"));
  const testing::CommandResult result = run_tessella("audit " + testing::quoted(pkg) + " --json");
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.err;
  const nlohmann::json recomputed = nlohmann::json::parse(result.out);
  // Every figure, bit for bit: the same corners and topology give the same arithmetic.
  for (const auto& [key, value] : stored.items()) EXPECT_EQ(recomputed[key], value) << key;
  EXPECT_EQ(recomputed["matches_stored"], true);
  EXPECT_GT(stored["violations"].get<int>(), 0);  // the jiggle makes some joints fail at 3 mm
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(stored["surface_dev"]["max"], 0.0007);
}

// Two custom panels among 18 (types of 5, 9, 2, 1 and 1): fabricate states the repeat figures, they
// survive the rebuild, and audit states them again.
TEST(AuditCommand, the_repeat_figures_survive_the_rebuild_and_fabricate_and_audit_state_them) {
  const fs::path dir = testing::fresh_temp_dir("audit_repeat_share");
  Panelization panelization = testing::flat_staircase({3, 5, 1}, {1.0, 0.5, 0.8});
  testing::make_custom_panel(panelization, 0);
  testing::make_custom_panel(panelization, 9);
  write_hand_built_run(dir, panelization);
  const fs::path pkg = dir / "pkg";
  const testing::CommandResult made =
      run_tessella("fabricate " + testing::quoted(dir / "run") + " --json -o " + testing::quoted(pkg));
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string stated = "3 types repeated, 2 unique panels, 88.9 % of panels repeat";
  EXPECT_NE(made.err.find("18 panels, 5 types (" + stated + "), "), std::string::npos) << made.err;
  const nlohmann::json summary = nlohmann::json::parse(made.out);
  EXPECT_EQ(summary["types_repeated"], 3);
  EXPECT_EQ(summary["unique_panels"], 2);
  EXPECT_DOUBLE_EQ(summary["repeat_share"].get<double>(), 16.0 / 18.0);

  const nlohmann::json stored = nlohmann::json::parse(testing::read_file(pkg / "audit.json"));
  EXPECT_EQ(stored["counts"]["types_repeated"], 3);
  EXPECT_EQ(stored["counts"]["unique_panels"], 2);
  EXPECT_EQ(stored["counts"]["repeat_share"], summary["repeat_share"]);
  const testing::CommandResult audit = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(audit.exit_code, 0) << audit.out << audit.err;  // every rebuilt file agrees, audit.json too
  EXPECT_NE(audit.out.find("repetition       " + stated + "\n"), std::string::npos) << audit.out;
  const testing::CommandResult json = run_tessella("audit " + testing::quoted(pkg) + " --json");
  EXPECT_EQ(nlohmann::json::parse(json.out)["counts"], stored["counts"]) << json.out;
}

TEST(AuditCommand, exits_1_on_a_violation_and_0_under_a_looser_tolerance) {
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_tolerance"), 0.002);
  const testing::CommandResult strict = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_NE(strict.out.find("FAIL"), std::string::npos) << strict.out;
  const testing::CommandResult loose = run_tessella("audit " + testing::quoted(pkg) + " --tolerance 0.05m");
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  EXPECT_NE(loose.out.find("PASS"), std::string::npos);
  EXPECT_NE(loose.out.find("violations       0"), std::string::npos) << loose.out;
}

TEST(AuditCommand, a_clean_package_passes) {
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_clean"), 0.0002);
  const testing::CommandResult result = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
}

// A remeshed run's package (issue 27): fabricate states the layout note first in audit.json, the
// report and the schedule, and the audit rebuilds every file of it and finds them all equal; an
// edited note is a difference like any other.
TEST(AuditCommand, a_remeshed_package_states_its_layout_and_its_audit_rebuilds_it_exactly) {
  const fs::path dir = testing::fresh_temp_dir("audit_remeshed");
  Panelization panelization = testing::flat_equilateral_grid(5, 6, 1.0);
  testing::jiggle_panels(panelization, 0.0002, 0.0002, 29);
  const LayoutRecord layout = testing::remeshed_layout_record(static_cast<int>(panelization.surface.F.rows()));
  write_hand_built_run(dir, panelization, layout);
  const fs::path pkg = dir / "pkg";
  const testing::CommandResult made =
      run_tessella("fabricate " + testing::quoted(dir / "run") + " -o " + testing::quoted(pkg));
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const nlohmann::ordered_json stored = nlohmann::ordered_json::parse(testing::read_file(pkg / "audit.json"));
  EXPECT_EQ(stored.begin().key(), "layout");
  EXPECT_EQ(stored["layout"], layout.note);
  EXPECT_NE(testing::read_file(pkg / "report.html").find(layout.note), std::string::npos);
  const nlohmann::ordered_json run = nlohmann::ordered_json::parse(testing::read_file(pkg / "rationalization.json"));
  EXPECT_EQ(run.begin().key(), "layout");

  const testing::CommandResult audit = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(audit.exit_code, 0) << audit.out << audit.err;
  EXPECT_NE(audit.out.find(": all agree"), std::string::npos) << audit.out;
  const PackageAudit result = audit_package({.package_folder = pkg.string()});
  EXPECT_TRUE(result.differences.empty()) << result.differences.front();
  EXPECT_GT(result.files_compared, 20);

  nlohmann::ordered_json edited = stored;
  edited["layout"] = "layout: remeshed at 9 m from elsewhere.obj";
  std::ofstream(pkg / "audit.json", std::ios::binary) << edited.dump(2) << "\n";
  const testing::CommandResult tampered = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(tampered.exit_code, 1);
  EXPECT_NE(tampered.out.find("audit.json"), std::string::npos) << tampered.out;
}

TEST(AuditCommand, recomputes_from_the_panel_corners_not_from_the_stored_figures) {
  // Move one panel rigidly by 10 mm in panels.csv: it stays congruent to its type, so the folder
  // is valid, but its joints now open by about 10 mm, which the stored joints.csv does not say.
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_tampered"), 0.0002);
  ASSERT_EQ(run_tessella("audit " + testing::quoted(pkg)).exit_code, 0);
  std::istringstream in(testing::read_file(pkg / "panels.csv"));
  std::ostringstream out;
  std::string line;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row == 12) {
      std::vector<std::string> fields;
      std::istringstream split(line);
      for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
      for (int k = 0; k < 3; ++k) fields[3 + 3 * k] = std::to_string(std::stod(fields[3 + 3 * k]) + 0.010);
      line.clear();
      for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
    }
    out << line << '\n';
  }
  std::ofstream(pkg / "panels.csv", std::ios::binary) << out.str();
  const PackageAudit result = audit_package({.package_folder = pkg.string()});
  EXPECT_GT(result.summary.violations, 0);
  EXPECT_GT(result.summary.dev_max, 0.009);
  EXPECT_FALSE(result.differences.empty());
  const testing::CommandResult binary = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(binary.exit_code, 1);
  // The rebuild from the moved corners disagrees with the stored joints.csv, row and field named.
  EXPECT_NE(binary.out.find("differences from the rebuild"), std::string::npos) << binary.out;
  EXPECT_NE(binary.out.find("joints.csv line"), std::string::npos) << binary.out;
}

TEST(AuditCommand, a_missing_base_file_exits_2_and_a_missing_derived_file_fails_the_audit) {
  const fs::path dir = testing::fresh_temp_dir("audit_broken");
  EXPECT_EQ(run_tessella("audit " + testing::quoted(dir / "none")).exit_code, 2);
  const fs::path pkg = fabricated_package(dir, 0.0002);
  // joints.csv is derived: the rebuild has it, the package does not.
  fs::remove(pkg / "joints.csv");
  const testing::CommandResult derived = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(derived.exit_code, 1);
  EXPECT_NE(derived.out.find("joints.csv: missing"), std::string::npos) << derived.out;
  // panels.csv is what the package is rebuilt from: without it there is nothing to audit.
  fs::remove(pkg / "panels.csv");
  const testing::CommandResult base = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(base.exit_code, 2);
  EXPECT_NE(base.err.find("panels.csv"), std::string::npos) << base.err;
}

// Issue 31: a copied cutting or drawing file under a tessella name and a folder replaced by a
// symbolic link are differences; a file of the user's own (NOTES.txt) is not. Every differing file
// is listed in the text output, however many.
TEST(AuditCommand, extra_tessella_named_files_and_linked_folders_fail_the_audit_and_user_files_do_not) {
  const fs::path dir = testing::fresh_temp_dir("audit_extra_entries");
  const fs::path pkg = fabricated_package(dir, 0.0002);
  std::ofstream(pkg / "NOTES.txt") << "site visit 12 May\n";
  ASSERT_EQ(run_tessella("audit " + testing::quoted(pkg)).exit_code, 0);

  fs::copy_file(pkg / "drawings" / "T01.svg", pkg / "drawings" / "T77.svg");
  fs::copy_file(pkg / "cutting" / "plan.csv", pkg / "cutting" / "S99.dxf");
  const testing::CommandResult copied = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(copied.exit_code, 1);
  EXPECT_NE(copied.out.find("drawings/T77.svg: has the name of a tessella output"), std::string::npos) << copied.out;
  EXPECT_NE(copied.out.find("cutting/S99.dxf: has the name of a tessella output"), std::string::npos) << copied.out;
  fs::remove(pkg / "drawings" / "T77.svg");
  fs::remove(pkg / "cutting" / "S99.dxf");

  fs::rename(pkg / "drawings", dir / "drawings-elsewhere");
  fs::create_directory_symlink(dir / "drawings-elsewhere", pkg / "drawings");
  const testing::CommandResult linked = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(linked.exit_code, 1);
  EXPECT_NE(linked.out.find("drawings: a symbolic link where tessella writes"), std::string::npos) << linked.out;
}

// Issue 31: the text audit names every file that differs; only the lines per file are capped.
TEST(AuditCommand, the_text_audit_lists_every_differing_file) {
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_every_file"), 0.0002);
  // More than ten differences in each of several files (far more lines than a screen), then
  // one byte in two more.
  for (const char* file : {"nodes.csv", "members.csv", "joints.csv", "audit.json", "cutting/plan.csv"}) {
    std::string text = testing::read_file(pkg / file);
    for (char& c : text)
      if (c == '7') c = '8';
    std::ofstream(pkg / file, std::ios::binary) << text;
  }
  for (const char* file : {"report.html", "assembly.glb"})
    std::ofstream(pkg / file, std::ios::app | std::ios::binary) << " ";
  const testing::CommandResult result = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_GT(std::count(result.out.begin(), result.out.end(), '\n'), 60);
  for (const char* file : {"nodes.csv", "members.csv", "joints.csv", "audit.json", "cutting/plan.csv", "report.html",
                           "assembly.glb"})
    EXPECT_NE(result.out.find(std::string("\n    ") + file), std::string::npos) << file << "\n" << result.out;
}

// Issue 31: the run record's figures that the package determines are recomputed and compared, so
// an edit of any of them (the manifest fixed to match) fails the audit naming rationalization.json.
TEST(AuditCommand, an_edited_run_record_figure_fails_the_audit_even_with_the_manifest_fixed) {
  const fs::path dir = testing::fresh_temp_dir("audit_run_record");
  const fs::path pkg = dir / "pkg";
  ASSERT_EQ(run_tessella("run --example hypar --quiet -o " + testing::quoted(pkg)).exit_code, 0);
  ASSERT_EQ(run_tessella("audit " + testing::quoted(pkg)).exit_code, 0);
  const nlohmann::ordered_json stored = nlohmann::ordered_json::parse(testing::read_file(pkg / "rationalization.json"));
  const nlohmann::ordered_json manifest = nlohmann::ordered_json::parse(testing::read_file(pkg / "tessella-manifest.json"));
  const std::vector<std::pair<nlohmann::json::json_pointer, nlohmann::ordered_json>> edits = {
      {nlohmann::json::json_pointer("/status/max_joint_dev"), stored["status"]["max_joint_dev"].get<double>() * 0.9},
      {nlohmann::json::json_pointer("/status/met_joint_tolerance"), false},
      {nlohmann::json::json_pointer("/status/iterations"), stored["status"]["iterations"].get<int>() + 1},
      {nlohmann::json::json_pointer("/status/max_types"), stored["status"]["max_types"].get<int>() + 1},
      {nlohmann::json::json_pointer("/options/tolerance"), "5mm"},
      {nlohmann::json::json_pointer("/options/surface_tolerance"), "100mm"},
      {nlohmann::json::json_pointer("/surface_dev/boundary_max"), 0.0},
  };
  for (const auto& [pointer, value] : edits) {
    nlohmann::ordered_json edited = stored;
    edited[pointer] = value;
    const std::string bytes = edited.dump(1) + "\n";
    std::ofstream(pkg / "rationalization.json", std::ios::binary) << bytes;
    nlohmann::ordered_json fixed = manifest;
    for (auto& entry : fixed["files"])
      if (entry["path"] == "rationalization.json") {
        entry["sha256"] = file_sha256((pkg / "rationalization.json").string());
        entry["bytes"] = bytes.size();
      }
    std::ofstream(pkg / "tessella-manifest.json", std::ios::binary) << fixed.dump(1) << "\n";
    const testing::CommandResult r = run_tessella("audit " + testing::quoted(pkg));
    EXPECT_EQ(r.exit_code, 1) << pointer.to_string() << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("rationalization.json"), std::string::npos) << pointer.to_string() << "\n" << r.out;
  }
}

// Issue 31: a count in types.csv is derived from panels.csv; a tampered one is a difference of
// the audit (exit 1, naming the file), not an unreadable package (exit 2).
TEST(AuditCommand, a_tampered_type_count_is_a_difference_not_a_bad_input) {
  const fs::path pkg = fabricated_package(testing::fresh_temp_dir("audit_type_count"), 0.0002);
  std::string types = testing::read_file(pkg / "types.csv");
  const size_t row = types.find('\n') + 1, count = types.find(',', row) + 1;
  types.insert(count, "1");  // 18 panels become 118
  std::ofstream(pkg / "types.csv", std::ios::binary) << types;
  const testing::CommandResult r = run_tessella("audit " + testing::quoted(pkg));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("types.csv line 2"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tessella
