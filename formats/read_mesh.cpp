#include "formats/read_mesh.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "core/triangulate_polygon.h"
#include "io/mesh_file_text.h"
#include "formats/internal/polygon_soup.h"
#include "formats/internal/read_gltf_mesh.h"

namespace tessella {

namespace {

using internal::throw_bad_file;
using internal::throw_io_error;

constexpr const char* kSupported = ".obj .ply .off .stl .gltf .glb";
// tinygltf takes sizes as unsigned int; nothing we read is anywhere near this.
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 31;

enum class Format { obj, ply, off, stl, gltf, glb };

Format format_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    throw_bad_file(path, std::string("no file extension; supported: ") + kSupported);
  const std::string extension = internal::lower_case(path.substr(dot));
  if (extension == ".obj") return Format::obj;
  if (extension == ".ply") return Format::ply;
  if (extension == ".off") return Format::off;
  if (extension == ".stl") return Format::stl;
  if (extension == ".gltf") return Format::gltf;
  if (extension == ".glb") return Format::glb;
  throw_bad_file(path, "unknown extension " + internal::shown(path.substr(dot)) +
                           "; supported: " + kSupported);
}

// The whole file, read with plain POSIX calls so that every failure has its errno: a missing
// file, a folder, a device or FIFO (which could block or never end), a read error.
std::string load_file(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw_io_error(path, "no such file");
    throw_io_error(path, std::string("cannot read (") + std::strerror(errno) + ")");
  }
  if (S_ISDIR(info.st_mode)) throw_io_error(path, "is a folder, not a mesh file");
  if (!S_ISREG(info.st_mode)) throw_io_error(path, "is not a regular file");
  if (static_cast<std::uintmax_t>(info.st_size) > kMaxFileBytes)
    throw_bad_file(path, "larger than 2 GiB");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_io_error(path, std::string("cannot read (") + std::strerror(errno) + ")");
  // st_size is a hint only: /proc files report 0, and a file may change while we read it.
  std::string bytes;
  std::size_t used = 0;
  bytes.resize(info.st_size > 0 ? static_cast<std::size_t>(info.st_size) + 1
                                : std::size_t{1} << 16);
  while (true) {
    if (used == bytes.size()) {
      if (used >= kMaxFileBytes) {
        ::close(fd);
        throw_bad_file(path, "larger than 2 GiB");
      }
      bytes.resize(std::min(2 * used, kMaxFileBytes + 1));
    }
    const ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      throw_io_error(path, std::string("cannot read (") + std::strerror(error) + ")");
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  if (used > kMaxFileBytes) {
    ::close(fd);
    throw_bad_file(path, "larger than 2 GiB");
  }
  bytes.resize(used);
  ::close(fd);
  return bytes;
}

// Text formats must be ASCII or UTF-8. UTF-16 (with or without a byte-order mark) shows as NUL
// bytes between the characters; it is common from Windows tools and deserves its own message.
void check_text_encoding(const std::string& path, std::string_view head, bool allow_utf8_bom) {
  bool is_utf16 = head.size() >= 2 && ((head[0] == '\xFF' && head[1] == '\xFE') ||
                                       (head[0] == '\xFE' && head[1] == '\xFF'));
  if (!is_utf16 && head.size() >= 4) {
    // Without a byte-order mark: every other byte is NUL, and only those.
    const std::size_t pairs = std::min<std::size_t>(head.size(), 64) / 2;
    std::size_t even_nul = 0, odd_nul = 0;
    for (std::size_t i = 0; i < 2 * pairs; ++i)
      if (head[i] == '\0') ++(i % 2 ? odd_nul : even_nul);
    is_utf16 = (odd_nul == pairs && even_nul == 0) || (even_nul == pairs && odd_nul == 0);
  }
  if (is_utf16) throw_bad_file(path, "is UTF-16 text; save it as UTF-8 or ASCII");
  if (!allow_utf8_bom && head.substr(0, 3) == "\xEF\xBB\xBF")
    throw_bad_file(path,
                   "starts with a UTF-8 byte-order mark, which OpenMesh cannot read; remove it");
}

void check_no_nul(const std::string& path, std::string_view text) {
  if (text.find('\0') != std::string_view::npos)
    throw_bad_file(path, "contains NUL bytes: binary data, not a text mesh file");
}

std::string where_of(const internal::PolygonSoup& soup, int f) {
  return "face " + std::to_string(f) + (soup.face_line.empty() ? "" : " (line " + std::to_string(soup.face_line[f]) + ")");
}

Mesh triangulated(const std::string& path, const internal::PolygonSoup& soup,
                  const ReadMeshOptions& options) {
  const int face_count = soup.face_count();
  if (face_count == 0) throw_bad_file(path, "contains no faces");
  const int vertex_count = soup.vertex_count();
  long long triangle_count = 0;
  for (int f = 0; f < face_count; ++f) {
    const int corners = soup.corner_count(f);
    const std::string where = where_of(soup, f);
    if (corners < 3)
      throw_bad_file(
          path, where + " has " + std::to_string(corners) + " corner" + (corners == 1 ? "" : "s"));
    if (corners > 3 && !options.triangulate)
      throw_bad_file(path,
                     where + " has " + std::to_string(corners) + " corners; use --triangulate");
    for (int k = soup.face_start[f]; k < soup.face_start[f + 1]; ++k)
      if (soup.corners[k] < 0 || soup.corners[k] >= vertex_count)
        throw_bad_file(path, where + " has vertex index " + std::to_string(soup.corners[k]) +
                                 ", out of range (the file has " + std::to_string(vertex_count) +
                                 " vertices)");
    triangle_count += corners - 2;
  }
  if (triangle_count > std::numeric_limits<int>::max()) throw_bad_file(path, "too many faces");
  if (triangle_count > options.max_faces)
    throw_bad_file(path, "has " + std::to_string(triangle_count) + " triangles after triangulation, more than --max-faces " +
                             std::to_string(options.max_faces));
  Mesh mesh;
  mesh.V.resize(vertex_count, 3);
  for (int v = 0; v < vertex_count; ++v)
    mesh.V.row(v) << soup.xyz[3 * v], soup.xyz[3 * v + 1], soup.xyz[3 * v + 2];
  mesh.F.resize(static_cast<Eigen::Index>(triangle_count), 3);
  Eigen::Index t = 0;
  std::vector<Eigen::Vector3d> polygon;
  for (int f = 0; f < face_count; ++f) {
    const int* c = soup.corners.data() + soup.face_start[f];
    const int corners = soup.corner_count(f);
    if (corners == 3) {
      mesh.F.row(t++) << c[0], c[1], c[2];
      continue;
    }
    // A polygon becomes the triangles of its ear clipping, in its place: a fan flips triangles
    // of a concave polygon over each other (issue 20).
    polygon.clear();
    bool finite = true;
    for (int k = 0; k < corners; ++k) {
      polygon.push_back(mesh.V.row(c[k]));
      finite = finite && polygon.back().allFinite();
    }
    if (!finite) {  // no plane to clip in: a fan, and check_coordinates names the vertex
      for (int k = 1; k + 1 < corners; ++k) mesh.F.row(t++) << c[0], c[k], c[k + 1];
      continue;
    }
    const PolygonTriangulation triangulation = triangulate_polygon(polygon);
    if (!triangulation.problem.empty())
      throw_bad_file(path, where_of(soup, f) + " " + triangulation.problem + "; it cannot be triangulated (split it in the model)");
    for (const std::array<int, 3>& triangle : triangulation.triangles)
      mesh.F.row(t++) << c[triangle[0]], c[triangle[1]], c[triangle[2]];
  }
  return mesh;
}

}  // namespace

