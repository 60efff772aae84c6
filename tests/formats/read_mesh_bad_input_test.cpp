// Every bad input read_mesh must refuse (docs/design.md §6 and issue 8): one row per case, each
// asserting the exception type, that the message is one line starting with the path, that it
// names the problem, and that nothing was printed (OpenMesh and tinygltf are kept quiet).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "formats/read_mesh.h"
#include "formats/write_mesh.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::write_bytes;

enum class Expect { io_error, invalid_input };

struct BadInput {
  std::string name;  ///< also the file name
  Expect expect;
  std::string problem;                        ///< a piece of the expected message
  std::function<void(const fs::path&)> make;  ///< creates the file (or not)
  ReadMeshOptions options = {};
};

void PrintTo(const BadInput& row, std::ostream* out) { *out << row.name; }

// Shared, not copied: gtest copies every case several times while it registers them, in each
// process ctest starts, and some cases hold a megabyte.
std::function<void(const fs::path&)> bytes(std::string content) {
  auto shared = std::make_shared<const std::string>(std::move(content));
  return [shared](const fs::path& path) { write_bytes(path, *shared); };
}

std::string utf16_le(const std::string& text, bool bom) {
  std::string out = bom ? std::string("\xFF\xFE", 2) : std::string();
  for (const char c : text) {
    out += c;
    out += '\0';
  }
  return out;
}

std::string utf16_be(const std::string& text) {
  std::string out("\xFE\xFF", 2);
  for (const char c : text) {
    out += '\0';
    out += c;
  }
  return out;
}

std::string digits(std::size_t n, char digit = '9') { return std::string(n, digit); }

const std::string kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kAsciiPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kAsciiPly = kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string kOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

// A binary little-endian PLY of one triangle; `count_type` is the face list's count type.
std::string binary_ply(const std::string& count_type, long long corners,
                       std::vector<std::int32_t> indices, const std::string& extra_header = "") {
  std::string out = "ply\nformat binary_little_endian 1.0\n" + extra_header +
                    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list " +
                    count_type +
                    " int vertex_indices\n"
                    "end_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (const float v : xyz) put<float>(out, v);
  if (count_type == "int")
    put<std::int32_t>(out, static_cast<std::int32_t>(corners));
  else
    put<std::uint8_t>(out, static_cast<std::uint8_t>(corners));
  for (const std::int32_t i : indices) put<std::int32_t>(out, i);
  return out;
}

std::string binary_stl(std::uint32_t declared, const std::vector<std::array<float, 9>>& facets) {
  std::string out(80, 'x');
  put<std::uint32_t>(out, declared);
  for (const auto& facet : facets) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.0f);
    for (const float v : facet) put<float>(out, v);
    put<std::uint16_t>(out, 0);
  }
  return out;
}

const std::string kAsciiStl =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n";

// One triangle: 36 bytes of float positions, then 3 uint16 indices and 2 bytes of padding.
std::string triangle_buffer(std::uint16_t a = 0, std::uint16_t b = 1, std::uint16_t c = 2) {
  std::string out;
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (const float v : xyz) put<float>(out, v);
  put<std::uint16_t>(out, a);
  put<std::uint16_t>(out, b);
  put<std::uint16_t>(out, c);
  put<std::uint16_t>(out, 0);
  return out;
}

// A valid glTF of one triangle; the tests below spoil one piece of it each.
std::string gltf(const std::string& buffer = triangle_buffer()) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
         R"("min":[0,0,0],"max":[1,1,0]},)"
         R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
         R"({"buffer":0,"byteOffset":36,"byteLength":6}],)"
         R"("buffers":[{"byteLength":)" +
         std::to_string(buffer.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
         testing::base64(buffer) + R"("}]})";
}

std::string glb(std::string json, const std::string& bin) {
  while (json.size() % 4) json += ' ';
  std::string out = "glTF";
  put<std::uint32_t>(out, 2);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(json.size()));
  put<std::uint32_t>(out, 0x4E4F534A);
  out += json;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(bin.size()));
  put<std::uint32_t>(out, 0x004E4942);
  out += bin;
  return out;
}

std::string valid_glb() {
  std::string json = gltf();
  const std::size_t uri = json.find(",\"uri\"");
  json = json.substr(0, uri) + "}]}";
  return glb(json, triangle_buffer());
}

