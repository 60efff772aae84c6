// write_file_atomically_by_name: for writers that open files by name (libxlsxwriter).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "tests/support/folder_listing.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

using testing::names_in;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(WriteFileAtomicallyByName, the_writer_gets_a_hidden_sibling_that_replaces_the_file_when_done) {
  const fs::path dir = testing::fresh_temp_dir("atomic_by_name_ok");
  write_text(dir / "a.xlsx", "old");
  fs::path seen;
  write_file_atomically_by_name(dir / "a.xlsx", [&](const fs::path& temporary) {
    seen = temporary;
    EXPECT_EQ(temporary.parent_path(), dir);
    EXPECT_EQ(temporary.filename().string().rfind(".a.xlsx.tmp-", 0), 0u) << temporary;
    EXPECT_EQ(testing::read_file(dir / "a.xlsx"), "old");  // untouched while the writer works
    write_text(temporary, "new");
  });
  EXPECT_EQ(testing::read_file(dir / "a.xlsx"), "new");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"a.xlsx"});
}

TEST(WriteFileAtomicallyByName, a_failing_writer_leaves_the_old_file_and_no_temporary) {
  const fs::path dir = testing::fresh_temp_dir("atomic_by_name_fail");
  write_text(dir / "a.xlsx", "old");
  EXPECT_THROW(write_file_atomically_by_name(dir / "a.xlsx",
                                             [&](const fs::path& temporary) {
                                               write_text(temporary, "half");
                                               throw IoError("a.xlsx: disk full");
                                             }),
               IoError);
  EXPECT_EQ(testing::read_file(dir / "a.xlsx"), "old");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"a.xlsx"});
  // A writer that wrote nothing is an error, not an empty or missing result.
  EXPECT_THROW(write_file_atomically_by_name(dir / "a.xlsx", [](const fs::path&) {}), IoError);
  EXPECT_EQ(testing::read_file(dir / "a.xlsx"), "old");
  EXPECT_THROW(write_file_atomically_by_name(dir / "missing" / "a.xlsx", [](const fs::path&) {}), IoError);
}

}  // namespace
}  // namespace tessella
