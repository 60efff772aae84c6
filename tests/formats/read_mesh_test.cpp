#include "formats/read_mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <tuple>
#include <Eigen/Geometry>

#include "core/errors.h"
#include "formats/write_mesh.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::rounded_to_float;
using testing::source_dir;
using testing::wavy_grid;

// Exact equality: a round trip through a format must give back the very same numbers (at the
// format's precision, which the caller applies to `expected`).
void expect_same_mesh(const Mesh& actual, const Mesh& expected) {
  ASSERT_EQ(actual.V.rows(), expected.V.rows());
  ASSERT_EQ(actual.F.rows(), expected.F.rows());
  EXPECT_TRUE(actual.V == expected.V)
      << "max difference " << (actual.V - expected.V).cwiseAbs().maxCoeff();
  EXPECT_TRUE(actual.F == expected.F);
}

// STL is a face soup: readers merge corners by position, so vertices come in order of first
// appearance in the facets. This builds that renumbering of a mesh.
Mesh in_first_appearance_order(const Mesh& mesh) {
  std::map<std::tuple<double, double, double>, int> index_of;
  Mesh out;
  out.F.resize(mesh.F.rows(), 3);
  std::vector<Eigen::RowVector3d> positions;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::RowVector3d p = mesh.V.row(mesh.F(f, k));
      const auto [it, inserted] = index_of.emplace(std::make_tuple(p.x(), p.y(), p.z()),
                                                   static_cast<int>(positions.size()));
      if (inserted) positions.push_back(p);
      out.F(f, k) = it->second;
    }
  out.V.resize(static_cast<Eigen::Index>(positions.size()), 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    out.V.row(static_cast<Eigen::Index>(i)) = positions[i];
  return out;
}

TEST(ReadMesh, obj_round_trip_is_exact_in_double_precision) {
  const auto dir = fresh_temp_dir("ReadMesh.obj_round_trip");
  const Mesh mesh = wavy_grid(12);
  write_obj((dir / "grid.obj").string(), mesh);
  expect_same_mesh(read_mesh((dir / "grid.obj").string()), mesh);
}

TEST(ReadMesh, binary_ply_written_by_write_ply_round_trips_at_float_precision) {
  // OpenMesh's PLY reader stores positions as float, even from double properties.
  const auto dir = fresh_temp_dir("ReadMesh.ply_round_trip");
  const Mesh mesh = wavy_grid(9);
  write_ply((dir / "grid.ply").string(), mesh);
  expect_same_mesh(read_mesh((dir / "grid.ply").string()), rounded_to_float(mesh));
}

TEST(ReadMesh, ascii_and_big_endian_ply_round_trip_at_float_precision) {
  const auto dir = fresh_temp_dir("ReadMesh.ply_variants");
  const Mesh mesh = wavy_grid(7, 3);
  testing::write_ascii_ply(dir / "ascii.ply", mesh);
  testing::write_binary_float_ply(dir / "big.ply", mesh, true);
  testing::write_binary_float_ply(dir / "little.ply", mesh, false);
  for (const char* name : {"ascii.ply", "big.ply", "little.ply"}) {
    SCOPED_TRACE(name);
    expect_same_mesh(read_mesh((dir / name).string()), rounded_to_float(mesh));
  }
}

TEST(ReadMesh, off_round_trip_at_float_precision) {
  const auto dir = fresh_temp_dir("ReadMesh.off_round_trip");
  const Mesh mesh = wavy_grid(8, 5);
  testing::write_ascii_off(dir / "grid.off", mesh);
  expect_same_mesh(read_mesh((dir / "grid.off").string()), rounded_to_float(mesh));
}

TEST(ReadMesh, stl_binary_and_ascii_round_trip_with_merged_corners) {
  const auto dir = fresh_temp_dir("ReadMesh.stl_round_trip");
  const Mesh mesh = wavy_grid(10, 7);
  testing::write_binary_stl(dir / "binary.stl", mesh);
  testing::write_ascii_stl(dir / "ascii.stl", mesh);
  const Mesh expected = in_first_appearance_order(rounded_to_float(mesh));
  ASSERT_EQ(expected.V.rows(), mesh.V.rows());  // every grid vertex is used, all distinct
  for (const char* name : {"binary.stl", "ascii.stl"}) {
    SCOPED_TRACE(name);
    expect_same_mesh(read_mesh((dir / name).string()), expected);
  }
}

TEST(ReadMesh, extension_is_case_insensitive) {
  const auto dir = fresh_temp_dir("ReadMesh.extension_case");
  const Mesh mesh = wavy_grid(4);
  testing::write_ascii_off(dir / "grid.OFF", mesh);
  testing::write_binary_stl(dir / "grid.STL", mesh);
  write_obj((dir / "grid.Obj").string(), mesh);
  EXPECT_EQ(read_mesh((dir / "grid.OFF").string()).F.rows(), mesh.F.rows());
  EXPECT_EQ(read_mesh((dir / "grid.STL").string()).F.rows(), mesh.F.rows());
  EXPECT_EQ(read_mesh((dir / "grid.Obj").string()).F.rows(), mesh.F.rows());
}

