#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tessella::testing::robust {

namespace fs = std::filesystem;

namespace {

template <typename T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string float_positions() {
  std::string out;
  for (const auto& v : grid_vertices())
    for (const double x : v) put<float>(out, static_cast<float>(x));
  return out;
}

// The glTF document of the grid; the buffer has `uri` unless it is empty (GLB: the BIN chunk).
std::string gltf_document(int index_count, int component_type, int buffer_length, const std::string& uri) {
  const int index_bytes = 2 * index_count;
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                     R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
                     R"("accessors":[{"bufferView":0,"componentType":5126,"count":9,"type":"VEC3",)"
                     R"("min":[0,0,0],"max":[2,2,0]},)"
                     R"({"bufferView":1,"componentType":)" +
                     std::to_string(component_type) + R"(,"count":)" + std::to_string(index_count) +
                     R"(,"type":"SCALAR"}],)"
                     R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":108},)"
                     R"({"buffer":0,"byteOffset":108,"byteLength":)" +
                     std::to_string(index_bytes) + R"(}],)"
                     R"("buffers":[{"byteLength":)" +
                     std::to_string(buffer_length);
  if (!uri.empty()) json += R"(,"uri":")" + uri + "\"";
  return json + "}]}";
}

}  // namespace

std::vector<std::array<double, 3>> grid_vertices() {
  std::vector<std::array<double, 3>> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v.push_back({double(c), double(r), 0.0});
  return v;
}

std::vector<std::array<int, 3>> grid_faces() {
  return {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {3, 4, 7}, {3, 7, 6}, {4, 5, 8}, {4, 8, 7}};
}

std::vector<std::uint16_t> grid_indices() {
  std::vector<std::uint16_t> out;
  for (const auto& f : grid_faces())
    for (const int k : f) out.push_back(static_cast<std::uint16_t>(k));
  return out;
}

std::string grid_obj_vertices() {
  std::string out;
  for (const auto& v : grid_vertices()) out += "v " + number(v[0]) + " " + number(v[1]) + " " + number(v[2]) + "\n";
  return out;
}

std::string grid_obj() {
  std::string out = grid_obj_vertices();
  for (const auto& f : grid_faces())
    out += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + "\n";
  return out;
}

std::string wavy_sheet_obj(int n) {
  std::string out;
  char line[96];
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = 0.1 * c, y = 0.1 * r;
      std::snprintf(line, sizeof line, "v %.9f %.9f %.9f\n", x, y, 0.3 * std::sin(x) * std::cos(1.3 * y));
      out += line;
    }
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const int a = r * n + c + 1, b = a + 1, d = a + n, e = d + 1;
      std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", a, b, e, a, e, d);
      out += line;
    }
  return out;
}

std::string grid_ascii_ply() {
  std::string out =
      "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 8\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : grid_vertices()) out += number(v[0]) + " " + number(v[1]) + " " + number(v[2]) + "\n";
  for (const auto& f : grid_faces())
    out += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return out;
}

std::string binary_ply(int vertex_count, int face_count, const std::string& body) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertex_count) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(face_count) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + body;
}

std::string grid_binary_ply_body(const int* index_override, float z_of_vertex_4) {
  std::string out;
  int v = 0;
  for (const auto& p : grid_vertices()) {
    put<float>(out, static_cast<float>(p[0]));
    put<float>(out, static_cast<float>(p[1]));
    put<float>(out, v++ == 4 ? z_of_vertex_4 : static_cast<float>(p[2]));
  }
  bool first = true;
  for (const auto& f : grid_faces()) {
    put<std::uint8_t>(out, 3);
    put<std::int32_t>(out, f[0]);
    put<std::int32_t>(out, f[1]);
    put<std::int32_t>(out, first && index_override != nullptr ? *index_override : f[2]);
    first = false;
  }
  return out;
}

std::string grid_binary_ply() { return binary_ply(9, 8, grid_binary_ply_body()); }

std::string grid_off() {
  std::string out = "OFF\n9 8 0\n";
  for (const auto& v : grid_vertices()) out += number(v[0]) + " " + number(v[1]) + " " + number(v[2]) + "\n";
  for (const auto& f : grid_faces())
    out += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return out;
}

std::string grid_ascii_stl() {
  const auto v = grid_vertices();
  std::string out = "solid grid\n";
  for (const auto& f : grid_faces()) {
    out += "facet normal 0 0 1\nouter loop\n";
    for (const int k : f) out += "vertex " + number(v[k][0]) + " " + number(v[k][1]) + " " + number(v[k][2]) + "\n";
    out += "endloop\nendfacet\n";
  }
  return out + "endsolid grid\n";
}

std::string binary_stl(std::uint32_t declared, float z_of_first_corner) {
  const auto v = grid_vertices();
  std::string out(80, ' ');
  out.replace(0, 11, "grid binary");
  put<std::uint32_t>(out, declared);
  bool first = true;
  for (const auto& f : grid_faces()) {
    for (const float n : {0.0f, 0.0f, 1.0f}) put<float>(out, n);
    for (const int k : f) {
      put<float>(out, static_cast<float>(v[k][0]));
      put<float>(out, static_cast<float>(v[k][1]));
      put<float>(out, first ? z_of_first_corner : static_cast<float>(v[k][2]));
      first = false;
    }
    put<std::uint16_t>(out, 0);
  }
  return out;
}

