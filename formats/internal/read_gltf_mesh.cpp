#include "formats/internal/read_gltf_mesh.h"

#include <tiny_gltf.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/mesh_file_text.h"

namespace tessella::internal {

namespace {

// Larger accessors, and scenes that instance meshes into more than this, are refused before
// anything is allocated for them: a few kilobytes of JSON must not ask for gigabytes (validate_mesh
// refuses more than 5 million faces anyway).
constexpr std::size_t kMaxAccessorCount = std::size_t{1} << 24;
constexpr std::size_t kMaxSceneElements = std::size_t{1} << 23;
constexpr int kMaxJsonDepth = 64;
constexpr std::uintmax_t kMaxExternalBufferBytes = std::uintmax_t{1} << 31;

constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::uint32_t little_endian_u32(const char* p) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = (value << 8) | static_cast<unsigned char>(p[k]);
  return value;
}

// Filesystem access for external buffers and images: regular files only (never a FIFO, a device
// or a folder named by a URI), bounded in size, no path expansion, and no writing. `folder` (the
// glTF's own, with every symlink resolved) is the only place looked in: tinygltf would also try
// the working directory. The path is resolved too, so a symlinked file or folder under the glTF's
// folder that points elsewhere is refused like a `..` that climbs out.
bool is_inside(const std::string& path, const std::string& folder) {
  std::error_code error;
  const std::string resolved = std::filesystem::canonical(path, error).string();
  return !error && resolved.size() > folder.size() && resolved.compare(0, folder.size(), folder) == 0 &&
         (folder.back() == '/' || resolved[folder.size()] == '/');
}
bool file_exists(const std::string& path, void* folder) {
  std::error_code error;
  return is_inside(path, *static_cast<const std::string*>(folder)) && std::filesystem::is_regular_file(path, error);
}
std::string expand_file_path(const std::string& path, void*) { return path; }
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* folder) {
  std::error_code error;
  if (!is_inside(path, *static_cast<const std::string*>(folder))) {
    if (err) *err = "outside the glTF's folder: " + path;
    return false;
  }
  if (!std::filesystem::is_regular_file(path, error)) {
    if (err) *err = "not a regular file: " + path;
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size > kMaxExternalBufferBytes) {
    if (err) *err = "cannot read or too large: " + path;
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  if (size > 0) in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (!in) {
    if (err) *err = "cannot read " + path;
    return false;
  }
  return true;
}
bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err = "writing is disabled";
  return false;
}
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Why an external URI (glTF 2.0 §3.3: RFC 3986, relative to the glTF file) may not be read, or
// empty: a path must stay inside the glTF's folder. Absolute paths, other schemes (file:, http:)
// and `..` that climbs out are refused, also when percent-encoded, since a reader that decodes
// them would follow them.
std::string uri_problem(const std::string& uri) {
  std::string path;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 && hex_digit(uri[i + 2]) >= 0) {
      path += static_cast<char>(16 * hex_digit(uri[i + 1]) + hex_digit(uri[i + 2]));
      i += 2;
    } else {
      path += uri[i] == '\\' ? '/' : uri[i];
    }
  }
  if (!path.empty() && path[0] == '/') return "is an absolute path";
  const std::size_t colon = path.find(':'), slash = path.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
    return "names a scheme or drive ('" + path.substr(0, colon + 1) + "'); only relative paths and data: URIs are read";
  int depth = 0;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    const std::string part = path.substr(begin, end - begin);
    if (part == "..") {
      if (--depth < 0) return "leaves the glTF's folder";
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    begin = end + 1;
  }
  return "";
}

// Images are not geometry: accept them undecoded.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
  return true;
}

class GltfReader {
 public:
  GltfReader(const std::string& path, std::string_view bytes, bool is_binary, long long max_faces)
      : path_(path), bytes_(bytes), is_binary_(is_binary), max_faces_(max_faces) {}

  Mesh read() {
    std::string_view json = bytes_;
    if (is_binary_) json = check_glb_layout();
    check_json_depth(json);
    check_uris(json);
    load();
    return extract();
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw_bad_file(path_, problem); }

