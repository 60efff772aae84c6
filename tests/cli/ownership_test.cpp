// Folders and files stay the user's (issue 31 item 2): tessella replaces an output only where its
// records prove it wrote what is there. A file changed since tessella wrote it, a manifest written
// by hand over the user's own files, and a side file of `fair` that is not fair's are refused with
// one line naming the file and --force; nothing is touched then.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/file_sha256.h"
#include "tests/support/consistent_run.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::run_tessella;

// dir/run: a hand-built run folder of a flat equilateral grid, ε 3 mm.
fs::path small_run(const fs::path& dir) {
  testing::write_hand_built_run(dir / "run", testing::flat_equilateral_grid(3, 4, 1.0));
  return dir / "run";
}

void append(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::app) << text; }

TEST(Ownership, a_package_file_the_user_edited_is_not_replaced_without_force) {
  const fs::path dir = testing::fresh_temp_dir("ownership_edited");
  const fs::path run = small_run(dir), pkg = dir / "pkg";
  const std::string fabricate = "fabricate " + quoted(run) + " -o " + quoted(pkg);
  ASSERT_EQ(run_tessella(fabricate).exit_code, 0);
  ASSERT_EQ(run_tessella(fabricate).exit_code, 0);  // its own, unchanged files: replaced
  append(pkg / "report.html", "<!-- checked, J. Doe -->");
  const std::string edited = testing::read_file(pkg / "report.html");
  const testing::CommandResult refused = run_tessella(fabricate);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find((pkg / "report.html").string() + ": changed since tessella wrote it"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::read_file(pkg / "report.html"), edited);
  EXPECT_EQ(run_tessella(fabricate + " --force").exit_code, 0);
  EXPECT_NE(testing::read_file(pkg / "report.html"), edited);
}

TEST(Ownership, a_hand_written_manifest_over_the_user_s_files_does_not_make_them_tessella_s) {
  const fs::path dir = testing::fresh_temp_dir("ownership_forged_manifest");
  const fs::path run = small_run(dir), out = dir / "mine";
  fs::create_directories(out);
  std::ofstream(out / "thesis.txt") << "four years of work\n";
  std::ofstream(out / "tessella-manifest.json")
      << R"({"format": "tessella-folder", "format_version": 1, "kind": "package", "tool_version": "0.1.0", "files": [)"
      << R"({"path": "thesis.txt", "bytes": 19, "sha256": ")" << std::string(64, 'a') << R"("}]})";
  const testing::CommandResult refused = run_tessella("fabricate " + quoted(run) + " -o " + quoted(out));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("thesis.txt"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::read_file(out / "thesis.txt"), "four years of work\n");
}

TEST(Ownership, fair_replaces_its_own_side_files_but_not_a_user_s_file_of_the_same_name) {
  const fs::path dir = testing::fresh_temp_dir("ownership_fair_side_files");
  ASSERT_EQ(run_tessella("example wavy -o " + quoted(dir / "wavy.obj")).exit_code, 0);
  const std::string fair = "fair " + quoted(dir / "wavy.obj") + " --iterations 2 -o " + quoted(dir / "roof.obj");
  ASSERT_EQ(run_tessella(fair).exit_code, 0);
  ASSERT_EQ(run_tessella(fair).exit_code, 0);  // its own side files from the first run: replaced
  std::ofstream(dir / "roof-errors.csv") << "my own notes on the roof\n";
  const testing::CommandResult refused = run_tessella(fair);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("roof-errors.csv: exists and was not written by tessella fair"), std::string::npos)
      << refused.err;
  EXPECT_EQ(testing::read_file(dir / "roof-errors.csv"), "my own notes on the roof\n");
  EXPECT_EQ(run_tessella(fair + " --force").exit_code, 0);
  EXPECT_NE(testing::read_file(dir / "roof-errors.csv"), "my own notes on the roof\n");
}

// Issue 31: hidden folders and files whose names only look like tessella's staging (no token, no
// marker) are the user's and survive fabricate, fair and audit, beside the output and in $TMPDIR.
TEST(Ownership, backups_under_staging_like_names_survive_every_command) {
  const fs::path dir = testing::fresh_temp_dir("ownership_lookalikes");
  const fs::path run = small_run(dir), tmp = dir / "tmp";
  fs::create_directories(dir / ".pkg.old-2024");
  std::ofstream(dir / ".pkg.old-2024" / "drawings-as-issued.pdf") << "rev A";
  std::ofstream(dir / ".roof.obj.old-31337") << "v 0 0 0\n";
  fs::create_directories(tmp / ".tessella-audit.tmp-99999999-3");
  std::ofstream(tmp / ".tessella-audit.tmp-99999999-3" / "notes.txt") << "mine";
  ASSERT_EQ(run_tessella("example wavy -o " + quoted(dir / "wavy.obj")).exit_code, 0);
  EXPECT_EQ(run_tessella("fabricate " + quoted(run) + " -o " + quoted(dir / "pkg")).exit_code, 0);
  EXPECT_EQ(run_tessella("fair " + quoted(dir / "wavy.obj") + " --iterations 1 -o " + quoted(dir / "roof.obj")).exit_code, 0);
  const testing::CommandResult audit =
      testing::run_command("TMPDIR=" + quoted(tmp) + " '" + (testing::build_dir() / "tessella").string() + "' audit " +
                           quoted(dir / "pkg"));
  EXPECT_EQ(audit.exit_code, 0) << audit.out << audit.err;
  EXPECT_EQ(testing::read_file(dir / ".pkg.old-2024" / "drawings-as-issued.pdf"), "rev A");
  EXPECT_EQ(testing::read_file(dir / ".roof.obj.old-31337"), "v 0 0 0\n");
  EXPECT_EQ(testing::read_file(tmp / ".tessella-audit.tmp-99999999-3" / "notes.txt"), "mine");
}

