#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "examples/examples.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

// examples/obj/NAME.obj are written by scripts/export-examples for people who just want a file.
// They are read here with a minimal parser of our own (v and f records only), not with formats/,
// so that a stale or broken file is caught independently of the library's reader.
struct ObjContent {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;  ///< 0-based
};

ObjContent read_obj_minimally(const std::filesystem::path& path) {
  ObjContent content;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      fields >> p.x() >> p.y() >> p.z();
      content.vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string corner;
      while (fields >> corner) face.push_back(std::stoi(corner.substr(0, corner.find('/'))) - 1);
      content.faces.push_back(face);
    }
  }
  return content;
}

// Every built-in shape is shipped: a shape added without its file fails here, as does a stale file.
TEST(ShippedObj, every_shape_is_shipped_and_matches_its_generator) {
  for (const ExampleShape& shape : example_shapes()) {
    const std::filesystem::path path = testing::source_dir() / "examples" / "obj" / (shape.name + ".obj");
    ASSERT_TRUE(std::filesystem::is_regular_file(path)) << path << " is missing: run scripts/export-examples";
    const Mesh mesh = shape.make();
    const ObjContent obj = read_obj_minimally(path);
    ASSERT_EQ(static_cast<long long>(obj.faces.size()), mesh.F.rows()) << path;
    ASSERT_EQ(static_cast<long long>(obj.vertices.size()), mesh.V.rows()) << path;
    for (int f = 0; f < mesh.F.rows(); ++f) {
      ASSERT_EQ(obj.faces[f].size(), 3u) << path << " face " << f;
      for (int k = 0; k < 3; ++k) ASSERT_EQ(obj.faces[f][k], mesh.F(f, k)) << path << " face " << f;
    }
    // The OBJ writer prints full double precision; allow for a libm that rounds sin/cos differently.
    const double tolerance_m = 1e-9 * bounding_box_diagonal(mesh);
    for (int v = 0; v < mesh.V.rows(); ++v)
      ASSERT_LE((obj.vertices[v] - mesh.V.row(v).transpose()).norm(), tolerance_m) << path << " vertex " << v;
  }
}

}  // namespace
}  // namespace tessella
