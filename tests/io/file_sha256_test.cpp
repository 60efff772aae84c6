#include "io/file_sha256.h"

#include <gtest/gtest.h>

#include <string>

#include "core/errors.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

// Digests from FIPS 180-2 (Appendix B.1 and B.3) and of the empty message.
TEST(FileSha256, matches_the_published_test_vectors) {
  const auto dir = testing::fresh_temp_dir("FileSha256.vectors");
  testing::write_bytes(dir / "abc", "abc");
  testing::write_bytes(dir / "empty", "");
  testing::write_bytes(dir / "million", std::string(1'000'000, 'a'));  // many read chunks
  EXPECT_EQ(file_sha256((dir / "abc").string()),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(file_sha256((dir / "empty").string()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(file_sha256((dir / "million").string()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(FileSha256, missing_file_and_folder_are_io_errors) {
  const auto dir = testing::fresh_temp_dir("FileSha256.errors");
  EXPECT_THROW(file_sha256((dir / "missing").string()), IoError);
  EXPECT_THROW(file_sha256(dir.string()), IoError);
}

}  // namespace
}  // namespace tessella
