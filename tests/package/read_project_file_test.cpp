#include "package/read_project_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "tests/support/invalid_input.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

fs::path project_file(const std::string& test, const std::string& text) {
  const fs::path path = testing::fresh_temp_dir(test) / "project.json";
  std::ofstream(path) << text;
  return path;
}

std::string message_of(const fs::path& path) {
  return testing::invalid_input_message([&] { read_project_file(path); });
}

TEST(ReadProjectFile, reads_the_status_and_the_revision_history_in_order) {
  const ProjectFile file = read_project_file(project_file("ReadProjectFile.history", R"({
    "project": "Winter Garden", "status": "FOR CONSTRUCTION",
    "revisions": [{"revision": "A", "date": "2026-01-10", "description": "For tender"},
                  {"revision": "B", "date": "2026-03-14", "description": "For construction"}]})"));
  EXPECT_EQ(file.project, "Winter Garden");
  EXPECT_EQ(file.status, "FOR CONSTRUCTION");
  ASSERT_EQ(file.revisions.size(), 2u);
  EXPECT_EQ(file.revisions[0].revision, "A");
  EXPECT_EQ(file.revisions[1].date, "2026-03-14");
  EXPECT_EQ(file.revisions[1].description, "For construction");
}

TEST(ReadProjectFile, a_bad_revision_is_refused_naming_the_entry_and_key) {
  const auto bad = [](const std::string& test, const std::string& revisions) {
    return message_of(project_file(test, R"({"revisions": )" + revisions + "}"));
  };
  EXPECT_NE(bad("ReadProjectFile.not_list", R"("A")").find("'revisions' must be a list"), std::string::npos);
  EXPECT_NE(bad("ReadProjectFile.missing", R"([{"revision": "A", "date": "2026-01-10"}])")
                .find("revisions[0]: 'description' is missing"),
            std::string::npos);
  EXPECT_NE(bad("ReadProjectFile.date", R"([{"revision": "A", "date": "10.1.2026", "description": "x"}])")
                .find("revisions[0]: date '10.1.2026' must be YYYY-MM-DD"),
            std::string::npos);
  EXPECT_NE(bad("ReadProjectFile.key", R"([{"revision": "A", "date": "2026-01-10", "description": "x", "by": "AB"}])")
                .find("revisions[0]: unknown key 'by'"),
            std::string::npos);
  EXPECT_NE(bad("ReadProjectFile.type", R"([{"revision": 1, "date": "2026-01-10", "description": "x"}])")
                .find("'revision' must be a string"),
            std::string::npos);
}

}  // namespace
}  // namespace tessella
