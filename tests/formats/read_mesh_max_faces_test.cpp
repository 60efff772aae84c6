// read_mesh's max_faces (issue 8, --max-faces): refused from the header's count before anything is
// allocated (PLY, OFF, binary STL, glTF), by stopping once the count passes the limit (OBJ, ascii
// STL), and after triangulation; a file at the limit is read.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "formats/read_mesh.h"
#include "tests/support/invalid_input.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;
using testing::write_bytes;

std::string rejection(const fs::path& path, const ReadMeshOptions& options) {
  const std::string message = testing::invalid_input_message([&] { read_mesh(path.string(), options); });
  if (message.empty()) ADD_FAILURE() << "read " << path << " with max_faces " << options.max_faces;
  return message;
}

TEST(ReadMeshMaxFaces, every_format_refuses_one_face_too_many_and_reads_at_the_limit) {
  const fs::path dir = testing::fresh_temp_dir("ReadMeshMaxFaces.every_format");
  const std::pair<const char*, std::string> files[] = {
      {"grid.obj", grid_obj()},          {"grid_ascii.ply", grid_ascii_ply()}, {"grid_binary.ply", grid_binary_ply()},
      {"grid.off", grid_off()},          {"grid_ascii.stl", grid_ascii_stl()}, {"grid_binary.stl", grid_binary_stl()},
      {"grid.gltf", grid_gltf()},        {"grid.glb", grid_glb()}};
  for (const auto& [name, content] : files) {
    const fs::path path = dir / name;
    write_bytes(path, content);
    EXPECT_EQ(read_mesh(path.string(), {.max_faces = 8}).F.rows(), 8) << name;
    const std::string message = rejection(path, {.max_faces = 7});
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("than --max-faces 7"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // Header counts are quoted exactly; readers that count say where they stopped.
  EXPECT_EQ(rejection(dir / "grid_binary.ply", {.max_faces = 7}),
            (dir / "grid_binary.ply").string() + ": declares 8 faces, more than --max-faces 7");
  EXPECT_EQ(rejection(dir / "grid.obj", {.max_faces = 7}),
            (dir / "grid.obj").string() + ": line 17: more faces than --max-faces 7");  // 9 v lines, 8th face
}

TEST(ReadMeshMaxFaces, triangles_made_by_triangulation_count) {
  const fs::path path = testing::fresh_temp_dir("ReadMeshMaxFaces.triangulate") / "quads.obj";
  write_bytes(path, grid_obj_vertices() + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\n");
  EXPECT_EQ(read_mesh(path.string(), {.triangulate = true, .max_faces = 8}).F.rows(), 8);
  EXPECT_EQ(rejection(path, {.triangulate = true, .max_faces = 7}),
            path.string() + ": has 8 triangles after triangulation, more than --max-faces 7");
}

// A few hundred bytes that claim a billion faces: refused from the header alone, at once.
TEST(ReadMeshMaxFaces, a_header_claiming_a_billion_faces_fails_at_once) {
  const fs::path dir = testing::fresh_temp_dir("ReadMeshMaxFaces.billion");
  std::string stl(80, ' ');
  const std::uint32_t count = 1'000'000'000;
  for (int k = 0; k < 4; ++k) stl += static_cast<char>((count >> (8 * k)) & 0xff);
  stl += std::string(50, '\0');
  const std::pair<const char*, std::string> files[] = {
      {"billion.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1000000000\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"billion_binary.ply", binary_ply(3, 1'000'000'000, std::string(36, '\0'))},
      {"billion.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
      {"billion.stl", stl}};
  for (const auto& [name, content] : files) {
    const fs::path path = dir / name;
    write_bytes(path, content);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(rejection(path, {.max_faces = 5'000'000}),
              path.string() + ": declares 1000000000 faces, more than --max-faces 5000000");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0) << name;
  }
}

TEST(ReadMeshMaxFaces, ascii_stl_stops_counting_at_the_limit) {
  const fs::path path = testing::fresh_temp_dir("ReadMeshMaxFaces.ascii_stl") / "grid.stl";
  write_bytes(path, grid_ascii_stl());
  const std::string message = rejection(path, {.max_faces = 3});
  EXPECT_EQ(message.rfind(path.string() + ": line ", 0), 0u) << message;
  EXPECT_NE(message.find(": more facets than --max-faces 3"), std::string::npos) << message;
}

}  // namespace
}  // namespace tessella