  // The GLB container: 12-byte header, then chunks of (length, type, data), JSON first.
  std::string_view check_glb_layout() const {
    const std::size_t size = bytes_.size();
    if (size < 12) fail("too short for a GLB file (" + std::to_string(size) + " bytes)");
    if (bytes_.substr(0, 4) != "glTF") fail("not a GLB file (no 'glTF' magic)");
    const std::uint32_t version = little_endian_u32(bytes_.data() + 4);
    if (version != 2)
      fail("GLB version " + std::to_string(version) + "; only glTF 2.0 is supported");
    const std::uint32_t length = little_endian_u32(bytes_.data() + 8);
    if (length > size)
      fail("truncated: the GLB header says " + std::to_string(length) + " bytes, the file has " +
           std::to_string(size));
    if (length < size)
      fail("the GLB header says " + std::to_string(length) + " bytes but the file has " +
           std::to_string(size));
    std::size_t at = 12;
    std::string_view json;
    int chunk = 0;
    while (at < size) {
      if (size - at < 8) fail("truncated GLB: chunk " + std::to_string(chunk) + " has no header");
      const std::uint32_t chunk_length = little_endian_u32(bytes_.data() + at);
      const std::uint32_t chunk_type = little_endian_u32(bytes_.data() + at + 4);
      if (chunk_length > size - at - 8)
        fail("truncated GLB: chunk " + std::to_string(chunk) + " claims " +
             std::to_string(chunk_length) + " bytes, " + std::to_string(size - at - 8) + " remain");
      if (chunk == 0) {
        if (chunk_type != kChunkJson) fail("the first GLB chunk is not JSON");
        if (chunk_length == 0) fail("the GLB JSON chunk is empty");
        json = bytes_.substr(at + 8, chunk_length);
      } else if (chunk == 1 && chunk_type != kChunkBin) {
        fail("the second GLB chunk is not BIN");
      }
      at += 8 + std::size_t{chunk_length};
      ++chunk;
    }
    if (chunk == 0) fail("the GLB file has no JSON chunk");
    return json;
  }

  // nlohmann::json parses iteratively but destroys recursively; bound the nesting first.
  void check_json_depth(std::string_view json) const {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
      const char c = json[i];
      if (in_string) {
        if (c == '\\')
          ++i;
        else if (c == '"')
          in_string = false;
        continue;
      }
      if (c == '"') {
        in_string = true;
      } else if (c == '[' || c == '{') {
        if (++depth > kMaxJsonDepth)
          fail("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      } else if (c == ']' || c == '}') {
        --depth;
      }
    }
  }

