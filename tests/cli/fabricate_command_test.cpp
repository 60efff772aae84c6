#include "cli/fabricate_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "package/run_folder.h"
#include "tests/support/consistent_run.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::run_tessella;

// A run folder of a flat 4 × 5 equilateral grid (1.2 m panels), its panels moved by `jiggle_m`:
// with 0 every joint closes exactly.
fs::path write_grid_run(const fs::path& dir, double jiggle_m, const std::string& tolerance = "3mm") {
  RunFolder run;
  run.panelization = testing::flat_equilateral_grid(4, 5, 1.2);
  if (jiggle_m > 0) testing::jiggle_panels(run.panelization, jiggle_m, 0.001, 17);
  run.info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.input_diagonal = bounding_box_diagonal(run.panelization.surface);
  run.info.input_path = "grid.obj";
  run.info.input_sha256 = std::string(64, 'f');
  run.info.tolerance = parse_tolerance(tolerance, LengthUnit::m);
  run.info.options_json = R"({"tolerance":")" + tolerance + R"("})";
  fs::create_directories(dir);
  testing::record_joint_figures(run);
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  return dir;
}

TEST(FabricateCommand, a_closing_package_passes_and_holds_every_file_of_the_design) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_pass");
  const fs::path run = write_grid_run(dir / "run", 0.0);
  const testing::CommandResult result = run_tessella("fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "pkg"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"surface.obj", "panels.csv", "types.csv", "rationalization.json", "joints.csv",
                           "nodes.csv", "members.csv", "audit.json", "assembly.glb", "assembly.ifc", "schedule.xlsx",
                           "report.html", "drawings/T01.svg", "drawings/T01.dxf", "drawings/set.pdf"})
    EXPECT_TRUE(fs::is_regular_file(dir / "pkg" / name)) << name;
  EXPECT_TRUE(fs::is_directory(dir / "pkg" / "cutting"));
  EXPECT_NE(testing::read_file(dir / "pkg" / "audit.json").find("\"pass\": true"), std::string::npos);
}

TEST(FabricateCommand, no_ifc_skips_assembly_ifc_and_source_date_epoch_and_member_section_reach_it) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_ifc_switches");
  const fs::path run = write_grid_run(dir / "run", 0.0);
  const testing::CommandResult skipped =
      run_tessella("fabricate " + testing::quoted(run) + " --no-ifc -o " + testing::quoted(dir / "pkg-no-ifc"));
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "pkg-no-ifc" / "assembly.glb"));
  EXPECT_FALSE(fs::exists(dir / "pkg-no-ifc" / "assembly.ifc"));
  EXPECT_EQ(testing::read_file(dir / "pkg-no-ifc" / "report.html").find("href=\"assembly.ifc\""), std::string::npos);

  const std::string tessella = testing::quoted(testing::build_dir() / "tessella");
  const testing::CommandResult stamped =
      testing::run_command("SOURCE_DATE_EPOCH=1700000000 " + tessella + " fabricate " + testing::quoted(run) +
                           " --member-section 50x100mm -o " + testing::quoted(dir / "pkg"));
  ASSERT_EQ(stamped.exit_code, 0) << stamped.err;
  const std::string ifc = testing::read_file(dir / "pkg" / "assembly.ifc");
  EXPECT_NE(testing::read_file(dir / "pkg" / "report.html").find("href=\"assembly.ifc\""), std::string::npos);
  EXPECT_NE(ifc.find("FILE_NAME('assembly.ifc','2023-11-14T22:13:20',"), std::string::npos);
  EXPECT_NE(ifc.find("=IFCRECTANGLEPROFILEDEF(.AREA.,'50x100mm',"), std::string::npos);
  EXPECT_NE(ifc.find(",0.1,0.05);"), std::string::npos);  // XDim = depth, YDim = width, metres

  for (const std::string& bad : {std::string("--member-section 50mm"), std::string("--member-section 0x100mm")}) {
    const testing::CommandResult refused =
        run_tessella("fabricate " + testing::quoted(run) + " " + bad + " -o " + testing::quoted(dir / "pkg-bad"));
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_NE(refused.err.find("--member-section"), std::string::npos) << refused.err;
  }
  const testing::CommandResult bad_epoch = testing::run_command(
      "SOURCE_DATE_EPOCH=yesterday " + tessella + " fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "pkg-bad"));
  EXPECT_EQ(bad_epoch.exit_code, 2);
  EXPECT_NE(bad_epoch.err.find("SOURCE_DATE_EPOCH"), std::string::npos) << bad_epoch.err;
  EXPECT_FALSE(fs::exists(dir / "pkg-bad"));
}

