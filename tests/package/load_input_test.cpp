#include "package/load_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "formats/write_mesh.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

// A flat 4 × 2 grid of unit squares in z = 0 (m), two counter-clockwise triangles per square.
Mesh grid() {
  Mesh mesh;
  mesh.V.resize(15, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 5; ++c) mesh.V.row(5 * r + c) << c, r, 0;
  mesh.F.resize(16, 3);
  int f = 0;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      const int a = 5 * r + c;
      mesh.F.row(f++) << a, a + 1, a + 6;
      mesh.F.row(f++) << a, a + 6, a + 5;
    }
  return mesh;
}

// The grid cut along x = 2: faces right of it use copies of the three vertices there, moved `gap`
// in x, so the cut is an open seam of 2 + 2 boundary edges.
Mesh cracked_grid(double gap) {
  Mesh mesh = grid();
  const int n = static_cast<int>(mesh.V.rows());
  mesh.V.conservativeResize(n + 3, 3);
  for (int r = 0; r < 3; ++r)
    mesh.V.row(n + r) = mesh.V.row(5 * r + 2) + Eigen::RowVector3d(gap, 0, 0);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    double x = 0;
    for (int k = 0; k < 3; ++k) x += mesh.V(mesh.F(f, k), 0) / 3.0;
    if (x < 2.0) continue;
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) % 5 == 2 && mesh.F(f, k) < n) mesh.F(f, k) = n + mesh.F(f, k) / 5;
  }
  return mesh;
}

TEST(LoadInput, an_open_seam_below_the_seam_gap_is_found_recorded_and_warned_not_refused) {
  const double gap = 0.001;  // 1 mm: far above the default weld (1e-6 of the 4.5 m diagonal)
  const LoadedInput input = prepare_input(cracked_grid(gap), "cracked", {});
  EXPECT_EQ(input.welded_vertices, 0);
  EXPECT_EQ(input.open_seam_edges, 4);
  EXPECT_NEAR(input.open_seam_gap, gap, 1e-12);
  ASSERT_FALSE(input.warnings.empty());
  EXPECT_EQ(
      input.warnings.back().rfind("warning: 4 boundary edges lie along another boundary edge", 0),
      0u)
      << input.warnings.back();
  // A seam gap below the crack: no seam.
  EXPECT_EQ(prepare_input(cracked_grid(gap), "cracked", {.seam_gap_mm = 0.5}).open_seam_edges, 0);
}

TEST(LoadInput, welding_within_the_gap_closes_the_seam_and_maps_every_file_vertex) {
  const Mesh cracked = cracked_grid(0.001);
  const LoadedInput input = prepare_input(cracked, "cracked", {.weld = "2mm"});
  EXPECT_EQ(input.welded_vertices, 3);
  EXPECT_EQ(input.open_seam_edges, 0);
  EXPECT_EQ(input.mesh.V.rows(), 15);
  ASSERT_EQ(input.vertex_of_file_vertex.size(), static_cast<size_t>(cracked.V.rows()));
  for (int v = 0; v < cracked.V.rows(); ++v)  // each file vertex lands within the weld distance
    EXPECT_LE((input.mesh.V.row(input.vertex_of_file_vertex[v]) - cracked.V.row(v)).norm(), 0.002);
  ASSERT_FALSE(input.warnings.empty());
  EXPECT_EQ(input.warnings[0], "welded 3 coincident vertices (within 0.002 m, --weld 2mm)");
}

TEST(LoadInput, a_bad_coordinate_names_the_path_and_the_files_own_vertex) {
  Mesh mesh = grid();
  mesh.V(7, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    prepare_input(mesh, "roof.obj", {});
    FAIL() << "accepted a NaN";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()).rfind("roof.obj: ", 0), 0u) << error.what();
    EXPECT_NE(std::string(error.what()).find("vertex 7"), std::string::npos) << error.what();
  }
}

TEST(LoadInput, a_file_reads_as_its_arrays_do_and_records_its_checksum_and_facts) {
  const auto dir = testing::fresh_temp_dir("load_input_file");
  const std::string path = (dir / "cracked.obj").string();
  write_mesh(path, cracked_grid(0.001));
  const LoadedInput from_file = load_input(path, {.units = "m"});
  const LoadedInput from_arrays = prepare_input(cracked_grid(0.001), path, {});
  EXPECT_EQ(from_file.mesh.V, from_arrays.mesh.V);
  EXPECT_EQ(from_file.mesh.F, from_arrays.mesh.F);
  EXPECT_EQ(from_file.open_seam_edges, 4);
  EXPECT_EQ(from_file.sha256.size(), 64u);
  const RunRecord info = make_run_info(from_file, "{}", {0.003, false});
  EXPECT_EQ(info.input_path, path);
  EXPECT_EQ(info.input_sha256, from_file.sha256);
  EXPECT_EQ(info.input_faces, 16);
  EXPECT_EQ(info.open_seam_edges, 4);
  EXPECT_EQ(info.input_warnings, from_file.warnings);
  EXPECT_NEAR(info.input_diagonal, std::sqrt(4.0 * 4.0 + 2.0 * 2.0), 1e-12);
  // glTF is metres by definition: another unit is refused before reading.
  EXPECT_THROW(load_input((dir / "x.glb").string(), {.units = "mm"}), InvalidInput);
}

}  // namespace
}  // namespace tessella
