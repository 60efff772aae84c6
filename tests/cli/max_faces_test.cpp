// Limits (issue 8): an input with more faces than --max-faces (default 5 000 000) is refused with
// exit 2 and one clear stderr line naming the file, the face count and the limit, before any work
// and without writing anything; an input at the limit is accepted.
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
  for (const std::string command : {"run", "rationalize", "cluster", "fair"}) {
    for (const auto& [input, extra] : {std::pair{"grid.obj", ""}, std::pair{"quads.obj", " --triangulate"}}) {
      const FolderSnapshot before = snapshot_folder(dir);
      const testing::CommandResult r = testing::run_tessella(command + " " + testing::quoted(dir / input) + extra +
                                                             " --max-faces 7" + output_arguments(command, dir));
      SCOPED_TRACE(command + " " + input);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.err, "tessella: error: " + (dir / input).string() + ": the mesh has 8 faces, more than --max-faces 7\n");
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
  EXPECT_NE(r.err.find("the mesh has 20000 faces, more than --max-faces 19999"), std::string::npos) << r.err;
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

}  // namespace
}  // namespace tessella
