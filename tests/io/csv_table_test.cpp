#include "io/csv_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/errors.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella::internal {
namespace {

CsvTable table_of(const std::string& name, const std::string& bytes) {
  const auto path = testing::fresh_temp_dir("CsvTable." + name) / "t.csv";
  testing::write_bytes(path, bytes);
  return read_csv_table(path);
}

// Issue 31: numbers read as strictly as tessella writes them, so that an edit strtod would take
// (" 0x1.8p1", "+3", " 7") cannot pass for a number the rebuild then writes differently.
TEST(CsvTable, reads_plain_decimal_numbers_and_refuses_what_tessella_never_writes) {
  const CsvTable t = table_of("strict", "x_m,n\n-0.25,7\n1e-05,-3\n0x1.8p1,+3\n 1.5, 7\ninf,7.0\n");
  EXPECT_EQ(t.real(0, 0), -0.25);
  EXPECT_EQ(t.integer(0, 1), 7);
  EXPECT_EQ(t.real(1, 0), 1e-5);
  EXPECT_EQ(t.integer(1, 1), -3);
  for (size_t row = 2; row <= 4; ++row) {
    EXPECT_THROW(t.real(row, 0), InvalidInput) << row;
    EXPECT_THROW(t.integer(row, 1), InvalidInput) << row;
  }
  try {
    t.real(2, 0);
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("line 4: column x_m is not a finite number ('0x1.8p1')"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace tessella::internal
