// glTF/GLB files written by tinygltf (an independent writer) from known meshes and node
// hierarchies, read back through read_mesh.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>

#include "core/errors.h"
#include "formats/read_mesh.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;

// Transforms are applied in double to float-stored positions; compare to a few ulps of 10.
constexpr double kTransformTolerance = 1e-12;

void append(std::vector<unsigned char>& buffer, const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + size);
  while (buffer.size() % 4 != 0) buffer.push_back(0);
}

// Adds a mesh with one TRIANGLES primitive to `model`: float positions and indices of the
// given component type (or none, for a non-indexed primitive). Returns the mesh index.
int add_mesh(tinygltf::Model& model, const Mesh& mesh, int index_type) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  std::vector<unsigned char>& data = model.buffers[0].data;
  auto add_view = [&](const void* bytes, std::size_t size) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    append(data, bytes, size);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  };
  std::vector<float> xyz;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) xyz.push_back(static_cast<float>(mesh.V(v, k)));
  tinygltf::Accessor positions;
  positions.bufferView = add_view(xyz.data(), xyz.size() * sizeof(float));
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.type = TINYGLTF_TYPE_VEC3;
  positions.count = static_cast<std::size_t>(mesh.V.rows());
  const Eigen::Vector3f lo = mesh.V.colwise().minCoeff().cast<float>();
  const Eigen::Vector3f hi = mesh.V.colwise().maxCoeff().cast<float>();
  positions.minValues = {lo.x(), lo.y(), lo.z()};
  positions.maxValues = {hi.x(), hi.y(), hi.z()};
  model.accessors.push_back(positions);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = static_cast<int>(model.accessors.size()) - 1;
  if (index_type != 0) {
    std::vector<unsigned char> bytes;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = static_cast<std::uint32_t>(mesh.F(f, k));
        const std::size_t size = index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                                 : index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                                        : 4;
        const auto* p = reinterpret_cast<const unsigned char*>(&i);
        bytes.insert(bytes.end(), p, p + size);
      }
    tinygltf::Accessor indices;
    indices.bufferView = add_view(bytes.data(), bytes.size());
    indices.componentType = index_type;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = static_cast<std::size_t>(3 * mesh.F.rows());
    model.accessors.push_back(indices);
    primitive.indices = static_cast<int>(model.accessors.size()) - 1;
  }
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

tinygltf::Model empty_model() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "tessella test";
  model.scenes.emplace_back();
  model.defaultScene = 0;
  return model;
}

void save(const tinygltf::Model& model, const std::filesystem::path& path, bool binary,
          bool embed_buffers = true) {
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(
      writer.WriteGltfSceneToFile(&model, path.string(), true, embed_buffers, false, binary));
}

Eigen::Matrix4d trs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r,
                    const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

// glTF Y-up to tessella Z-up.
Eigen::RowVector3d z_up(const Eigen::Vector4d& p) { return {p.x(), -p.z(), p.y()}; }

Mesh float_mesh() { return testing::rounded_to_float(testing::wavy_grid(5)); }

// One node of `mesh` whose buffer is the file external.bin beside the glTF.
tinygltf::Model external_buffer_model(const Mesh& mesh) {
  tinygltf::Model model = empty_model();
  tinygltf::Node node;
  node.mesh = add_mesh(model, mesh, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  model.buffers[0].uri = "external.bin";
  model.nodes = {node};
  model.scenes[0].nodes = {0};
  return model;
}

TEST(ReadMeshGltf, glb_node_translation_rotation_scale_is_applied) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.trs");
  const Mesh mesh = float_mesh();
  tinygltf::Model model = empty_model();
  tinygltf::Node node;
  node.mesh = add_mesh(model, mesh, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  node.translation = {1.5, -2.0, 0.25};
  node.rotation = {rotation.x(), rotation.y(), rotation.z(), rotation.w()};
  node.scale = {2.0, 0.5, 3.0};
  model.nodes.push_back(node);
  model.scenes[0].nodes = {0};
  save(model, dir / "trs.glb", true);

  const Mesh read = read_mesh((dir / "trs.glb").string());
  ASSERT_EQ(read.V.rows(), mesh.V.rows());
  ASSERT_TRUE(read.F == mesh.F);
  const Eigen::Matrix4d world = trs({1.5, -2.0, 0.25}, rotation, {2.0, 0.5, 3.0});
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const Eigen::RowVector3d expected = z_up(world * mesh.V.row(v).transpose().homogeneous());
    EXPECT_LT((read.V.row(v) - expected).norm(), kTransformTolerance) << "vertex " << v;
  }
}