TEST(ReadMesh, polygons_are_rejected_or_triangulated_in_place) {
  const auto dir = fresh_temp_dir("ReadMesh.polygons");
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
      "f 1 2 3 4\nf 2 5 6\nf 2/1/1 5/2/2 6/3/3 3//4\n";
  testing::write_bytes(dir / "quads.obj", obj);
  try {
    read_mesh((dir / "quads.obj").string());
    FAIL() << "a quad must be rejected without triangulate";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "quads.obj").string() + ": face 0 (line 7) has 4 corners; use --triangulate");
  }
  const Mesh mesh = read_mesh((dir / "quads.obj").string(), {.triangulate = true});
  Eigen::MatrixX3i expected(5, 3);
  expected << 0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 4, 5, 1, 5, 2;
  EXPECT_TRUE(mesh.F == expected) << mesh.F;

  const std::string off = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0\n5 0 1 4 2 3\n3 0 1 2\n";
  testing::write_bytes(dir / "pentagon.off", off);
  EXPECT_THROW(read_mesh((dir / "pentagon.off").string()), InvalidInput);
  // The pentagon (0,0) (1,0) (2,2) (1,1) (0,1) is concave at (1,1): ear clipping, not a fan, gives
  // three triangles all facing +z whose areas add up to the pentagon's 1.5; then the triangle.
  const Mesh pentagon = read_mesh((dir / "pentagon.off").string(), {.triangulate = true});
  ASSERT_EQ(pentagon.F.rows(), 4);
  double area = 0.0;
  for (int f = 0; f < 3; ++f) {
    const Eigen::Vector3d a = pentagon.V.row(pentagon.F(f, 0)), b = pentagon.V.row(pentagon.F(f, 1)),
                          c = pentagon.V.row(pentagon.F(f, 2));
    EXPECT_GT((b - a).cross(c - a).z(), 0.0) << "triangle " << f << " is flipped";
    area += (b - a).cross(c - a).norm() / 2;
  }
  EXPECT_NEAR(area, 1.5, 1e-12);
  EXPECT_EQ(pentagon.F.row(3), Eigen::RowVector3i(0, 1, 2));
}

TEST(ReadMesh, obj_relative_indices_comments_and_other_statements) {
  const auto dir = fresh_temp_dir("ReadMesh.obj_statements");
  const std::string obj =
      "\xEF\xBB\xBF# a comment\r\nmtllib /dev/zero\r\no thing\r\nv 0 0 0 1\r\nv 1 0 0\r\n"
      "vt 0 0\nvn 0 0 1\nv 0 1 0 0.5 0.5 0.5 # coloured\ng part\nusemtl none\ns off\n"
      "f -3 -2 -1\nl 1 2\n";
  testing::write_bytes(dir / "statements.obj", obj);
  const Mesh mesh = read_mesh((dir / "statements.obj").string());
  ASSERT_EQ(mesh.V.rows(), 3);
  ASSERT_EQ(mesh.F.rows(), 1);
  EXPECT_EQ(mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.V.row(2), Eigen::RowVector3d(0, 1, 0));
}

// Real meshes (copied from the shared data set): counts from their headers, and a sample
// vertex and face compared with the file's text.
TEST(ReadMesh, real_meshes_keep_their_header_counts_and_order) {
  const auto data = source_dir() / "tests" / "data" / "io";
  const Mesh abbey = read_mesh((data / "neumunster_abbey_roof.ply").string());
  EXPECT_EQ(abbey.V.rows(), 1209);
  EXPECT_EQ(abbey.F.rows(), 2232);
  const Mesh manta = read_mesh((data / "manta_shell.ply").string());  // binary, double, quality
  EXPECT_EQ(manta.V.rows(), 2367);
  EXPECT_EQ(manta.F.rows(), 4566);
  const Mesh bunny = read_mesh((data / "bunny_7k.off").string());
  EXPECT_EQ(bunny.V.rows(), 3485);
  EXPECT_EQ(bunny.F.rows(), 6966);
  // The first vertex of bunny_7k.off is "-0.0260146 0.112578 0.0363871".
  EXPECT_EQ(bunny.V(0, 0), static_cast<double>(-0.0260146f));
  EXPECT_EQ(bunny.V(0, 1), static_cast<double>(0.112578f));
  EXPECT_EQ(bunny.V(0, 2), static_cast<double>(0.0363871f));

  const std::string quads = (data / "QUAD_botanic_garden_bubble.obj").string();
  EXPECT_THROW(read_mesh(quads), InvalidInput);
  const Mesh bubble = read_mesh(quads, {.triangulate = true});
  EXPECT_EQ(bubble.V.rows(), 1121);
  EXPECT_EQ(bubble.F.rows(), 2 * 1076);  // every face of this file is a quad
  EXPECT_EQ(bubble.V(0, 0), -11.5432);
}

}  // namespace
}  // namespace tessella
