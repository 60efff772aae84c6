#pragma once
#include <limits>
#include <string>
#include <string_view>
#include <vector>

// What the PLY, OFF, STL and OBJ readers hand to read_mesh: vertices and faces exactly as the
// file lists them, polygons included, before triangulation and the checks common to all formats.
namespace tessella::internal {

struct PolygonSoup {
  std::vector<double> xyz;            ///< 3 per vertex, file order
  std::vector<int> corners;           ///< vertex indices of all faces, concatenated
  std::vector<int> face_start = {0};  ///< face f is corners[face_start[f] .. face_start[f+1])
  std::vector<int> face_line;         ///< OBJ only: the line of each face, for messages

  int vertex_count() const { return static_cast<int>(xyz.size() / 3); }
  int face_count() const { return static_cast<int>(face_start.size()) - 1; }
  int corner_count(int f) const { return face_start[f + 1] - face_start[f]; }
};

/// OBJ: our own parser (double precision, strict; see read_obj_soup.cpp for why not OpenMesh's).
/// Every reader refuses more than `max_faces` faces before storing them: from the header's count
/// (PLY, OFF, binary STL) or by stopping once the count passes it (OBJ, ascii STL).
PolygonSoup read_obj_soup(const std::string& path, std::string_view bytes,
                          long long max_faces = std::numeric_limits<long long>::max());

/// PLY (ascii, binary little/big endian), OFF (ascii) and STL (ascii, binary) through OpenMesh's
/// readers, each behind a pre-scan of `bytes` (the file's content) that rejects what OpenMesh
/// would misread, loop on or crash on. Throws InvalidInput "PATH: problem".
PolygonSoup read_ply_soup(const std::string& path, std::string_view bytes,
                          long long max_faces = std::numeric_limits<long long>::max());
PolygonSoup read_off_soup(const std::string& path, std::string_view bytes,
                          long long max_faces = std::numeric_limits<long long>::max());
PolygonSoup read_stl_soup(const std::string& path, std::string_view bytes,
                          long long max_faces = std::numeric_limits<long long>::max());

}  // namespace tessella::internal
