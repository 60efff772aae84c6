#include "package/fabrication_record.h"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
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

}  // namespace
}  // namespace tessella