TEST(ReadMeshGltf, hand_checked_vertex_under_a_quarter_turn) {
  // (1,0,0) scaled by 2 → (2,0,0), turned 90° about glTF's z → (0,2,0), moved by (1,2,3)
  // → (1,4,3) in glTF, which is (1,−3,4) Z-up.
  const auto dir = fresh_temp_dir("ReadMeshGltf.hand_checked");
  Mesh mesh;
  mesh.V.resize(3, 3);
  mesh.V << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.F.resize(1, 3);
  mesh.F << 0, 1, 2;
  tinygltf::Model model = empty_model();
  tinygltf::Node node;
  node.mesh = add_mesh(model, mesh, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
  node.translation = {1, 2, 3};
  node.rotation = {0, 0, std::sqrt(0.5), std::sqrt(0.5)};
  node.scale = {2, 2, 2};
  model.nodes.push_back(node);
  model.scenes[0].nodes = {0};
  save(model, dir / "quarter.glb", true);
  const Mesh read = read_mesh((dir / "quarter.glb").string());
  EXPECT_LT((read.V.row(0) - Eigen::RowVector3d(1, -3, 4)).norm(), kTransformTolerance) << read.V;
}

TEST(ReadMeshGltf, nested_nodes_compose_matrix_and_trs_and_mirrors_flip_winding) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.nested");
  const Mesh mesh = float_mesh();
  tinygltf::Model model = empty_model();
  const int mesh_index = add_mesh(model, mesh, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  Eigen::Matrix4d parent = Eigen::Matrix4d::Identity();
  parent.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()).toRotationMatrix() * 1.5;
  parent.topRightCorner<3, 1>() = Eigen::Vector3d(10, 20, 30);
  tinygltf::Node root;  // node 0: a matrix, column-major
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) root.matrix.push_back(parent(row, column));
  root.children = {1};
  tinygltf::Node child;  // node 1: TRS, holds the mesh, and a grandchild
  child.translation = {0, 1, 0};
  child.scale = {1, 1, 2};
  child.mesh = mesh_index;
  child.children = {2};
  tinygltf::Node mirrored;  // node 2: mirrors x; the same mesh again
  mirrored.scale = {-1, 1, 1};
  mirrored.mesh = mesh_index;
  model.nodes = {root, child, mirrored};
  model.scenes[0].nodes = {0};
  save(model, dir / "nested.glb", true);

  const Mesh read = read_mesh((dir / "nested.glb").string());
  const Eigen::Index n = mesh.V.rows();
  ASSERT_EQ(read.V.rows(), 2 * n);
  ASSERT_EQ(read.F.rows(), 2 * mesh.F.rows());
  const Eigen::Matrix4d child_world =
      parent * trs({0, 1, 0}, Eigen::Quaterniond::Identity(), {1, 1, 2});
  const Eigen::Matrix4d mirrored_world =
      child_world * trs({0, 0, 0}, Eigen::Quaterniond::Identity(), {-1, 1, 1});
  for (Eigen::Index v = 0; v < n; ++v) {
    EXPECT_LT((read.V.row(v) - z_up(child_world * mesh.V.row(v).transpose().homogeneous())).norm(),
              kTransformTolerance);
    EXPECT_LT(
        (read.V.row(n + v) - z_up(mirrored_world * mesh.V.row(v).transpose().homogeneous())).norm(),
        kTransformTolerance);
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    EXPECT_EQ(read.F.row(f), mesh.F.row(f));
    // Mirrored instance: corners 1 and 2 swapped so the faces still point outward.
    const Eigen::Index g = mesh.F.rows() + f;
    EXPECT_EQ(read.F.row(g),
              Eigen::RowVector3i(n + mesh.F(f, 0), n + mesh.F(f, 2), n + mesh.F(f, 1)));
  }
}

TEST(ReadMeshGltf, split_vertices_are_welded_per_primitive_and_unindexed_primitives_read) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.weld");
  const Mesh mesh = float_mesh();
  // A face soup: three vertices per face, as exporters write meshes with per-face normals.
  Mesh soup;
  soup.V.resize(3 * mesh.F.rows(), 3);
  soup.F.resize(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      soup.V.row(3 * f + k) = mesh.V.row(mesh.F(f, k));
      soup.F(f, k) = static_cast<int>(3 * f + k);
    }
  tinygltf::Model model = empty_model();
  tinygltf::Node indexed, unindexed;
  indexed.mesh = add_mesh(model, soup, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  unindexed.mesh = add_mesh(model, soup, 0);
  model.nodes = {indexed, unindexed};
  model.scenes[0].nodes = {0, 1};
  save(model, dir / "soup.gltf", false);  // text glTF, buffers as data URIs

  const Mesh read = read_mesh((dir / "soup.gltf").string());
  // Welding within each primitive restores the grid's vertex count; the two primitives are not
  // welded to each other.
  const Mesh expected_one = [&] {
    // First-appearance order of the grid's vertices through its faces.
    std::vector<int> order(mesh.V.rows(), -1);
    Mesh out;
    out.V.resize(mesh.V.rows(), 3);
    out.F.resize(mesh.F.rows(), 3);
    int next = 0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        int& id = order[mesh.F(f, k)];
        if (id < 0) {
          id = next++;
          const Eigen::RowVector3d p = mesh.V.row(mesh.F(f, k));
          out.V.row(id) << p.x(), -p.z(), p.y();
        }
        out.F(f, k) = id;
      }
    return out;
  }();
  ASSERT_EQ(read.V.rows(), 2 * mesh.V.rows());
  ASSERT_EQ(read.F.rows(), 2 * mesh.F.rows());
  EXPECT_TRUE(read.V.topRows(mesh.V.rows()) == expected_one.V);
  EXPECT_TRUE(read.V.bottomRows(mesh.V.rows()) == expected_one.V);
  EXPECT_TRUE(read.F.topRows(mesh.F.rows()) == expected_one.F);
  EXPECT_TRUE((read.F.bottomRows(mesh.F.rows()).array() - mesh.V.rows()).matrix() ==
              expected_one.F);
}

