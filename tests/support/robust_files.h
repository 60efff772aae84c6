#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

// Tiny inputs in every format tessella reads, their malformed variants, and folder snapshots, for
// the command-line robustness tests (bad-input matrix, safe writes, determinism). The files are
// written here byte by byte from the format specifications, not through tessella's writers.
namespace tessella::testing::robust {

/// The 3 × 3 vertex grid on a 1 m square spacing in z = 0, split into 8 congruent right isosceles
/// triangles, counter-clockwise from +z: one panel type meets any tolerance, so runs on it finish
/// at once. Vertices row by row, faces as in grid_faces() (0-based).
std::vector<std::array<double, 3>> grid_vertices();
std::vector<std::array<int, 3>> grid_faces();

/// The grid in each format: OBJ; ascii and binary little-endian PLY (float x y z, uchar int
/// lists); ascii OFF; ascii and binary STL; glTF with an embedded base64 buffer; GLB.
std::string grid_obj();
std::string grid_ascii_ply();
std::string grid_binary_ply();
std::string grid_off();
std::string grid_ascii_stl();
std::string grid_binary_stl();
std::string grid_gltf();
std::string grid_glb();

/// A wavy n × n vertex sheet (z = 0.3 sin x cos 1.3y on a 0.1 m spacing) of 2(n−1)² triangles as
/// OBJ text: n = 101 gives the 20 000-triangle input of the safe-write tests.
std::string wavy_sheet_obj(int n);

/// OBJ text of the grid's vertices only (lines "v x y z"), to which a test appends its faces.
std::string grid_obj_vertices();

/// Binary PLY with `vertex_count` and `face_count` in the header and the given raw body.
std::string binary_ply(int vertex_count, int face_count, const std::string& body);
/// The binary body of grid_binary_ply(): 9 float vertices, then 8 faces (uchar 3, int × 3);
/// `index_override` replaces corner 2 of face 0 when set.
std::string grid_binary_ply_body(const int* index_override = nullptr, float z_of_vertex_4 = 0.0f);
/// Binary STL with a declared triangle count (may lie) and the grid's facets.
std::string binary_stl(std::uint32_t declared, float z_of_first_corner = 0.0f);
/// glTF JSON of the grid (buffer embedded as base64) whose indices are `indices`, stored as
/// 16-bit integers of glTF `component_type` (5123 unsigned, 5122 signed).
std::string grid_gltf_with(const std::vector<std::uint16_t>& indices, int component_type = 5123);
/// GLB of `json` (padded to 4 bytes) and `bin`; the JSON chunk's length field can be set apart.
std::string glb(std::string json, const std::string& bin, long long json_length_field = -1);
/// The grid's GLB binary chunk: 9 float positions, then the indices (uint16, padded to 4 bytes).
std::string grid_glb_bin(const std::vector<std::uint16_t>& indices);
/// The grid's GLB JSON (buffer without uri) for grid_glb_bin of `index_count` indices.
std::string grid_glb_json(int index_count);
/// The grid's buffer for an external .bin file (positions, then the indices), and a glTF whose
/// one buffer has `uri` (as written, unescaped) instead of embedded data.
std::string grid_gltf_bin();
std::string grid_gltf_with_uri(const std::string& uri);
/// The grid as an OBJ triangle soup: three vertices of its own per face (24 vertices).
std::string grid_obj_soup();
/// The 24 grid indices (8 faces), flattened.
std::vector<std::uint16_t> grid_indices();

/// `text` replaced once at `from` (which must occur; throws std::logic_error otherwise).
std::string replaced(std::string text, const std::string& from, const std::string& to);
/// UTF-16 little-endian encoding of ASCII `text`, with a byte-order mark when `bom`.
std::string utf16_le(const std::string& text, bool bom = true);

void write_file(const std::filesystem::path& path, const std::string& bytes);
std::string read_file(const std::filesystem::path& path);

/// A CSV file as rows of cells (our CSVs quote nothing); edit it in place.
void edit_csv(const std::filesystem::path& path,
              const std::function<void(std::vector<std::vector<std::string>>& rows)>& edit);

/// Every entry under `folder`, hidden ones included, by relative path: its kind, permission bits
/// and content (files), target (symbolic links, not followed) or nothing (folders). Two
/// snapshots are equal when nothing was created, removed or changed.
using FolderSnapshot = std::map<std::string, std::string>;
FolderSnapshot snapshot_folder(const std::filesystem::path& folder);
/// "" when equal; otherwise the created, removed and changed paths, one per line.
std::string snapshot_difference(const FolderSnapshot& before, const FolderSnapshot& after);

/// Paths under `folder` (recursively) whose name marks a temporary or staging file left behind by
/// an interrupted writer: `.NAME.tmp-*`, `.NAME.old-*`, `.NAME.run-*` and `*.tmp`.
std::vector<std::string> leftover_temporaries(const std::filesystem::path& folder);

/// Whether `dir` holds the staging entry `.NAME.tmp-PID-TOKENSUFFIX` of process `pid` (TOKEN: the
/// 16 hex digits of io/atomic_output's staging_token, which only that process knows).
bool has_staging_entry(const std::filesystem::path& dir, const std::string& name, long pid,
                       const std::string& suffix = "");

}  // namespace tessella::testing::robust