std::string grid_binary_stl() { return binary_stl(8); }

std::string grid_glb_bin(const std::vector<std::uint16_t>& indices) {
  std::string out = float_positions();
  for (const std::uint16_t i : indices) put<std::uint16_t>(out, i);
  while (out.size() % 4) out += '\0';
  return out;
}

std::string grid_gltf_with(const std::vector<std::uint16_t>& indices, int component_type) {
  const std::string bin = grid_glb_bin(indices);
  return gltf_document(static_cast<int>(indices.size()), component_type, static_cast<int>(bin.size()),
                       "data:application/octet-stream;base64," + testing::base64(bin));
}

std::string grid_gltf() { return grid_gltf_with(grid_indices()); }

std::string grid_gltf_bin() { return grid_glb_bin(grid_indices()); }

std::string grid_gltf_with_uri(const std::string& uri) {
  return gltf_document(24, 5123, static_cast<int>(grid_gltf_bin().size()), uri);
}

std::string grid_obj_soup() {
  const auto v = grid_vertices();
  std::string out;
  int n = 0;
  std::string faces;
  for (const auto& f : grid_faces()) {
    for (const int k : f) out += "v " + number(v[k][0]) + " " + number(v[k][1]) + " " + number(v[k][2]) + "\n";
    faces += "f " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) + "\n";
    n += 3;
  }
  return out + faces;
}

std::string grid_glb_json(int index_count) {
  const int bin = 108 + ((2 * index_count + 3) / 4) * 4;
  return gltf_document(index_count, 5123, bin, "");
}

std::string glb(std::string json, const std::string& bin, long long json_length_field) {
  while (json.size() % 4) json += ' ';
  std::string out = "glTF";
  put<std::uint32_t>(out, 2);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(json_length_field >= 0 ? json_length_field : json.size()));
  put<std::uint32_t>(out, 0x4E4F534A);  // "JSON"
  out += json;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(bin.size()));
  put<std::uint32_t>(out, 0x004E4942);  // "BIN\0"
  out += bin;
  return out;
}

std::string grid_glb() { return glb(grid_glb_json(24), grid_glb_bin(grid_indices())); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replaced: '" + from + "' does not occur");
  return text.replace(at, from.size(), to);
}

std::string utf16_le(const std::string& text, bool bom) {
  std::string out = bom ? std::string("\xFF\xFE", 2) : std::string();
  for (const char c : text) {
    out += c;
    out += '\0';
  }
  return out;
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write test file " + path.string());
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void edit_csv(const fs::path& path, const std::function<void(std::vector<std::vector<std::string>>&)>& edit) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  edit(rows);
  std::string out;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + row[i];
    out += "\n";
  }
  write_file(path, out);
}

FolderSnapshot snapshot_folder(const fs::path& folder) {
  FolderSnapshot snapshot;
  for (fs::recursive_directory_iterator it(folder), end; it != end; ++it) {
    const fs::path& path = it->path();
    const std::string key = fs::relative(path, folder).string();
    const fs::file_status status = fs::symlink_status(path);
    const std::string mode = std::to_string(static_cast<unsigned>(status.permissions()) & 07777);
    if (fs::is_symlink(status)) {
      snapshot[key] = "link " + fs::read_symlink(path).string();
    } else if (fs::is_directory(status)) {
      snapshot[key] = "folder " + mode;
    } else if (fs::is_regular_file(status)) {
      std::ifstream in(path, std::ios::binary);
      snapshot[key] = in ? "file " + mode + " " + read_file(path) : "unreadable file " + mode;
    } else {
      snapshot[key] = "special " + mode;
    }
  }
  return snapshot;
}

std::string snapshot_difference(const FolderSnapshot& before, const FolderSnapshot& after) {
  std::string out;
  for (const auto& [path, entry] : before) {
    const auto it = after.find(path);
    if (it == after.end())
      out += "removed " + path + "\n";
    else if (it->second != entry)
      out += "changed " + path + "\n";
  }
  for (const auto& [path, entry] : after)
    if (!before.count(path)) out += "created " + path + "\n";
  return out;
}

std::vector<std::string> leftover_temporaries(const fs::path& folder) {
  std::vector<std::string> found;
  for (fs::recursive_directory_iterator it(folder), end; it != end; ++it) {
    const std::string name = it->path().filename().string();
    const bool hidden_staging = name.size() > 1 && name[0] == '.' &&
                                (name.find(".tmp-") != std::string::npos || name.find(".old-") != std::string::npos ||
                                 name.find(".run-") != std::string::npos);
    const bool tmp_suffix = name.size() >= 4 && name.compare(name.size() - 4, 4, ".tmp") == 0;
    if (hidden_staging || tmp_suffix) found.push_back(fs::relative(it->path(), folder).string());
  }
  return found;
}

bool has_staging_entry(const fs::path& dir, const std::string& name, long pid, const std::string& suffix) {
  const std::string prefix = "." + name + ".tmp-" + std::to_string(pid) + "-";
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string entry = it->path().filename().string();
    if (entry.size() != prefix.size() + 16 + suffix.size() || entry.rfind(prefix, 0) != 0 ||
        entry.compare(entry.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string token = entry.substr(prefix.size(), 16);
    if (token.find_first_not_of("0123456789abcdef") == std::string::npos) return true;
  }
  return false;
}

}  // namespace tessella::testing::robust