// 256 nodes instancing one mesh of 33 000 triangles: 140 kB that would expand to 8.4 million
// triangles.
std::string instancing_bomb() {
  constexpr int kTriangles = 33'000, kNodes = 256;
  std::string buffer = triangle_buffer().substr(0, 36);
  for (int t = 0; t < kTriangles; ++t) buffer += std::string("\0\x01\x02", 3);
  while (buffer.size() % 4) buffer += '\0';
  std::string json = replaced(gltf(buffer), "\"componentType\":5123,\"count\":3",
                              "\"componentType\":5121,\"count\":" + std::to_string(3 * kTriangles));
  json = replaced(json, "\"byteOffset\":36,\"byteLength\":6",
                  "\"byteOffset\":36,\"byteLength\":" + std::to_string(3 * kTriangles));
  std::string nodes = "\"nodes\":[", roots = "\"scenes\":[{\"nodes\":[";
  for (int n = 0; n < kNodes; ++n) {
    nodes += std::string(n ? "," : "") + "{\"mesh\":0}";
    roots += (n ? "," : "") + std::to_string(n);
  }
  json = replaced(json, "\"nodes\":[{\"mesh\":0}]", nodes + "]");
  return replaced(json, "\"scenes\":[{\"nodes\":[0]", roots + "]");
}

