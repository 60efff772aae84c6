#include "formats/write_mesh.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>

#include "core/errors.h"
#include "io/atomic_output.h"

namespace tessella {

namespace {

static_assert(std::endian::native == std::endian::little,
              "write_ply writes little-endian PLY by copying native values");

void check_indices(const std::string& path, const Mesh& mesh) {
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= mesh.V.rows())
        throw InvalidInput(path + ": face " + std::to_string(f) + " has vertex index " +
                           std::to_string(mesh.F(f, k)) + ", out of range");
}

template <typename T>
void put(std::ostream& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.write(raw, sizeof(T));
}

// A comment is one line of the file whatever the text holds.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

void write_ply_with_comments(const std::string& path, const Mesh& mesh,
                             const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>& face_colours,
                             const std::vector<std::string>& comment_lines) {
  check_indices(path, mesh);
  const bool has_colours = face_colours.rows() > 0;
  if (has_colours && face_colours.rows() != mesh.F.rows())
    throw InvalidInput(path + ": " + std::to_string(face_colours.rows()) + " face colours for " +
                       std::to_string(mesh.F.rows()) + " faces");
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\n";
        for (const std::string& line : comment_lines) out << "comment " << one_line(line) << "\n";
        out << "comment tessella\n"
            << "element vertex " << mesh.V.rows() << "\n"
            << "property double x\nproperty double y\nproperty double z\n"
            << "element face " << mesh.F.rows() << "\n"
            << "property list uchar int vertex_indices\n";
        if (has_colours) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
        out << "end_header\n";
        for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
          for (int k = 0; k < 3; ++k) put<double>(out, mesh.V(v, k));
        for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
          put<std::uint8_t>(out, 3);
          for (int k = 0; k < 3; ++k) put<std::int32_t>(out, mesh.F(f, k));
          if (has_colours)
            for (int k = 0; k < 3; ++k) put<std::uint8_t>(out, face_colours(f, k));
        }
      },
      true);
}

}  // namespace

void write_obj(const std::string& path, const Mesh& mesh) { write_obj(path, mesh, {}); }

void write_obj(const std::string& path, const Mesh& mesh, const std::vector<std::string>& comment_lines) {
  check_indices(path, mesh);
  write_file_atomically(path, [&](std::ostream& out) {
    for (const std::string& line : comment_lines) out << "# " << one_line(line) << "\n";
    out << "# tessella " << mesh.V.rows() << " vertices, " << mesh.F.rows() << " faces\n";
    // %.17g prints every double so that reading it back gives the same bits.
    char line[128];
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", mesh.V(v, 0), mesh.V(v, 1),
                    mesh.V(v, 2));
      out << line;
    }
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      std::snprintf(line, sizeof line, "f %d %d %d\n", mesh.F(f, 0) + 1, mesh.F(f, 1) + 1,
                    mesh.F(f, 2) + 1);
      out << line;
    }
  });
}

void write_ply(const std::string& path, const Mesh& mesh,
               const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>& face_colours) {
  write_ply_with_comments(path, mesh, face_colours, {});
}

void write_mesh(const std::string& path, const Mesh& mesh) { write_mesh(path, mesh, {}); }

void write_mesh(const std::string& path, const Mesh& mesh, const std::vector<std::string>& comment_lines) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string extension;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    for (const char c : path.substr(dot)) extension += static_cast<char>(std::tolower(c));
  if (extension == ".obj") return write_obj(path, mesh, comment_lines);
  if (extension == ".ply") return write_ply_with_comments(path, mesh, {}, comment_lines);
  throw InvalidInput(path + ": cannot write " +
                     (extension.empty() ? "a file without extension" : "'" + extension + "'") +
                     "; use .obj or .ply");
}

}  // namespace tessella
