#include "package/package_manifest.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "package/owned_output_folder.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

TEST(PackageManifest, lists_every_file_with_its_sha256_and_reads_back_the_same) {
  const fs::path dir = testing::fresh_temp_dir("package_manifest_round_trip");
  write_text(dir / "audit.json", "{}");
  write_text(dir / "drawings" / "T01.svg", "<svg/>");
  const FolderManifest written = write_folder_manifest(dir, FolderKind::package);
  ASSERT_EQ(written.files.size(), 2u);
  EXPECT_EQ(written.files[1].path, "drawings/T01.svg");
  // SHA-256 of "{}" (sha256sum).
  EXPECT_EQ(written.files[0].sha256, "44136fa355b3678a1146ad16f7e8649e94fb4fc21fe77e8310c060f61caaff8a");
  EXPECT_EQ(written.files[0].bytes, 2u);
  const std::optional<FolderManifest> read = read_folder_manifest(dir);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(folder_manifest_json(*read), folder_manifest_json(written));
  EXPECT_TRUE(verify_folder_manifest(dir, *read).empty());
  write_text(dir / "audit.json", "{ }");
  fs::remove(dir / "drawings" / "T01.svg");
  const std::vector<std::string> differences = verify_folder_manifest(dir, *read);
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_NE(differences[0].find("SHA-256 of audit.json"), std::string::npos);
  EXPECT_NE(differences[1].find("drawings/T01.svg is missing"), std::string::npos);
}

TEST(PackageManifest, a_manifest_listing_a_path_outside_the_folder_or_a_bad_checksum_is_not_ours) {
  const fs::path dir = testing::fresh_temp_dir("package_manifest_hostile");
  EXPECT_FALSE(read_folder_manifest(dir).has_value());
  const std::string head = R"({"format": "tessella-folder", "format_version": 1, "kind": "package", "tool_version": "0", "files": [)";
  const std::string sha(64, 'a');
  for (const std::string& entry :
       {R"({"path": "../etc/passwd", "sha256": ")" + sha + R"(", "bytes": 1})",
        R"({"path": "/etc/passwd", "sha256": ")" + sha + R"(", "bytes": 1})",
        R"({"path": "a//b", "sha256": ")" + sha + R"(", "bytes": 1})",
        std::string(R"({"path": "a", "sha256": "xyz", "bytes": 1})")}) {
    write_text(dir / kManifestFileName, head + entry + "]}");
    EXPECT_THROW(read_folder_manifest(dir), InvalidInput) << entry;
  }
  write_text(dir / kManifestFileName, "not json");
  EXPECT_THROW(read_folder_manifest(dir), InvalidInput);
  // Issue 31: a key given twice is refused, not read as its last value.
  const std::string twice = R"({"path": "a", "path": "b", "sha256": ")" + sha + R"(", "bytes": 1})";
  write_text(dir / kManifestFileName, head + twice + "]}");
  try {
    read_folder_manifest(dir);
    ADD_FAILURE() << "a repeated key was read";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("the key 'path' appears twice in one object"), std::string::npos)
        << error.what();
  }
  write_text(dir / kManifestFileName, head + R"({"path": "a", "sha256": ")" + sha + R"(", "bytes": 1}], "kind": "run"})");
  EXPECT_THROW(read_folder_manifest(dir), InvalidInput);  // "kind" twice at the top
}

TEST(OwnedOutputFolder, carries_the_user_s_entries_over_and_refuses_one_in_the_way) {
  const fs::path dir = testing::fresh_temp_dir("owned_output_folder");
  const fs::path out = dir / "out";
  const auto ours = [](const fs::path& staging) {
    write_text(staging / "rationalization.json", "{}");
    write_text(staging / "drawings" / "T01.svg", "<svg/>");
  };
  write_owned_folder(out, FolderKind::run, ours);
  EXPECT_EQ(check_replaceable_folder(out), OutputFolderState::ours);
  write_text(out / "NOTES.txt", "mine");
  write_text(out / "photos" / "a.jpg", "jpeg");
  write_text(out / "drawings" / "markup.txt", "mark");
  write_owned_folder(out, FolderKind::run, ours);
  EXPECT_EQ(testing::read_file(out / "NOTES.txt"), "mine");
  EXPECT_EQ(testing::read_file(out / "photos" / "a.jpg"), "jpeg");
  EXPECT_EQ(testing::read_file(out / "drawings" / "markup.txt"), "mark");
  EXPECT_EQ(read_folder_manifest(out)->files.size(), 2u);
  // A user's file where the new folder writes its own: refused, the old folder kept as it is.
  const auto more = [&](const fs::path& staging) {
    ours(staging);
    write_text(staging / "NOTES.txt", "tessella's");
  };
  EXPECT_THROW(write_owned_folder(out, FolderKind::run, more), InvalidInput);
  EXPECT_EQ(testing::read_file(out / "NOTES.txt"), "mine");
  // Not ours at all: refused before anything is staged.
  write_text(dir / "thesis" / "thesis.tex", "x");
  write_text(dir / "thesis" / "rationalization.json", "x");
  EXPECT_THROW(write_owned_folder(dir / "thesis", FolderKind::run, ours), InvalidInput);
  EXPECT_FALSE(fs::exists(dir / "thesis" / kManifestFileName));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // out, thesis: no staging
}

}  // namespace
}  // namespace tessella