std::vector<BadInput> bad_inputs() {
  using E = Expect;
  std::vector<BadInput> rows = {
      // Files that cannot be read at all.
      {"missing.obj", E::io_error, "no such file", [](const fs::path&) {}},
      {"folder.obj", E::io_error, "is a folder",
       [](const fs::path& p) { fs::create_directory(p); }},
      {"device.obj", E::io_error, "cannot read",
       [](const fs::path& p) { fs::create_symlink("/proc/self/mem", p); }},
      {"fifo.obj", E::io_error, "not a regular file",
       [](const fs::path& p) { ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0); }},
      // Empty files, unknown extensions, encodings.
      {"empty.obj", E::invalid_input, "is empty", bytes("")},
      {"empty.ply", E::invalid_input, "is empty", bytes("")},
      {"empty.off", E::invalid_input, "is empty", bytes("")},
      {"empty.stl", E::invalid_input, "is empty", bytes("")},
      {"empty.gltf", E::invalid_input, "is empty", bytes("")},
      {"empty.glb", E::invalid_input, "is empty", bytes("")},
      {"mesh.xyz", E::invalid_input, "supported: .obj .ply .off .stl .gltf .glb", bytes(kObj)},
      {"no_extension", E::invalid_input, "no file extension", bytes(kObj)},
      {"utf16le.obj", E::invalid_input, "UTF-16", bytes(utf16_le(kObj, true))},
      {"utf16_no_bom.obj", E::invalid_input, "UTF-16", bytes(utf16_le(kObj, false))},
      {"utf16be.ply", E::invalid_input, "UTF-16", bytes(utf16_be(kAsciiPly))},
      {"utf16.off", E::invalid_input, "UTF-16", bytes(utf16_le(kOff, false))},
      {"utf16.stl", E::invalid_input, "UTF-16", bytes(utf16_le(kAsciiStl, true))},
      {"utf16.gltf", E::invalid_input, "UTF-16", bytes(utf16_le(gltf(), true))},
      {"utf8_bom.ply", E::invalid_input, "byte-order mark", bytes("\xEF\xBB\xBF" + kAsciiPly)},
      {"nul.obj", E::invalid_input, "NUL", bytes(kObj + std::string("\0v 1 1 1\n", 9))},
      // OBJ.
      {"bad_number.obj", E::invalid_input, "'x' is not a number", bytes("v 1 2 x\n" + kObj)},
      {"two_coordinates.obj", E::invalid_input, "fewer than 3", bytes("v 1 2\n")},
      {"index_out_of_range.obj", E::invalid_input, "face index 4 is out of range",
       bytes("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")},
      {"index_zero.obj", E::invalid_input, "index 0", bytes(kObj + "f 0 1 2\n")},
      {"relative_too_far.obj", E::invalid_input, "reaches before", bytes(kObj + "f -1 -2 -5\n")},
      {"huge_index.obj", E::invalid_input, "out of range",
       bytes(kObj + "f 1 2 " + digits(1'000'000) + "\n")},
      {"huge_coordinate.obj", E::invalid_input, "out of range",
       bytes("v 1 2 " + digits(1'000'000) + "\n" + kObj)},
      {"overflowing_coordinate.obj", E::invalid_input, "out of range",
       bytes("v 1 2 1e999\n" + kObj)},
      {"nan.obj", E::invalid_input, "not a number", bytes("v 1 2 nan\n" + kObj)},
      {"two_corners.obj", E::invalid_input, "has 2 corners", bytes(kObj + "f 1 2\n")},
      {"binary_junk.obj", E::invalid_input, "unparsable", bytes("\x01\x02\x7f\xfe garbage\n")},
      {"no_faces.obj", E::invalid_input, "contains no faces", bytes("v 0 0 0\nv 1 0 0\n")},
      {"too_many_slashes.obj", E::invalid_input, "too many '/'", bytes(kObj + "f 1/1/1/1 2 3\n")},
      // PLY.
      {"no_end_header.ply", E::invalid_input, "no 'end_header'",
       bytes("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")},
      {"bad_format.ply", E::invalid_input, "unknown PLY format",
       bytes(replaced(kAsciiPly, "ascii", "xml"))},
      // OpenMesh reads uint16 list counts but not their other name; the message gives the rename.
      {"ushort_list_count.ply", E::invalid_input, "change 'list ushort' to 'list uint16' in the header",
       bytes(replaced(kAsciiPly, "list uchar", "list ushort"))},
      {"more_faces_declared.ply", E::invalid_input, "ends in face 1 of 2",
       bytes(replaced(kAsciiPly, "element face 1", "element face 2"))},
      {"fewer_faces_declared.ply", E::invalid_input, "more data than the header declares",
       bytes(kAsciiPly + "3 0 2 1\n")},
      {"more_vertices_declared.ply", E::invalid_input, "ends in face",
       bytes(replaced(kAsciiPly, "element vertex 3", "element vertex 4"))},
      {"negative_index.ply", E::invalid_input, "vertex index -1, out of range",
       bytes(kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n")},
      {"index_out_of_range.ply", E::invalid_input, "vertex index 3, out of range",
       bytes(kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")},
      {"negative_corner_count.ply", E::invalid_input, "bad corner count",
       bytes(kAsciiPlyHeader + "0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n")},
      {"huge_vertex_count.ply", E::invalid_input, "bad count",
       bytes(replaced(kAsciiPly, "element vertex 3", "element vertex " + digits(1'000'000)))},
      {"huge_coordinate.ply", E::invalid_input, "is not a float",
       bytes(kAsciiPlyHeader + "0 0 " + digits(1'000'000) + "\n1 0 0\n0 1 0\n3 0 1 2\n")},
      {"nan.ply", E::invalid_input, "is not a float",
       bytes(kAsciiPlyHeader + "0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n")},
      {"garbage_value.ply", E::invalid_input, "'1.5abc' is not a float",
       bytes(kAsciiPlyHeader + "0 0 1.5abc\n1 0 0\n0 1 0\n3 0 1 2\n")},
      {"missing_z.ply", E::invalid_input, "needs properties x, y and z",
       bytes(replaced(kAsciiPly, "property float z\n", ""))},
      {"texcoord_list.ply", E::invalid_input, "is not supported",
       bytes(replaced(kAsciiPly, "end_header", "property list uchar float texcoord\nend_header"))},
      {"property_first.ply", E::invalid_input, "before any element",
       bytes("ply\nformat ascii 1.0\nproperty float x\nend_header\n")},
      {"binary_truncated.ply", E::invalid_input, "ends in face 0 of 1",
       bytes(binary_ply("uchar", 3, {0, 1, 2})
                 .substr(0, binary_ply("uchar", 3, {0, 1, 2}).size() - 3))},
      {"binary_too_many_vertices.ply", E::invalid_input,
       "truncated: the header promises 1000 vertex",
       bytes(
           replaced(binary_ply("uchar", 3, {0, 1, 2}), "element vertex 3", "element vertex 1000"))},
      {"binary_trailing_bytes.ply", E::invalid_input, "bytes after the last element",
       bytes(binary_ply("uchar", 3, {0, 1, 2}) + std::string(13, '\0'))},
      {"binary_index_out_of_range.ply", E::invalid_input, "vertex index 7, out of range",
       bytes(binary_ply("uchar", 3, {0, 1, 7}))},
      {"binary_negative_index.ply", E::invalid_input, "vertex index -2, out of range",
       bytes(binary_ply("uchar", 3, {0, 1, -2}))},
      {"binary_negative_list_size.ply", E::invalid_input, "negative list size",
       bytes(binary_ply("int", -3, {0, 1, 2}))},
      {"binary_huge_list_size.ply", E::invalid_input, "ends in face 0 of 1",
       bytes(binary_ply("int", 2'000'000'000, {0, 1, 2}))},
      {"binary_comment_before_end_header.ply", E::invalid_input, "wrong offset",
       bytes(
           replaced(binary_ply("uchar", 3, {0, 1, 2}), "end_header", "comment last\nend_header"))},
      {"binary_int_coordinates.ply", E::invalid_input, "must be float or double",
       bytes(replaced(binary_ply("uchar", 3, {0, 1, 2}), "property float x", "property int x"))},
      // OFF.
      {"bad_magic.off", E::invalid_input, "not an OFF file", bytes(replaced(kOff, "OFF", "OF"))},
      {"counts_on_magic_line.off", E::invalid_input, "first line must be just 'OFF'",
       bytes("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")},
      {"more_vertices_declared.off", E::invalid_input, "ends in",
       bytes(replaced(kOff, "3 1 0", "4 1 0"))},
      {"more_faces_declared.off", E::invalid_input, "ends in face 1 of 2",
       bytes(replaced(kOff, "3 1 0", "3 2 0"))},
      {"fewer_faces_declared.off", E::invalid_input, "more data than the header declares",
       bytes(kOff + "3 0 2 1\n")},
      {"index_out_of_range.off", E::invalid_input, "vertex index 5, out of range",
       bytes(replaced(kOff, "3 0 1 2", "3 0 1 5"))},
      {"negative_index.off", E::invalid_input, "vertex index -1, out of range",
       bytes(replaced(kOff, "3 0 1 2", "3 0 1 -1"))},
      {"huge_count.off", E::invalid_input, "bad vertex count",
       bytes(replaced(kOff, "3 1 0", digits(1'000'000) + " 1 0"))},
      {"huge_coordinate.off", E::invalid_input, "is not a float",
       bytes(replaced(kOff, "1 0 0\n", digits(1'000'000) + " 0 0\n"))},
      {"binary.off", E::invalid_input, "binary OFF is not supported",
       bytes("OFF BINARY\n" + std::string(12, '\0'))},
      {"comment.off", E::invalid_input, "comments are not supported",
       bytes(replaced(kOff, "0 0 0\n", "# origin\n0 0 0\n"))},
      {"face_colours.off", E::invalid_input, "COFF",
       bytes(replaced(kOff, "3 0 1 2", "3 0 1 2 255 0 0"))},
      {"four_d.off", E::invalid_input, "3-dimensional", bytes(replaced(kOff, "OFF", "4OFF"))},
      // STL.
      {"truncated_binary.stl", E::invalid_input, "truncated",
       bytes(binary_stl(2, {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 0, 0, 1}})
                 .substr(0, 127))},
      {"lying_count.stl", E::invalid_input, "declares 1000000 triangles",
       bytes(binary_stl(1'000'000, {{0, 0, 0, 1, 0, 0, 0, 1, 0}}))},
      {"too_short.stl", E::invalid_input, "too short", bytes("abc")},
      {"degenerate.stl", E::invalid_input, "facet 1 is degenerate",
       bytes(binary_stl(2, {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 1, 0, 0}}))},
      {"nan.stl", E::invalid_input, "non-finite",
       bytes(binary_stl(1, {{0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0}}))},
      {"two_numbers.stl", E::invalid_input, "three floats",
       bytes(replaced(kAsciiStl, "vertex 1 0 0", "vertex 1 0"))},
      {"huge_coordinate.stl", E::invalid_input, "three floats",
       bytes(replaced(kAsciiStl, "vertex 1 0 0", "vertex 1 0 " + digits(1'000'000)))},
      {"outer_in_name.stl", E::invalid_input, "contains 'outer'",
       bytes(replaced(kAsciiStl, "solid t", "solid outer_shell"))},
      {"mixed_case.stl", E::invalid_input, "lower or upper case",
       bytes(replaced(kAsciiStl, "outer loop", "Outer Loop"))},
      {"ends_inside_facet.stl", E::invalid_input, "ends inside facet 0",
       bytes("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")},
      {"garbage_line.stl", E::invalid_input, "unexpected",
       bytes(replaced(kAsciiStl, "endloop", "endlop"))},
      {"no_facets.stl", E::invalid_input, "contains no faces", bytes("solid t\nendsolid t\n")},
      // glTF and GLB.
      {"bad_magic.glb", E::invalid_input, "no 'glTF' magic",
       bytes(replaced(valid_glb(), "glTF", "gltf"))},
      {"truncated.glb", E::invalid_input, "truncated", bytes(valid_glb().substr(0, 60))},
      {"version1.glb", E::invalid_input, "GLB version 1",
       bytes(std::string("glTF\x01\0\0\0", 8) + valid_glb().substr(8))},
      {"lying_chunk.glb", E::invalid_input, "claims", bytes([] {
         std::string g = valid_glb();
         g[15] = '\x70';  // the JSON chunk's length, now far too large
         return g;
       }())},
      {"bad_json.glb", E::invalid_input, "glTF:", bytes(glb("{{{{", ""))},
      {"bad_json.gltf", E::invalid_input, "glTF:", bytes("this is not JSON")},
      {"deep.gltf", E::invalid_input, "nested deeper",
       bytes(std::string(100'000, '[') + std::string(100'000, ']'))},
      {"huge_number.gltf", E::invalid_input, "glTF:",
       bytes(replaced(gltf(), "\"count\":3,\"type\":\"VEC3\"",
                      "\"count\":" + digits(1'000'000) + ",\"type\":\"VEC3\""))},
      {"accessor_past_end.gltf", E::invalid_input, "reaches past the end",
       bytes(replaced(gltf(), "\"count\":3,\"type\":\"VEC3\"", "\"count\":4,\"type\":\"VEC3\""))},
      {"index_out_of_range.gltf", E::invalid_input, "index 9 is out of range",
       bytes(gltf(triangle_buffer(0, 1, 9)))},
      {"negative_index.gltf", E::invalid_input, "negative index",
       bytes(replaced(gltf(triangle_buffer(0, 1, 0xFFFF)), "\"componentType\":5123",
                      "\"componentType\":5122"))},
      {"float_indices.gltf", E::invalid_input, "non-integer",
       bytes(replaced(gltf(), "\"componentType\":5123", "\"componentType\":5126"))},
      {"huge_accessor.gltf", E::invalid_input, "more than",
       bytes(replaced(gltf(), "\"count\":3,\"type\":\"VEC3\"",
                      "\"count\":4000000000,\"type\":\"VEC3\""))},
      {"no_buffer_view.gltf", E::invalid_input, "has no data",
       bytes(replaced(gltf(), "{\"bufferView\":0,\"componentType\":5126",
                      "{\"componentType\":5126"))},
      {"instancing_bomb.gltf", E::invalid_input, "the scene has more than",
       bytes(instancing_bomb())},
      {"cycle.gltf", E::invalid_input, "appears twice",
       bytes(replaced(gltf(), "\"nodes\":[{\"mesh\":0}]",
                      "\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}]"))},
      {"missing_node.gltf", E::invalid_input, "does not exist",
       bytes(replaced(gltf(), "\"scenes\":[{\"nodes\":[0]}]", "\"scenes\":[{\"nodes\":[5]}]"))},
      {"no_scene.gltf", E::invalid_input, "no scene",
       bytes(replaced(replaced(gltf(), "\"scene\":0,", ""), "\"scenes\":[{\"nodes\":[0]}],", ""))},
      {"points_only.gltf", E::invalid_input, "no triangles",
       bytes(replaced(gltf(), "\"mode\":4", "\"mode\":0"))},
      {"draco.gltf", E::invalid_input, "KHR_draco_mesh_compression",
       bytes(replaced(gltf(), "{\"asset\"",
                      "{\"extensionsRequired\":[\"KHR_draco_mesh_compression\"],\"extensionsUsed\":"
                      "[\"KHR_draco_mesh_compression\"],\"asset\""))},
      {"missing_buffer_file.gltf", E::invalid_input, "glTF:",
       bytes(replaced(gltf(), "\"uri\":\"data:", "\"uri\":\"missing.bin\",\"x\":\"data:"))},
      {"device_buffer.gltf", E::invalid_input,
       "URI '/dev/zero' is an absolute path", bytes(replaced(gltf(), "\"uri\":\"data:", "\"uri\":\"/dev/zero\",\"x\":\"data:"))},
  };
  return rows;
}

class ReadMeshBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ReadMeshBadInput, is_refused_with_one_line_naming_the_file) {
  const BadInput& row = GetParam();
  const fs::path dir = testing::fresh_temp_dir("ReadMeshBadInput/" + row.name);
  const fs::path path = dir / row.name;
  row.make(path);
  const std::string name = path.string();
  std::string message;
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  try {
    read_mesh(name, row.options);
    ADD_FAILURE() << row.name << " was accepted";
  } catch (const IoError& e) {
    message = e.what();
    EXPECT_EQ(row.expect, Expect::io_error) << message;
  } catch (const InvalidInput& e) {
    message = e.what();
    EXPECT_EQ(row.expect, Expect::invalid_input) << message;
  }
  const std::string printed =
      ::testing::internal::GetCapturedStderr() + ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(printed, "") << "read_mesh printed something";
  EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(row.problem), std::string::npos) << message.substr(0, 400);
  EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
}

INSTANTIATE_TEST_SUITE_P(All, ReadMeshBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(ReadMeshBadInputTest, valid_templates_of_the_table_are_accepted) {
  // The table spoils these; each must be fine as it is, or the rows would prove nothing.
  const fs::path dir = testing::fresh_temp_dir("ReadMeshBadInput.templates");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"t.obj", kObj},
      {"t.ply", kAsciiPly},
      {"binary.ply", binary_ply("uchar", 3, {0, 1, 2})},
      {"int_count.ply", binary_ply("int", 3, {0, 1, 2})},
      {"t.off", kOff},
      {"t.stl", kAsciiStl},
      {"binary.stl", binary_stl(1, {{0, 0, 0, 1, 0, 0, 0, 1, 0}})},
      {"t.gltf", gltf()},
      {"t.glb", valid_glb()},
  };
  for (const auto& [name, content] : files) {
    write_bytes(dir / name, content);
    const Mesh mesh = read_mesh((dir / name).string());
    EXPECT_EQ(mesh.V.rows(), 3) << name;
    ASSERT_EQ(mesh.F.rows(), 1) << name;
    EXPECT_EQ(mesh.F.row(0), Eigen::RowVector3i(0, 1, 2)) << name;
  }
}

TEST(ReadMeshBadInputTest, sparse_accessors_substitute_their_values) {
  // The triangle's vertex 2, (0,1,0), is replaced through a sparse accessor by (0,0,2) in glTF
  // coordinates, which is (0,−2,0) Z-up.
  std::string buffer = triangle_buffer();
  const std::size_t sparse_at = buffer.size();
  put<std::uint8_t>(buffer, 2);
  buffer += std::string(3, '\0');
  for (const float v : {0.0f, 0.0f, 2.0f}) put<float>(buffer, v);
  std::string json = replaced(gltf(buffer), "\"min\":[0,0,0],\"max\":[1,1,0]}",
                              "\"min\":[0,0,0],\"max\":[1,1,2],\"sparse\":{\"count\":1,"
                              "\"indices\":{\"bufferView\":2,\"componentType\":5121},"
                              "\"values\":{\"bufferView\":3}}}");
  json = replaced(json, "{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6}",
                  "{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6},{\"buffer\":0,\"byteOffset\":" +
                      std::to_string(sparse_at) + ",\"byteLength\":1},{\"buffer\":0,\"byteOffset\":" +
                      std::to_string(sparse_at + 4) + ",\"byteLength\":12}");
  const fs::path dir = testing::fresh_temp_dir("ReadMeshBadInput.sparse");
  write_bytes(dir / "sparse.gltf", json);
  const Mesh mesh = read_mesh((dir / "sparse.gltf").string());
  ASSERT_EQ(mesh.V.rows(), 3);
  EXPECT_EQ(mesh.V.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(mesh.V.row(2), Eigen::RowVector3d(0, -2, 0));
}

TEST(ReadMeshBadInputTest, a_file_without_read_permission_is_an_io_error) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file; the /proc/self/mem row covers this";
  const fs::path dir = testing::fresh_temp_dir("ReadMeshBadInput.permission");
  write_bytes(dir / "locked.obj", kObj);
  fs::permissions(dir / "locked.obj", fs::perms::none);
  EXPECT_THROW(read_mesh((dir / "locked.obj").string()), IoError);
}

}  // namespace
}  // namespace tessella
