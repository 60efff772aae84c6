#include "package/fabrication_settings.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

// Default settings with `edit` applied (designated initializers would leave -Wextra warnings).
template <class Edit>
FabricationSettings with(Edit edit) {
  FabricationSettings settings;
  edit(settings);
  return settings;
}

std::string message_of(const FabricationSettings& settings) {
  try {
    plan_fabrication(settings);
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

RunFolder square_run(const std::string& options_json) {
  RunFolder run;
  run.panelization = testing::two_panel_square();
  run.info.options_json = options_json;
  run.info.input_path = "/some/where/roof.obj";
  run.info.input_sha256 = std::string(64, 'a');
  run.info.input_diagonal = std::sqrt(2.0);
  run.info.units = LengthUnit::m;
  run.info.tolerance = {0.003, false};
  run.info.surface_tolerance = {0.0005, true};
  run.info.surface_dev_max = 0.001;
  run.info.boundary_dev_max = 0.002;
  return run;
}

TEST(FabricationSettings, lengths_are_parsed_to_millimetres_with_their_units) {
  ::setenv("SOURCE_DATE_EPOCH", "1767225600", 1);  // 2026-01-01: the issue date and IFC stamp
  const FabricationPlan plan = plan_fabrication(with([](FabricationSettings& s) {
    s.joint = "0.5in";
    s.sheet = "3.21x6m";
    s.member_section = "6x12cm";
    s.joint_min = "4mm";
  }));
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_DOUBLE_EQ(plan.job.joint_width_mm, 12.7);
  ASSERT_EQ(plan.job.stock_sizes.size(), 1u);
  EXPECT_DOUBLE_EQ(plan.job.stock_sizes[0].width_mm, 3210.0);
  EXPECT_DOUBLE_EQ(plan.job.stock_sizes[0].height_mm, 6000.0);  // the unit of the second side applies to both
  EXPECT_DOUBLE_EQ(plan.exports.member_width_mm, 60.0);
  EXPECT_DOUBLE_EQ(plan.exports.member_depth_mm, 120.0);
  EXPECT_DOUBLE_EQ(plan.joint_min_mm, 4.0);
  EXPECT_EQ(plan.joint_max_mm, -1.0);  // from the joint
  EXPECT_EQ(plan.exports.timestamp_unix, 1767225600);
  EXPECT_EQ(plan.job.issue_date, "2026-01-01");
}

TEST(FabricationSettings, bad_settings_are_refused_with_the_clis_message_first_bad_setting_first) {
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.dxf_version = "r14"; })),
            "--dxf-version 'r14' must be r2000 or r12");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.glass_thickness = "0mm"; })),
            "--glass-thickness '0mm' must be positive");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.sheet = "3210"; })),
            "--sheet '3210' must be WIDTHxHEIGHT, e.g. 3210x6000mm");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.sheet_size = "B2"; })),
            "--sheet-size 'B2' must be A0, A1, A2 or A3");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.zone_size = 0; })),
            "--zone-size must be at least 1");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.client = "two\nlines"; })),
            "--client must be one line of text without control characters");
  // The joint is checked before the sheet: the first bad setting is the one named.
  EXPECT_EQ(message_of(with([](FabricationSettings& s) {
              s.joint = "-3mm";
              s.sheet = "3210";
            })).rfind("--joint", 0),
            0u);
}

// Issue 31: lengths that parse but are no physical setting are refused before any work, naming
// the option; project files are regular files of bounded size, title text a bounded line.
TEST(FabricationSettings, physical_bounds_are_refused_up_front_naming_the_option) {
  const auto refused = [](auto edit, const std::string& start) {
    const std::string message = message_of(with(edit));
    EXPECT_EQ(message.rfind(start, 0), 0u) << message;
  };
  refused([](FabricationSettings& s) { s.joint = "0mm"; }, "--joint '0mm' must be positive");
  refused([](FabricationSettings& s) { s.kerf = "1e308mm"; }, "--kerf '1e308mm' must be less than half");
  refused([](FabricationSettings& s) { s.kerf = "1e308m"; }, "--kerf '1e308m' is too large to be a length");
  refused([](FabricationSettings& s) { s.sheet_trim = "1.7m"; }, "--sheet-trim '1.7m' must be less than half");
  refused([](FabricationSettings& s) { s.joint = "2m"; }, "--joint '2m' must be less than half");
  refused(
      [](FabricationSettings& s) {
        s.joint_min = "20mm";
        s.joint_max = "10mm";
      },
      "--joint-min 20 mm, --joint 12 mm and --joint-max 10 mm must satisfy");
  refused([](FabricationSettings& s) { s.joint_max = "10mm"; }, "--joint-min 6 mm, --joint 12 mm and --joint-max 10 mm");
  refused([](FabricationSettings& s) { s.glass_thickness = "20m"; }, "--glass-thickness '20m' must be at most");
  refused([](FabricationSettings& s) { s.sheet = "3210x60000000mm"; }, "--sheet '3210x60000000mm': a side above");
  refused([](FabricationSettings& s) { s.project = std::string(201, 'x'); }, "--project: 201 characters; at most 200");
  refused([](FabricationSettings& s) { s.project_file = "/dev/zero"; }, "/dev/zero: the project file must be a regular file");
  const auto dir = testing::fresh_temp_dir("fabrication_settings_big_project_file");
  std::ofstream(dir / "big.json") << "{\"project\": \"" << std::string(300 * 1024, 'x') << "\"}";
  refused([&](FabricationSettings& s) { s.project_file = (dir / "big.json").string(); }, (dir / "big.json").string() + ": the project file is larger than");
  EXPECT_EQ(message_of(with([](FabricationSettings& s) { s.joint = "6mm"; s.joint_min = "6mm"; s.joint_max = "6mm"; })), "");
}

