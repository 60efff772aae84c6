// glTF/GLB input is metres by definition (issue 8): an explicit --units other than m is refused
// with exit 2 and one line naming the file, before any work; --units m and no --units are accepted,
// and the run records the units each input was read in.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;

TEST(GltfUnits, an_explicit_unit_other_than_metres_is_refused_for_gltf_and_glb) {
  const fs::path dir = testing::fresh_temp_dir("gltf_units_refused");
  write_file(dir / "grid.gltf", grid_gltf());
  write_file(dir / "GRID.GLB", grid_glb());
  for (const char* name : {"grid.gltf", "GRID.GLB"}) {
    for (const char* units : {"mm", "ft"}) {
      const FolderSnapshot before = snapshot_folder(dir);
      const testing::CommandResult r = testing::run_tessella("cluster " + testing::quoted(dir / name) +
                                                             " --types 1 --units " + units + " -o " +
                                                             testing::quoted(dir / "out"));
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.err, "tessella: error: " + (dir / name).string() + ": glTF is in metres by definition; --units " +
                           units + " does not apply (omit --units, or convert the file)\n");
      EXPECT_EQ(snapshot_difference(before, snapshot_folder(dir)), "");
    }
  }
}

// The run records the units the input was read in and keeps its coordinates as they are: the
// grid's 2 × 2 square has the diagonal 2√2 in its own units, metres for the GLB and millimetres
// for the OBJ read with --units mm (a conversion to metres would give 2√2 / 1000).
TEST(GltfUnits, metres_given_or_implied_are_accepted_and_other_formats_keep_their_units) {
  const fs::path dir = testing::fresh_temp_dir("gltf_units_accepted");
  write_file(dir / "grid.glb", grid_glb());
  write_file(dir / "grid.obj", grid_obj());
  const double grid_diagonal = 2.0 * std::sqrt(2.0);
  const double printed_exactly = 1e-12;  // the diagonal goes through JSON at full precision
  struct Accepted {
    std::string arguments, units;
  };
  for (const Accepted& accepted : {Accepted{"grid.glb --units m", "m"}, Accepted{"grid.glb", "m"},
                                   Accepted{"grid.obj --units mm", "mm"}}) {
    SCOPED_TRACE(accepted.arguments);
    const testing::CommandResult r = testing::run_tessella("cluster " + testing::quoted(dir) + "/" +
                                                           accepted.arguments + " --types 1 --quiet -o " +
                                                           testing::quoted(dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json run = nlohmann::json::parse(testing::read_file(dir / "out" / "rationalization.json"));
    EXPECT_EQ(run["input"]["units"], accepted.units);
    EXPECT_EQ(run["tolerance"]["units"], accepted.units);
    EXPECT_NEAR(run["input"]["diagonal"].get<double>(), grid_diagonal, printed_exactly);
    fs::remove_all(dir / "out");
  }
}

}  // namespace
}  // namespace tessella