TEST(ReadMeshGltf, text_gltf_with_an_external_buffer_file) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.external");
  const Mesh mesh = float_mesh();
  save(external_buffer_model(mesh), dir / "external.gltf", false, false);
  ASSERT_TRUE(std::filesystem::exists(dir / "external.bin"));
  const Mesh read = read_mesh((dir / "external.gltf").string());
  ASSERT_EQ(read.V.rows(), mesh.V.rows());
  EXPECT_TRUE(read.F == mesh.F);
  EXPECT_EQ(read.V(3, 0), mesh.V(3, 0));
  EXPECT_EQ(read.V(3, 1), -mesh.V(3, 2));
  EXPECT_EQ(read.V(3, 2), mesh.V(3, 1));

  std::filesystem::remove(dir / "external.bin");
  EXPECT_THROW(read_mesh((dir / "external.gltf").string()), InvalidInput);
}

// Issue 31: a URI is resolved with its symlinks followed before the folder check, so a link in the
// glTF's folder to a file or folder elsewhere is refused; a glTF reached through a linked folder
// still reads the buffer beside it.
TEST(ReadMeshGltf, buffers_reached_through_symlinks_that_leave_the_folder_are_refused) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.symlinks");
  const auto inside = dir / "model", outside = dir / "elsewhere";
  std::filesystem::create_directories(inside);
  std::filesystem::create_directories(outside / "sub");
  const Mesh mesh = float_mesh();
  save(external_buffer_model(mesh), outside / "roof.gltf", false, false);
  std::filesystem::copy_file(outside / "external.bin", outside / "sub" / "external.bin");
  ASSERT_EQ(read_mesh((outside / "roof.gltf").string()).F.rows(), mesh.F.rows());

  // The glTF in `inside`, its buffer a link to the one outside.
  std::filesystem::copy_file(outside / "roof.gltf", inside / "roof.gltf");
  std::filesystem::create_symlink(outside / "external.bin", inside / "external.bin");
  EXPECT_THROW(read_mesh((inside / "roof.gltf").string()), InvalidInput);

  // …or a linked folder: the URI "sub/external.bin" leads out through `sub`.
  std::filesystem::remove(inside / "external.bin");
  std::string text = testing::read_bytes(inside / "roof.gltf");
  const std::size_t at = text.find("\"external.bin\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"sub/external.bin\"");
  testing::write_bytes(inside / "roof.gltf", text);
  std::filesystem::create_directory_symlink(outside / "sub", inside / "sub");
  EXPECT_THROW(read_mesh((inside / "roof.gltf").string()), InvalidInput);

  // The glTF itself reached through a linked folder reads its own buffer.
  std::filesystem::create_directory_symlink(outside, dir / "link");
  EXPECT_EQ(read_mesh((dir / "link" / "roof.gltf").string()).F.rows(), mesh.F.rows());
}

TEST(ReadMeshGltf, only_the_default_scene_is_read) {
  const auto dir = fresh_temp_dir("ReadMeshGltf.default_scene");
  const Mesh mesh = float_mesh();
  tinygltf::Model model = empty_model();
  tinygltf::Node a, b;
  a.mesh = add_mesh(model, mesh, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  b.mesh = a.mesh;
  b.translation = {100, 0, 0};
  model.nodes = {a, b};
  model.scenes.resize(2);
  model.scenes[0].nodes = {0};
  model.scenes[1].nodes = {1};
  model.defaultScene = 1;
  save(model, dir / "scenes.glb", true);
  const Mesh read = read_mesh((dir / "scenes.glb").string());
  ASSERT_EQ(read.V.rows(), mesh.V.rows());
  EXPECT_EQ(read.V(0, 0), mesh.V(0, 0) + 100);
}

}  // namespace
}  // namespace tessella