TEST(FabricateCommand, the_project_file_fills_the_title_blocks_and_options_override_it) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_project_file");
  const fs::path run = write_grid_run(dir / "run", 0.0);
  std::ofstream(dir / "project.json") << R"({"project": "Winter Garden", "client": "City of Ghent",
    "drawing_prefix": "WG", "revision": "B", "date": "2026-02-28", "drawn_by": "AB", "checked_by": "CD",
    "glass_makeup": "10 mm toughened, uncoated"})";
  const testing::CommandResult result =
      run_tessella("fabricate " + testing::quoted(run) + " --project-file " + testing::quoted(dir / "project.json") +
                   " --revision C --sheet-size A3 -o " + testing::quoted(dir / "pkg"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const fs::path pdf = dir / "pkg" / "drawings" / "set.pdf";
  const auto info = testing::run_command("pdfinfo " + testing::quoted(pdf));
  EXPECT_NE(info.out.find("(A3)"), std::string::npos) << info.out;
  const auto text = testing::run_command("pdftotext -f 1 -l 1 " + testing::quoted(pdf) + " -").out;
  for (const char* field : {"Winter Garden", "City of Ghent", "WG-001", "2026-02-28", "AB", "CD",
                            "10 mm toughened, uncoated"})
    EXPECT_NE(text.find(field), std::string::npos) << field;
  EXPECT_NE(text.find("revision C"), std::string::npos) << "the option overrides the file";

  // The revision history and status: in every title block, recorded in fabrication.json; with
  // --type-sheets one each type has a sheet of its own, and audit rebuilds the package alike.
  std::ofstream(dir / "history.json") << R"({"status": "FOR CONSTRUCTION", "revisions": [
    {"revision": "A", "date": "2026-01-10", "description": "For tender"},
    {"revision": "B", "date": "2026-02-28", "description": "For construction"}]})";
  const testing::CommandResult history =
      run_tessella("fabricate " + testing::quoted(run) + " --project-file " + testing::quoted(dir / "history.json") +
                   " --type-sheets one -o " + testing::quoted(dir / "pkg-history"));
  ASSERT_EQ(history.exit_code, 0) << history.err;
  const fs::path history_pdf = dir / "pkg-history" / "drawings" / "set.pdf";
  const auto last = testing::run_command("pdftotext " + testing::quoted(history_pdf) + " -").out;
  for (const char* field : {"FOR CONSTRUCTION", "For tender", "2026-01-10", "For construction", "revision B"})
    EXPECT_NE(last.find(field), std::string::npos) << field;
  const std::string record = testing::read_file(dir / "pkg-history" / "fabrication.json");
  EXPECT_NE(record.find("\"type_sheets\": \"one\""), std::string::npos);
  EXPECT_NE(record.find("\"status\": \"FOR CONSTRUCTION\""), std::string::npos);
  const testing::CommandResult audited = run_tessella("audit " + testing::quoted(dir / "pkg-history"));
  EXPECT_EQ(audited.exit_code, 0) << audited.out << audited.err;
  const testing::CommandResult bad_mode =
      run_tessella("fabricate " + testing::quoted(run) + " --type-sheets two -o " + testing::quoted(dir / "pkg-mode"));
  EXPECT_EQ(bad_mode.exit_code, 2);
  EXPECT_NE(bad_mode.err.find("--type-sheets 'two' must be packed or one"), std::string::npos) << bad_mode.err;
  EXPECT_FALSE(fs::exists(dir / "pkg-mode"));

  std::ofstream(dir / "typo.json") << R"({"projet": "x"})";
  const testing::CommandResult bad =
      run_tessella("fabricate " + testing::quoted(run) + " --project-file " + testing::quoted(dir / "typo.json") +
                   " -o " + testing::quoted(dir / "pkg-bad"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("projet"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "pkg-bad"));
}