  // Buffer and image URIs are checked before tinygltf follows any (one line naming the URI);
  // the file callbacks enforce the same folder again.
  void check_uris(std::string_view json) const {
    const nlohmann::json document = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (!document.is_object()) return;  // tinygltf reports the parse error
    for (const char* list : {"buffers", "images"}) {
      if (!document.contains(list) || !document[list].is_array()) continue;
      for (std::size_t i = 0; i < document[list].size(); ++i) {
        const nlohmann::json& entry = document[list][i];
        if (!entry.is_object() || !entry.contains("uri") || !entry["uri"].is_string()) continue;
        const std::string uri = entry["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) continue;
        if (const std::string problem = uri_problem(uri); !problem.empty())
          fail(std::string(list) + "[" + std::to_string(i) + "] URI " + shown(uri) + " " + problem +
               "; external files must lie in the glTF's folder");
      }
    }
  }

  void load() {
    tinygltf::TinyGLTF loader;
    std::error_code error;
    const std::string base_dir =
        std::filesystem::weakly_canonical(std::filesystem::absolute(path_, error).parent_path(), error).string();
    loader.SetFsCallbacks({&file_exists, &expand_file_path, &read_whole_file, &write_whole_file,
                           const_cast<std::string*>(&base_dir)});
    loader.SetImageLoader(&ignore_image, nullptr);
    std::string err, warn;
    bool ok = false;
    try {
      if (is_binary_)
        ok = loader.LoadBinaryFromMemory(&model_, &err, &warn,
                                         reinterpret_cast<const unsigned char*>(bytes_.data()),
                                         static_cast<unsigned int>(bytes_.size()), base_dir);
      else
        ok = loader.LoadASCIIFromString(&model_, &err, &warn, bytes_.data(),
                                        static_cast<unsigned int>(bytes_.size()), base_dir);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      // tinygltf's JSON library may throw; it is a parse failure like any other.
      fail("glTF: " + one_line_excerpt(e.what()));
    }
    if (!ok) {
      std::string first = one_line_excerpt(err.substr(0, err.find('\n')));
      if (first.empty()) first = "tinygltf could not parse the file";
      fail("glTF: " + first);
    }
  }

  Mesh extract() {
    for (const std::string& extension : model_.extensionsRequired)
      if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression" ||
          extension == "KHR_mesh_quantization")
        fail("requires the glTF extension " + extension + ", which tessella does not read");
    if (model_.scenes.empty()) fail("the glTF file has no scene");
    int scene = model_.defaultScene < 0 ? 0 : model_.defaultScene;
    if (scene >= static_cast<int>(model_.scenes.size()))
      fail("the default scene " + std::to_string(scene) + " does not exist");

    // Depth-first, children in order, with an explicit stack: a long chain of nodes must not
    // exhaust the call stack, and a node seen twice (a cycle or a shared child) is an error.
    struct Visit {
      int node;
      Eigen::Matrix4d parent;
    };
    std::vector<char> seen(model_.nodes.size(), 0);
    std::vector<Visit> stack;
    struct Instance {
      int mesh;
      Eigen::Matrix4d world;
    };
    std::vector<Instance> instances;  // in scene order
    const auto& roots = model_.scenes[scene].nodes;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
      stack.push_back({*it, Eigen::Matrix4d::Identity()});
    while (!stack.empty()) {
      const Visit visit = stack.back();
      stack.pop_back();
      if (visit.node < 0 || visit.node >= static_cast<int>(model_.nodes.size()))
        fail("node index " + std::to_string(visit.node) + " does not exist");
      if (seen[visit.node])
        fail("node " + std::to_string(visit.node) + " appears twice in the scene");
      seen[visit.node] = 1;
      const tinygltf::Node& node = model_.nodes[visit.node];
      const Eigen::Matrix4d world = visit.parent * local_matrix(node, visit.node);
      if (node.mesh >= 0) {
        if (node.mesh >= static_cast<int>(model_.meshes.size()))
          fail("node " + std::to_string(visit.node) + " refers to mesh " +
               std::to_string(node.mesh) + ", which does not exist");
        instances.push_back({node.mesh, world});
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
        stack.push_back({*it, world});
    }
    // Size the scene before building it: instancing lets a small file describe a huge one.
    std::size_t vertex_total = 0, triangle_total = 0;
    for (const Instance& instance : instances)
      for (std::size_t p = 0; p < model_.meshes[instance.mesh].primitives.size(); ++p)
        if (const WeldedPrimitive* welded = welded_primitive(instance.mesh, p)) {
          vertex_total += welded->positions.size();
          triangle_total += welded->triangles.size();
          if (static_cast<unsigned long long>(triangle_total) > static_cast<unsigned long long>(max_faces_))
            fail("the scene has more triangles than --max-faces " + std::to_string(max_faces_) +
                 " (instances included)");
          if (vertex_total > kMaxSceneElements || triangle_total > kMaxSceneElements)
            fail("the scene has more than " + std::to_string(kMaxSceneElements) +
                 " vertices or triangles");
        }
    positions_.reserve(vertex_total);
    faces_.reserve(triangle_total);
    for (const Instance& instance : instances) add_mesh(instance.mesh, instance.world);
    if (faces_.empty()) fail("no triangles in the default scene");
    Mesh mesh;
    mesh.V.resize(static_cast<Eigen::Index>(positions_.size()), 3);
    for (std::size_t i = 0; i < positions_.size(); ++i)
      mesh.V.row(static_cast<Eigen::Index>(i)) = positions_[i];
    mesh.F.resize(static_cast<Eigen::Index>(faces_.size()), 3);
    for (std::size_t f = 0; f < faces_.size(); ++f)
      mesh.F.row(static_cast<Eigen::Index>(f)) << faces_[f][0], faces_[f][1], faces_[f][2];
    return mesh;
  }

  Eigen::Matrix4d local_matrix(const tinygltf::Node& node, int index) const {
    const std::string where = "node " + std::to_string(index);
    auto check_finite = [&](const std::vector<double>& values, const char* what) {
      for (const double v : values)
        if (!std::isfinite(v)) fail(where + " has a non-finite " + what);
    };
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) fail(where + ": a matrix needs 16 numbers");
      check_finite(node.matrix, "matrix");
      for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) m(row, column) = node.matrix[4 * column + row];
      return m;
    }
    Eigen::Vector3d translation = Eigen::Vector3d::Zero(), scale = Eigen::Vector3d::Ones();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    if (!node.translation.empty()) {
      if (node.translation.size() != 3) fail(where + ": a translation needs 3 numbers");
      check_finite(node.translation, "translation");
      translation = {node.translation[0], node.translation[1], node.translation[2]};
    }
    if (!node.rotation.empty()) {
      if (node.rotation.size() != 4) fail(where + ": a rotation needs 4 numbers");
      check_finite(node.rotation, "rotation");
      // glTF stores the quaternion as x, y, z, w.
      rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1],
                                    node.rotation[2]);
      if (rotation.norm() == 0.0) fail(where + " has a zero rotation quaternion");
      rotation.normalize();
    }
    if (!node.scale.empty()) {
      if (node.scale.size() != 3) fail(where + ": a scale needs 3 numbers");
      check_finite(node.scale, "scale");
      scale = {node.scale[0], node.scale[1], node.scale[2]};
    }
    m.topLeftCorner<3, 3>() = rotation.toRotationMatrix() * scale.asDiagonal();
    m.topRightCorner<3, 1>() = translation;
    return m;
  }

  // A triangle primitive read once, however many nodes instance it: its welded positions as
  // stored, and its triangles in indices of those.
  struct WeldedPrimitive {
    std::vector<Eigen::Vector3d> positions;
    std::vector<std::array<int, 3>> triangles;
  };

  void add_mesh(int mesh_index, const Eigen::Matrix4d& world) {
    // glTF turns the front face over when the transform mirrors; keep faces pointing outward.
    const bool mirrors = world.topLeftCorner<3, 3>().determinant() < 0.0;
    for (std::size_t p = 0; p < model_.meshes[mesh_index].primitives.size(); ++p) {
      const WeldedPrimitive* welded = welded_primitive(mesh_index, p);
      if (!welded) continue;
      const int base = static_cast<int>(positions_.size());
      for (const Eigen::Vector3d& stored : welded->positions) {
        const Eigen::Vector4d q = world * stored.homogeneous();
        // glTF is Y-up, tessella Z-up: (x, y, z)_glTF = (x, z, -y)_tessella.
        positions_.emplace_back(q.x(), -q.z(), q.y());
      }
      for (const std::array<int, 3>& t : welded->triangles)
        faces_.push_back(mirrors ? std::array<int, 3>{base + t[0], base + t[2], base + t[1]}
                                 : std::array<int, 3>{base + t[0], base + t[1], base + t[2]});
    }
  }

  // nullptr for primitives that are not triangles (points, lines, strips, fans).
  const WeldedPrimitive* welded_primitive(int mesh_index, std::size_t p) {
    const tinygltf::Primitive& primitive = model_.meshes[mesh_index].primitives[p];
    if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) return nullptr;
    const auto cached = welded_.find({mesh_index, p});
    if (cached != welded_.end()) return &cached->second;
    const std::string where =
        "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p);
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail(where + " has no POSITION attribute");
    const std::vector<double> xyz = read_accessor(position->second, where + " POSITION", true);
    const std::size_t vertex_count = xyz.size() / 3;
    std::vector<double> indices;
    if (primitive.indices >= 0) {
      indices = read_accessor(primitive.indices, where + " indices", false);
    } else {
      indices.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) indices[i] = static_cast<double>(i);
    }
    if (indices.size() % 3 != 0)
      fail(where + " has " + std::to_string(indices.size()) + " indices, not a multiple of 3");
    for (std::size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= static_cast<double>(vertex_count))
        fail(where + ": index " + std::to_string(static_cast<long long>(indices[i])) +
             " is out of range (" + std::to_string(vertex_count) + " vertices)");

    // Weld vertices whose stored positions are equal (exporters split them at normal and UV
    // seams), keeping the order of first appearance.
    WeldedPrimitive out;
    std::vector<int> welded(vertex_count);
    std::unordered_map<std::array<std::uint32_t, 3>, int, KeyHash> first_of;
    first_of.reserve(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v) {
      std::array<std::uint32_t, 3> key;
      for (int k = 0; k < 3; ++k) {
        float value = static_cast<float>(xyz[3 * v + k]);
        if (value == 0.0f) value = 0.0f;  // -0 and +0 are the same position
        std::memcpy(&key[k], &value, sizeof value);
      }
      const auto [it, inserted] = first_of.emplace(key, static_cast<int>(out.positions.size()));
      if (inserted) out.positions.emplace_back(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
      welded[v] = it->second;
    }
    out.triangles.reserve(indices.size() / 3);
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
      out.triangles.push_back({welded[static_cast<std::size_t>(indices[t])],
                               welded[static_cast<std::size_t>(indices[t + 1])],
                               welded[static_cast<std::size_t>(indices[t + 2])]});
    return &welded_.emplace(std::make_pair(mesh_index, p), std::move(out)).first->second;
  }

  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& key) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const std::uint32_t k : key) h = (h ^ k) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };

  // An accessor's elements as doubles (3 per element for positions, 1 for indices), every offset
  // and length checked against its buffer view and buffer; sparse substitution applied.
  std::vector<double> read_accessor(int index, const std::string& what, bool is_position) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      fail(what + " refers to accessor " + std::to_string(index) + ", which does not exist");
    const tinygltf::Accessor& accessor = model_.accessors[index];
    const std::string where = what + " (accessor " + std::to_string(index) + ")";
    const int components = is_position ? 3 : 1;
    if (is_position) {
      if (accessor.type != TINYGLTF_TYPE_VEC3) fail(where + " is not VEC3");
      if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(where + " is not FLOAT");
    } else {
      if (accessor.type != TINYGLTF_TYPE_SCALAR) fail(where + " is not SCALAR");
      if (component_size(accessor.componentType) == 0 ||
          accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(where + " has a non-integer component type " + std::to_string(accessor.componentType));
    }
    if (accessor.count > kMaxAccessorCount)
      fail(where + " has " + std::to_string(accessor.count) + " elements, more than " +
           std::to_string(kMaxAccessorCount));
    const int size = component_size(accessor.componentType);
    const std::size_t element_size = static_cast<std::size_t>(size) * components;
    if (accessor.bufferView < 0) {
      // No buffer view means zeros, which only sparse substitution makes useful; bound the zeros
      // by the sparse data actually present.
      if (!accessor.sparse.isSparse) fail(where + " has no data (no bufferView)");
      if (accessor.count >
          std::max<std::size_t>(65536, 64 * std::size_t(std::max(0, accessor.sparse.count))))
        fail(where + " has " + std::to_string(accessor.count) + " elements but almost no data");
    }
    std::vector<double> values(accessor.count * components, 0.0);
    if (accessor.bufferView >= 0) {
      const std::string_view view = buffer_view(accessor.bufferView, where);
      const tinygltf::BufferView& bv = model_.bufferViews[accessor.bufferView];
      const std::size_t stride = bv.byteStride == 0 ? element_size : bv.byteStride;
      if (stride < element_size) fail(where + ": byteStride is smaller than an element");
      if (accessor.count > 0) {
        const std::uint64_t needed = std::uint64_t{accessor.byteOffset} +
                                     std::uint64_t{stride} * (accessor.count - 1) + element_size;
        if (accessor.byteOffset > view.size() || needed > view.size())
          fail(where + " reaches past the end of buffer view " +
               std::to_string(accessor.bufferView));
      }
      for (std::size_t i = 0; i < accessor.count; ++i)
        for (int k = 0; k < components; ++k)
          values[i * components + k] = component(
              view.data() + accessor.byteOffset + i * stride + static_cast<std::size_t>(k) * size,
              accessor.componentType, where);
    }
    if (accessor.sparse.isSparse) apply_sparse(accessor, components, values, where);
    return values;
  }

  void apply_sparse(const tinygltf::Accessor& accessor, int components, std::vector<double>& values,
                    const std::string& where) const {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 0 || static_cast<std::size_t>(sparse.count) > accessor.count)
      fail(where + ": bad sparse count " + std::to_string(sparse.count));
    const int index_type = sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(where + ": bad sparse index component type");
    const std::size_t count = static_cast<std::size_t>(sparse.count);
    const std::size_t index_size = component_size(index_type);
    const std::size_t value_size = static_cast<std::size_t>(component_size(accessor.componentType));
    const std::string_view index_view = buffer_view(sparse.indices.bufferView, where);
    const std::string_view value_view = buffer_view(sparse.values.bufferView, where);
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      fail(where + ": negative sparse byteOffset");
    const std::uint64_t index_end =
        std::uint64_t(sparse.indices.byteOffset) + std::uint64_t{index_size} * count;
    const std::uint64_t value_end =
        std::uint64_t(sparse.values.byteOffset) + std::uint64_t{value_size} * components * count;
    if (index_end > index_view.size() || value_end > value_view.size())
      fail(where + ": sparse data reaches past its buffer view");
    for (std::size_t i = 0; i < count; ++i) {
      const double target = component(
          index_view.data() + sparse.indices.byteOffset + i * index_size, index_type, where);
      if (target >= static_cast<double>(accessor.count))
        fail(where + ": sparse index out of range");
      for (int k = 0; k < components; ++k)
        values[static_cast<std::size_t>(target) * components + k] = component(
            value_view.data() + sparse.values.byteOffset + (i * components + k) * value_size,
            accessor.componentType, where);
    }
  }

  std::string_view buffer_view(int index, const std::string& where) const {
    if (index < 0 || index >= static_cast<int>(model_.bufferViews.size()))
      fail(where + " refers to buffer view " + std::to_string(index) + ", which does not exist");
    const tinygltf::BufferView& bv = model_.bufferViews[index];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model_.buffers.size()))
      fail("buffer view " + std::to_string(index) + " refers to a buffer that does not exist");
    const std::vector<unsigned char>& data = model_.buffers[bv.buffer].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      fail("buffer view " + std::to_string(index) + " reaches past the end of buffer " +
           std::to_string(bv.buffer));
    return {reinterpret_cast<const char*>(data.data()) + bv.byteOffset, bv.byteLength};
  }

  static int component_size(int type) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
      case TINYGLTF_COMPONENT_TYPE_INT:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
      default:
        return 0;
    }
  }

  double component(const char* p, int type, const std::string& where) const {
    unsigned char raw[4] = {};
    std::memcpy(raw, p, component_size(type));
    const std::uint32_t u32 =
        raw[0] | (raw[1] << 8) | (raw[2] << 16) | (std::uint32_t{raw[3]} << 24);
    double value = 0.0;
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        value = static_cast<std::int8_t>(raw[0]);
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        value = raw[0];
        break;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        value = static_cast<std::int16_t>(raw[0] | (raw[1] << 8));
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        value = raw[0] | (raw[1] << 8);
        break;
      case TINYGLTF_COMPONENT_TYPE_INT:
        value = static_cast<std::int32_t>(u32);
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        value = u32;
        break;
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, &u32, sizeof f);
        return f;
      }
    }
    if (value < 0)
      fail(where + " has a negative index " + std::to_string(static_cast<long long>(value)));
    return value;
  }

  const std::string& path_;
  std::string_view bytes_;
  bool is_binary_;
  long long max_faces_;
  tinygltf::Model model_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<std::array<int, 3>> faces_;
  std::map<std::pair<int, std::size_t>, WeldedPrimitive> welded_;
};

}  // namespace

Mesh read_gltf_mesh(const std::string& path, std::string_view bytes, bool is_binary,
                    long long max_faces) {
  return GltfReader(path, bytes, is_binary, max_faces).read();
}

}  // namespace tessella::internal
