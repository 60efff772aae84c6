// Limits (issue 8): an input with more faces than --max-faces (default 5 000 000) is refused with
// exit 2 and one clear stderr line naming the file and the limit, before any work and without
// writing anything, while the file is read (from the header's count where the format has one, so
// a header claiming 10⁹ faces fails at once in little memory); an input at the limit is accepted.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;

std::string output_arguments(const std::string& command, const fs::path& dir) {
  const std::string types = command == "cluster" ? " --types 1" : "";
  return types + " -o " + testing::quoted(dir / (command == "fair" ? "out.obj" : "out"));
}

TEST(MaxFaces, a_larger_input_is_refused_with_exit_2_before_any_work_by_every_command) {
  const fs::path dir = testing::fresh_temp_dir("max_faces_refused");
  write_file(dir / "grid.obj", grid_obj());  // 8 faces
  write_file(dir / "quads.obj", grid_obj_vertices() + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\n");
  // OBJ has no count: the reader stops at the face past the limit (line 17 of grid.obj).
  const std::pair<const char*, const char*> cases[] = {
      {"grid.obj", "line 17: more faces than --max-faces 7"},
      {"quads.obj", "has 8 triangles after triangulation, more than --max-faces 7"}};
  for (const std::string command : {"run", "rationalize", "cluster", "fair"}) {
    for (const auto& [input, problem] : cases) {
      const std::string extra = std::string(input) == "quads.obj" ? " --triangulate" : "";
      const FolderSnapshot before = snapshot_folder(dir);
      const testing::CommandResult r = testing::run_tessella(command + " " + testing::quoted(dir / input) + extra +
                                                             " --max-faces 7" + output_arguments(command, dir));
      SCOPED_TRACE(command + " " + input);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.err, "tessella: error: " + (dir / input).string() + ": " + problem + "\n");
      EXPECT_EQ(snapshot_difference(before, snapshot_folder(dir)), "");
    }
  }
}

TEST(MaxFaces, an_input_at_the_limit_is_accepted) {
  const fs::path dir = testing::fresh_temp_dir("max_faces_at_limit");
  write_file(dir / "grid.obj", grid_obj());
  for (const std::string command : {"run", "rationalize", "cluster", "fair"}) {
    const testing::CommandResult r =
        testing::run_tessella(command + " " + testing::quoted(dir / "grid.obj") + " --max-faces 8 --quiet" +
                              output_arguments(command, dir));
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    fs::remove_all(dir / "out");
  }
}

TEST(MaxFaces, a_large_input_is_refused_at_once_and_the_default_limit_is_five_million) {
  const fs::path dir = testing::fresh_temp_dir("max_faces_large");
  write_file(dir / "sheet.obj", wavy_sheet_obj(101));  // 20 000 faces
  const testing::CommandResult r =
      testing::run_tessella("rationalize " + testing::quoted(dir / "sheet.obj") + " --max-faces 19999 -o " + testing::quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(": more faces than --max-faces 19999"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // no progress: refused before the work
  EXPECT_FALSE(fs::exists(dir / "out"));

  const testing::CommandResult zero = testing::run_tessella("cluster " + testing::quoted(dir / "sheet.obj") +
                                                            " --types 1 --max-faces 0 -o " + testing::quoted(dir / "out"));
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.err.find("--max-faces"), std::string::npos) << zero.err;

  for (const std::string command : {"run", "rationalize", "cluster", "fair"}) {
    const testing::CommandResult help = testing::run_tessella(command + " --help");
    EXPECT_EQ(help.exit_code, 0);
    const std::size_t at = help.out.find("--max-faces");
    ASSERT_NE(at, std::string::npos) << command;
    EXPECT_NE(help.out.find("5000000", at), std::string::npos) << command << ": " << help.out;
  }
}

TEST(MaxFaces, a_header_claiming_a_billion_faces_fails_at_once_in_little_memory) {
  const fs::path dir = testing::fresh_temp_dir("max_faces_billion");
  write_file(dir / "billion.ply", binary_ply(3, 1'000'000'000, std::string(36 + 13, '\0')));
  write_file(dir / "billion.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  for (const char* name : {"billion.ply", "billion.off"}) {
    const fs::path input = dir / name;
    // GNU time's %M: the peak resident set of the tessella process, in KiB, on stderr's last line.
    const testing::CommandResult r =
        testing::run_command("/usr/bin/time -f 'maxrss_kib=%M' " + testing::quoted(testing::build_dir() / "tessella") +
                             " rationalize " + testing::quoted(input) + " -o " + testing::quoted(dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string error_line = "tessella: error: " + input.string() +
                                   ": declares 1000000000 faces, more than --max-faces 5000000\n";
    ASSERT_EQ(r.err.rfind(error_line, 0), 0u) << r.err;
    const std::size_t at = r.err.find("maxrss_kib=");
    ASSERT_NE(at, std::string::npos) << r.err;
    const long peak_kib = std::stol(r.err.substr(at + 11));
    // A billion faces would need > 12 GB; the sanitized build's runtime alone takes ~100 MB.
    EXPECT_LT(peak_kib, 200 * 1024) << name;  // measured: 12 MB (Release)
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace tessella