TEST(FabricateCommand, a_failing_audit_exits_1_and_still_writes_the_package_marked_fail) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_fail");
  const fs::path run = write_grid_run(dir / "run", 0.004);
  const testing::CommandResult result = run_tessella("fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "pkg"));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(testing::read_file(dir / "pkg" / "audit.json").find("\"pass\": false"), std::string::npos);
  EXPECT_NE(result.err.find("FAIL"), std::string::npos);
  // A looser ε (and a joint that takes the jiggle's gaps) for the same run passes.
  const testing::CommandResult loose = run_tessella("fabricate " + testing::quoted(run) +
                                                    " --tolerance 50mm --joint-min 0mm --joint-max 40mm -o " + testing::quoted(dir / "pkg-loose"));
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
}

TEST(FabricateCommand, a_bad_run_folder_exits_2_and_creates_no_output) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_bad_run");
  const fs::path run = write_grid_run(dir / "run", 0.0);
  fs::remove(run / "types.csv");
  const testing::CommandResult missing = run_tessella("fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "pkg"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find((run / "types.csv").string()), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "pkg"));

  // A panel edited out of congruence.
  const fs::path run2 = write_grid_run(dir / "run2", 0.0);
  std::string panels = testing::read_file(run2 / "panels.csv");
  const size_t row = panels.find('\n') + 1;
  const size_t x0 = panels.find(',', panels.find(',', panels.find(',', row) + 1) + 1) + 1;
  panels.insert(x0, "0.01");  // prefix the x0 field: 0.01… changes the corner by centimetres or more
  std::ofstream(run2 / "panels.csv", std::ios::binary) << panels;
  const testing::CommandResult bent = run_tessella("fabricate " + testing::quoted(run2) + " -o " + testing::quoted(dir / "pkg"));
  EXPECT_EQ(bent.exit_code, 2);
  EXPECT_NE(bent.err.find("panels.csv"), std::string::npos) << bent.err;
  EXPECT_FALSE(fs::exists(dir / "pkg"));

  const testing::CommandResult absent =
      run_tessella("fabricate " + testing::quoted(dir / "no-such-run") + " -o " + testing::quoted(dir / "pkg"));
  EXPECT_EQ(absent.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "pkg"));

  const testing::CommandResult bad_option =
      run_tessella("fabricate " + testing::quoted(run2) + " --sheet 3210mm -o " + testing::quoted(dir / "pkg"));
  EXPECT_EQ(bad_option.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "pkg"));
}

TEST(FabricateCommand, the_same_run_gives_byte_identical_packages) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_deterministic");
  const fs::path run = write_grid_run(dir / "run", 0.002);
  run_tessella("fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "a"));
  run_tessella("fabricate " + testing::quoted(run) + " -o " + testing::quoted(dir / "b"));
  int files = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "a");
    EXPECT_EQ(testing::read_file(entry.path()), testing::read_file(dir / "b" / relative)) << relative;
    ++files;
  }
  EXPECT_GT(files, 12);
}

TEST(FabricateCommand, run_fabricate_is_callable_without_argv_and_keeps_the_run_s_tolerance) {
  const fs::path dir = testing::fresh_temp_dir("fabricate_in_process");
  const fs::path run = write_grid_run(dir / "run", 0.001, "0.05%");
  FabricateOptions options;
  options.run_folder = run.string();
  options.output = (dir / "pkg").string();
  const FabricateResult result = run_fabricate(options);
  const double diagonal = bounding_box_diagonal(result.package.panelization.surface);
  EXPECT_NEAR(result.package.audit.tolerance_absolute, 0.0005 * diagonal, 1e-15);
  EXPECT_NEAR(result.package.audit.tolerance_relative, 0.0005, 1e-15);
  EXPECT_EQ(result.pass, result.package.audit.violations == 0);
  EXPECT_EQ(result.package.job.tool_version, TESSELLA_VERSION);
  // The package's run files read back as a run folder with the same panels.
  const RunFolder again = read_run_folder(options.output);
  EXPECT_EQ(again.panelization.panel_corners, result.package.panelization.panel_corners);

  options.joint = "-3mm";
  options.output = (dir / "pkg2").string();
  EXPECT_THROW(run_fabricate(options), InvalidInput);
  EXPECT_FALSE(fs::exists(dir / "pkg2"));
}

}  // namespace
}  // namespace tessella