TEST(FabricationSettings, the_record_takes_the_runs_figures_and_the_input_by_its_file_name) {
  const RunFolder run = square_run(R"({"allow_mirror": false})");
  const FabricationRecord record = fabrication_record(
      run, {}, plan_fabrication(with([](FabricationSettings& s) { s.sheet_size = "A3"; })));
  EXPECT_EQ(record.build.tolerance.value, 0.003);  // the run's ε
  EXPECT_EQ(record.build.diagonal, std::sqrt(2.0));
  EXPECT_EQ(record.build.surface_dev_max, 0.002);  // the larger of surface and boundary
  EXPECT_DOUBLE_EQ(record.build.surface_tolerance, 0.0005 * std::sqrt(2.0));
  EXPECT_FALSE(record.build.allow_mirror);
  EXPECT_FALSE(record.build.job.allow_mirror);
  EXPECT_EQ(record.build.job.input_path, "roof.obj");
  EXPECT_EQ(record.build.job.input_sha256, run.info.input_sha256);
  EXPECT_EQ(record.exports.sheet_size, SheetSize::a3);
  EXPECT_GT(record.key_plan.area_width_mm,
            record.key_plan.area_height_mm);  // landscape A3's drawing area
  EXPECT_LT(record.key_plan.area_width_mm, 420.0);
  // A tolerance setting overrides the run's, read in the run's units.
  const FabricationSettings tighter = with([](FabricationSettings& s) { s.tolerance = "1mm"; });
  EXPECT_EQ(fabrication_record(run, tighter, plan_fabrication(tighter)).build.tolerance.value,
            0.001);
  const FabricationSettings bad = with([](FabricationSettings& s) { s.tolerance = "1"; });
  EXPECT_THROW(fabrication_record(run, bad, plan_fabrication(bad)), InvalidInput);
}

TEST(FabricationSettings, the_sheet_is_a_list_of_stock_sizes_jumbo_first_and_the_trim_defaults_to_20mm) {
  const FabricationPlan plan = plan_fabrication(with([](FabricationSettings& s) { s.sheet = "3210x6000mm,3.21x2.25m"; }));
  ASSERT_EQ(plan.job.stock_sizes.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.job.stock_sizes[0].height_mm, 6000.0);
  EXPECT_DOUBLE_EQ(plan.job.stock_sizes[1].width_mm, 3210.0);
  EXPECT_DOUBLE_EQ(plan.job.stock_sizes[1].height_mm, 2250.0);
  EXPECT_DOUBLE_EQ(plan_fabrication({}).sheet_trim_mm, 20.0);
  const std::string bad = message_of(with([](FabricationSettings& s) { s.sheet = "3210x6000mm,,3210x2250mm"; }));
  EXPECT_NE(bad.find("--sheet '3210x6000mm,,3210x2250mm'"), std::string::npos) << bad;
  EXPECT_NE(message_of(with([](FabricationSettings& s) { s.sheet = "3210x6000mm,0x2250mm"; })).find("--sheet"),
            std::string::npos);
}

TEST(FabricationSettings, fabrication_json_keeps_the_stock_list_and_reads_an_older_single_sheet) {
  const auto dir = std::filesystem::temp_directory_path() / "tessella_fabrication_record_stock";
  std::filesystem::create_directories(dir);
  FabricationRecord record;
  record.build.job.stock_sizes = {{3210.0, 6000.0}, {3210.0, 2250.0}};
  write_fabrication_record(dir / "fabrication.json", record);
  const FabricationRecord back = read_fabrication_record(dir / "fabrication.json");
  ASSERT_EQ(back.build.job.stock_sizes.size(), 2u);
  EXPECT_EQ(back.build.job.stock_sizes[1].height_mm, 2250.0);
  // An older file: one sheet_width_mm × sheet_height_mm and a guillotine depth.
  std::ifstream in(dir / "fabrication.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\"stock_sizes\"");
  ASSERT_NE(at, std::string::npos);
  const size_t end = text.find(']', at);
  text = text.substr(0, at) + "\"sheet_width_mm\": 2000.0, \"sheet_height_mm\": 4000.0" + text.substr(end + 1);
  const size_t margin = text.find("\"edge_margin_mm\"");
  text.insert(margin, "\"guillotine_depth\": 3, ");
  std::ofstream(dir / "old.json") << text;
  const FabricationRecord old = read_fabrication_record(dir / "old.json");
  ASSERT_EQ(old.build.job.stock_sizes.size(), 1u);
  EXPECT_EQ(old.build.job.stock_sizes[0].width_mm, 2000.0);
  EXPECT_EQ(old.build.job.stock_sizes[0].height_mm, 4000.0);
  std::filesystem::remove_all(dir);
}

TEST(FabricationSettings, a_run_allows_mirroring_unless_its_options_say_otherwise) {
  EXPECT_TRUE(run_allows_mirror("{}"));
  EXPECT_TRUE(run_allows_mirror("not json"));
  EXPECT_FALSE(run_allows_mirror(R"({"allow_mirror": false})"));
  EXPECT_FALSE(run_allows_mirror(R"({"no_mirror": true})"));
}

}  // namespace
}  // namespace tessella
