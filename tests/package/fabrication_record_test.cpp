#include "package/fabrication_record.h"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "tests/support/invalid_input.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

FabricationRecord sample_record() {
  FabricationRecord record;
  record.build.job.project_name = "Winter Garden";
  record.build.job.issue_date = "2026-03-14";
  record.build.job.status = "FOR CONSTRUCTION";
  record.build.job.revisions = {{"A", "2026-01-10", "For tender"}, {"B", "2026-03-14", "For construction"}};
  record.exports.type_sheets = TypeSheets::one;
  return record;
}

TEST(FabricationRecord, the_status_revisions_and_type_sheets_round_trip) {
  const fs::path path = testing::fresh_temp_dir("FabricationRecord.round_trip") / "fabrication.json";
  write_fabrication_record(path, sample_record());
  const FabricationRecord back = read_fabrication_record(path);
  EXPECT_EQ(back.build.job.status, "FOR CONSTRUCTION");
  ASSERT_EQ(back.build.job.revisions.size(), 2u);
  EXPECT_EQ(back.build.job.revisions[1].revision, "B");
  EXPECT_EQ(back.build.job.revisions[1].date, "2026-03-14");
  EXPECT_EQ(back.build.job.revisions[0].description, "For tender");
  EXPECT_EQ(back.exports.type_sheets, TypeSheets::one);
}

// A package written before the issue status, the revision history and --type-sheets: its
// fabrication.json lacks the three keys and reads as it was drawn — one type per sheet, the
// default status, no history.
TEST(FabricationRecord, an_older_file_without_the_keys_reads_with_their_defaults) {
  const fs::path dir = testing::fresh_temp_dir("FabricationRecord.old");
  write_fabrication_record(dir / "new.json", sample_record());
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(testing::read_file(dir / "new.json"));
  json["job"].erase("status");
  json["job"].erase("revisions");
  json["exports"].erase("type_sheets");
  std::ofstream(dir / "fabrication.json") << json.dump(1) << "\n";
  const FabricationRecord old = read_fabrication_record(dir / "fabrication.json");
  EXPECT_EQ(old.build.job.status, JobInfo{}.status);
  EXPECT_TRUE(old.build.job.revisions.empty());
  EXPECT_EQ(old.exports.type_sheets, TypeSheets::one);
  EXPECT_EQ(old.build.job.project_name, "Winter Garden");

  json["exports"]["type_sheets"] = "two";
  std::ofstream(dir / "bad.json") << json.dump(1) << "\n";
  EXPECT_THROW(read_fabrication_record(dir / "bad.json"), InvalidInput);
}

// The one field table is both the writer and the reader: what is read back writes the same bytes.
TEST(FabricationRecord, a_record_read_back_writes_the_same_bytes) {
  const fs::path dir = testing::fresh_temp_dir("FabricationRecord.same_bytes");
  FabricationRecord record = sample_record();
  record.build.job.stock_sizes = {{3210.0, 6000.0}, {3210.0, 2250.0}};
  record.build.tolerance = {.value = 0.003, .is_relative = false};
  record.build.max_zone_panels = 64;
  record.exports.sheet_size = SheetSize::a3;
  record.exports.dxf_version = DxfVersion::r12;
  record.exports.timestamp_unix = 4102444800;  // past 2^31: 64-bit time stamps
  write_fabrication_record(dir / "a.json", record);
  write_fabrication_record(dir / "b.json", read_fabrication_record(dir / "a.json"));
  EXPECT_EQ(testing::read_file(dir / "a.json"), testing::read_file(dir / "b.json"));
  const FabricationRecord back = read_fabrication_record(dir / "b.json");
  EXPECT_EQ(back.exports.timestamp_unix, 4102444800);
  ASSERT_EQ(back.build.job.stock_sizes.size(), 2u);
  EXPECT_EQ(back.build.job.stock_sizes[1].height_mm, 2250.0);
}

std::string refusal(const fs::path& path) {
  return testing::invalid_input_message([&] { read_fabrication_record(path); });
}

// A bad field is refused in one line that names the file, the section and the field.
TEST(FabricationRecord, a_bad_field_is_refused_naming_its_section_and_key) {
  const fs::path dir = testing::fresh_temp_dir("FabricationRecord.bad_fields");
  write_fabrication_record(dir / "good.json", sample_record());
  const auto good = nlohmann::ordered_json::parse(testing::read_file(dir / "good.json"));
  const auto edited = [&](auto edit) {
    nlohmann::ordered_json json = good;
    edit(json);
    std::ofstream(dir / "fabrication.json") << json.dump(1) << "\n";
    return refusal(dir / "fabrication.json");
  };
  const std::string path = (dir / "fabrication.json").string();
  EXPECT_EQ(edited([](auto& j) { j["exports"]["sheet_size"] = "A5"; }),
            path + ": 'exports.sheet_size' is 'A5', expected A0, A1, A2 or A3");
  EXPECT_EQ(edited([](auto& j) { j["job"]["kerf_mm"] = "3"; }), path + ": 'job.kerf_mm' is not a finite number");
  EXPECT_EQ(edited([](auto& j) { j["job"]["revisions"][0].erase("date"); }),
            path + ": missing 'job.revisions.date'");
  EXPECT_EQ(edited([](auto& j) { j["build"]["tolerance"]["is_relative"] = 0; }),
            path + ": 'build.tolerance.is_relative' is not true or false");
  EXPECT_EQ(edited([](auto& j) { j["job"]["stock_sizes"] = nlohmann::ordered_json::array(); }),
            path + ": 'job.stock_sizes' is not a list of sizes");
  EXPECT_EQ(edited([](auto& j) { j["job"]["units"] = "furlong"; }),
            path + ": 'job.units' is 'furlong', expected m, mm, cm, in or ft");
  EXPECT_EQ(edited([](auto& j) { j.erase("key_plan"); }), path + ": missing 'key_plan'");
}

// A package from before the sheet list names one stock size by sheet_width_mm / sheet_height_mm.
TEST(FabricationRecord, an_older_file_with_one_sheet_size_reads_it) {
  const fs::path dir = testing::fresh_temp_dir("FabricationRecord.one_sheet");
  write_fabrication_record(dir / "new.json", sample_record());
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(testing::read_file(dir / "new.json"));
  json["job"].erase("stock_sizes");
  json["job"]["sheet_width_mm"] = 2550.0;
  json["job"]["sheet_height_mm"] = 3210.0;
  std::ofstream(dir / "fabrication.json") << json.dump(1) << "\n";
  const FabricationRecord old = read_fabrication_record(dir / "fabrication.json");
  ASSERT_EQ(old.build.job.stock_sizes.size(), 1u);
  EXPECT_EQ(old.build.job.stock_sizes[0].width_mm, 2550.0);
  EXPECT_EQ(old.build.job.stock_sizes[0].height_mm, 3210.0);
}

}  // namespace
}  // namespace tessella