Mesh read_mesh(const std::string& path, const ReadMeshOptions& options) {
  if (path.empty()) throw IoError("(empty path): no such file");
  std::string bytes = load_file(path);
  const Format format = format_of(path);
  if (bytes.empty()) throw_bad_file(path, "is empty");
  const std::string_view head = std::string_view(bytes).substr(0, 512);
  switch (format) {
    case Format::obj:
      check_text_encoding(path, head, true);
      check_no_nul(path, bytes);
      return triangulated(path, internal::read_obj_soup(path, bytes, options.max_faces), options);
    case Format::off:
      check_text_encoding(path, head, false);  // the scan refuses binary OFF and other bytes
      return triangulated(path, internal::read_off_soup(path, bytes, options.max_faces), options);
    case Format::ply:
      check_text_encoding(path, head, false);  // the header is text even in binary PLY
      return triangulated(path, internal::read_ply_soup(path, bytes, options.max_faces), options);
    case Format::stl: {
      // A binary STL's 80-byte header is arbitrary; only a file that is not binary-sized is text.
      const bool binary_sized =
          bytes.size() >= 84 &&
          84 + 50 * std::uint64_t(static_cast<unsigned char>(bytes[80]) |
                                  static_cast<unsigned char>(bytes[81]) << 8 |
                                  static_cast<unsigned char>(bytes[82]) << 16 |
                                  std::uint64_t(static_cast<unsigned char>(bytes[83])) << 24) ==
              bytes.size();
      if (!binary_sized) check_text_encoding(path, head, false);
      return triangulated(path, internal::read_stl_soup(path, bytes, options.max_faces), options);
    }
    case Format::gltf:
      check_text_encoding(path, head, true);
      check_no_nul(path, bytes);
      return internal::read_gltf_mesh(path, bytes, false, options.max_faces);
    case Format::glb:
      return internal::read_gltf_mesh(path, bytes, true, options.max_faces);
  }
  throw_bad_file(path, "unsupported format");
}

}  // namespace tessella