// Issue 31: a tree of the user's files next to and inside -o is byte for byte the same after
// fabricate writes the package again (and after a second run onto it).
TEST(Ownership, the_user_s_files_beside_and_inside_the_output_are_byte_identical_after_the_run) {
  const fs::path dir = testing::fresh_temp_dir("ownership_user_tree");
  const fs::path run = small_run(dir), pkg = dir / "pkg";
  const std::string fabricate = "fabricate " + quoted(run) + " --quiet -o " + quoted(pkg);
  ASSERT_EQ(run_tessella(fabricate).exit_code, 0);
  const std::vector<std::pair<fs::path, std::string>> user_files = {
      {dir / "pkg.zip", "PK\x03\x04 the issued set"},
      {dir / "pkg-notes" / "site.txt", "bay 3 shimmed"},
      {dir / ".pkg.old-2024" / "set.pdf", "%PDF as issued"},
      {dir / ".pkg.tmp-1" / "x", "not ours"},
      {pkg / "NOTES.txt", "checked 12 May"},
      {pkg / "photos" / "bay3.jpg", std::string("\xFF\xD8 jpeg", 7)},
      {pkg / "drawings" / "markup.pdf", "%PDF markup"},
      {pkg / "cutting" / "glazier" / "order.txt", "17 jumbos"},
  };
  for (const auto& [path, bytes] : user_files) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << bytes;
  }
  ASSERT_EQ(run_tessella(fabricate).exit_code, 0);
  ASSERT_EQ(run_tessella(fabricate + " --joint 10mm").exit_code, 0);
  for (const auto& [path, bytes] : user_files) EXPECT_EQ(testing::read_file(path), bytes) << path;
}

// Issue 31: on a model placed in a national grid (northing 5.4e6 m) a set-out node moved by
// 0.1 mm in nodes.csv, the manifest fixed to match, fails the audit.
TEST(Ownership, a_tenth_of_a_millimetre_on_a_national_grid_fails_the_audit) {
  const fs::path dir = testing::fresh_temp_dir("ownership_national_grid");
  Panelization panelization = testing::flat_equilateral_grid(3, 4, 1.0);
  const Eigen::RowVector3d grid_origin(512345.0, 5400000.0, 0.0);
  panelization.surface.V.rowwise() += grid_origin;
  for (int f = 0; f < panelization.panel_corners.rows(); ++f)
    for (int k = 0; k < 3; ++k) panelization.panel_corners.block<1, 3>(f, 3 * k) += grid_origin;
  testing::write_hand_built_run(dir / "run", panelization);
  const fs::path pkg = dir / "pkg";
  ASSERT_EQ(run_tessella("fabricate " + quoted(dir / "run") + " --quiet -o " + quoted(pkg)).exit_code, 0);
  ASSERT_EQ(run_tessella("audit " + quoted(pkg)).exit_code, 0);
  std::string nodes = testing::read_file(pkg / "nodes.csv");
  const size_t row = nodes.find('\n') + 1;             // node 0
  const size_t y = nodes.find(',', nodes.find(',', row) + 1) + 1;  // its y
  const size_t end = nodes.find(',', y);
  const double moved = std::stod(nodes.substr(y, end - y)) + 0.0001;
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", moved);
  nodes.replace(y, end - y, text);
  std::ofstream(pkg / "nodes.csv", std::ios::binary) << nodes;
  nlohmann::ordered_json manifest = nlohmann::ordered_json::parse(testing::read_file(pkg / "tessella-manifest.json"));
  for (auto& entry : manifest["files"])
    if (entry["path"] == "nodes.csv") {
      entry["sha256"] = file_sha256((pkg / "nodes.csv").string());
      entry["bytes"] = nodes.size();
    }
  std::ofstream(pkg / "tessella-manifest.json", std::ios::binary) << manifest.dump(1) << "\n";
  const testing::CommandResult r = run_tessella("audit " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("nodes.csv line 2"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tessella
