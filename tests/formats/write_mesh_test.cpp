#include "formats/write_mesh.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "formats/read_mesh.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::fresh_temp_dir;
using testing::read_bytes;

bool only_file_is(const fs::path& dir, const std::string& name) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++count;
    if (entry.path().filename() != name) return false;
  }
  return count == 1;
}

TEST(WriteMesh, obj_text_is_full_precision_and_one_based) {
  const auto dir = fresh_temp_dir("WriteMesh.obj_text");
  Mesh mesh;
  mesh.V.resize(3, 3);
  mesh.V << 0.1, 1.0 / 3.0, -2e-300, 1e300, 0, 5, 0, 1, 0;
  mesh.F.resize(1, 3);
  mesh.F << 0, 1, 2;
  write_obj((dir / "m.obj").string(), mesh);
  const std::string text = read_bytes(dir / "m.obj");
  EXPECT_NE(text.find("v 0.10000000000000001 0.33333333333333331 -2.0000000000000001e-300\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nf 1 2 3\n"), std::string::npos) << text;
  const Mesh back = read_mesh((dir / "m.obj").string());
  EXPECT_TRUE(back.V == mesh.V);
  EXPECT_TRUE(only_file_is(dir, "m.obj"));
}

// An independent decoder of the binary PLY layout write_ply promises (doubles, uchar/int lists,
// optional uchar colours), to check the exact bytes rather than what OpenMesh keeps of them.
struct DecodedPly {
  Mesh mesh;
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> colours;
};

DecodedPly decode_ply(const std::string& bytes, bool with_colours) {
  const std::string end = "end_header\n";
  std::size_t at = bytes.find(end);
  EXPECT_NE(at, std::string::npos);
  const std::string header = bytes.substr(0, at);
  at += end.size();
  auto count = [&](const std::string& element) {
    const std::size_t p = header.find("element " + element + " ");
    return std::stoi(header.substr(p + element.size() + 9));
  };
  DecodedPly out;
  const int nv = count("vertex"), nf = count("face");
  out.mesh.V.resize(nv, 3);
  out.mesh.F.resize(nf, 3);
  out.colours.resize(with_colours ? nf : 0, 3);
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k, at += 8) std::memcpy(&out.mesh.V(v, k), bytes.data() + at, 8);
  for (int f = 0; f < nf; ++f) {
    EXPECT_EQ(static_cast<unsigned char>(bytes[at]), 3);
    ++at;
    for (int k = 0; k < 3; ++k, at += 4) {
      std::int32_t i;
      std::memcpy(&i, bytes.data() + at, 4);
      out.mesh.F(f, k) = i;
    }
    if (with_colours)
      for (int k = 0; k < 3; ++k) out.colours(f, k) = static_cast<unsigned char>(bytes[at++]);
  }
  EXPECT_EQ(at, bytes.size());
  return out;
}

TEST(WriteMesh, ply_is_binary_little_endian_doubles_with_optional_face_colours) {
  const auto dir = fresh_temp_dir("WriteMesh.ply");
  const Mesh mesh = testing::wavy_grid(6);
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> colours(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    colours.row(f) << static_cast<unsigned char>(f), static_cast<unsigned char>(255 - f), 7;
  write_ply((dir / "plain.ply").string(), mesh);
  write_ply((dir / "coloured.ply").string(), mesh, colours);

  const std::string plain = read_bytes(dir / "plain.ply");
  EXPECT_EQ(plain.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(plain.find("property double x\n"), std::string::npos);
  const DecodedPly decoded = decode_ply(plain, false);
  EXPECT_TRUE(decoded.mesh.V == mesh.V);  // doubles: exact
  EXPECT_TRUE(decoded.mesh.F == mesh.F);

  const DecodedPly coloured = decode_ply(read_bytes(dir / "coloured.ply"), true);
  EXPECT_TRUE(coloured.mesh.V == mesh.V);
  EXPECT_TRUE(coloured.colours == colours);
  // And OpenMesh (through read_mesh) reads both, at its float precision.
  for (const char* name : {"plain.ply", "coloured.ply"}) {
    const Mesh back = read_mesh((dir / name).string());
    EXPECT_TRUE(back.F == mesh.F) << name;
    EXPECT_TRUE(back.V == testing::rounded_to_float(mesh).V) << name;
  }
}

TEST(WriteMesh, write_mesh_chooses_by_extension_and_refuses_others) {
  const auto dir = fresh_temp_dir("WriteMesh.by_extension");
  const Mesh mesh = testing::wavy_grid(3);
  write_mesh((dir / "a.OBJ").string(), mesh);
  write_mesh((dir / "b.ply").string(), mesh);
  EXPECT_EQ(read_bytes(dir / "a.OBJ").rfind("# tessella", 0), 0u);
  EXPECT_EQ(read_bytes(dir / "b.ply").rfind("ply\n", 0), 0u);
  EXPECT_THROW(write_mesh((dir / "c.stl").string(), mesh), InvalidInput);
  EXPECT_THROW(write_mesh((dir / "noext").string(), mesh), InvalidInput);
  EXPECT_FALSE(fs::exists(dir / "c.stl"));
}

TEST(WriteMesh, bad_targets_are_io_errors_and_leave_nothing) {
  const auto dir = fresh_temp_dir("WriteMesh.bad_targets");
  const Mesh mesh = testing::wavy_grid(3);
  EXPECT_THROW(write_obj((dir / "missing" / "m.obj").string(), mesh), IoError);
  fs::create_directory(dir / "folder.obj");
  EXPECT_THROW(write_obj((dir / "folder.obj").string(), mesh), IoError);
  EXPECT_TRUE(only_file_is(dir, "folder.obj"));
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> too_few(1, 3);
  EXPECT_THROW(write_ply((dir / "c.ply").string(), mesh, too_few), InvalidInput);
  Mesh broken = mesh;
  broken.F(0, 0) = 99;
  EXPECT_THROW(write_obj((dir / "b.obj").string(), broken), InvalidInput);
  EXPECT_TRUE(only_file_is(dir, "folder.obj"));
}

}  // namespace
}  // namespace tessella
