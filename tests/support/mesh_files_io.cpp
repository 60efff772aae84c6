#include "tests/support/mesh_files_io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace tessella::testing {

namespace {

void put_bytes(std::string& out, const void* value, std::size_t size, bool big_endian) {
  const auto* p = static_cast<const unsigned char*>(value);
  // Host is little-endian (asserted by write_ply); reverse for big-endian output.
  if (big_endian)
    for (std::size_t k = size; k-- > 0;) out += static_cast<char>(p[k]);
  else
    for (std::size_t k = 0; k < size; ++k) out += static_cast<char>(p[k]);
}

template <typename T>
void put(std::string& out, T value, bool big_endian = false) {
  put_bytes(out, &value, sizeof value, big_endian);
}

std::string float_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(static_cast<float>(value)));
  return text;
}

}  // namespace

Mesh wavy_grid(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  Mesh mesh;
  mesh.V.resize(n * n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = i + jitter(random), y = j + jitter(random);
      mesh.V.row(i * n + j) << x / 3.0, y / 7.0, std::sin(0.7 * x) * std::cos(0.3 * y) / 11.0;
    }
  mesh.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = (i + 1) * n + j, c = (i + 1) * n + j + 1, d = i * n + j + 1;
      mesh.F.row(f++) << a, b, c;
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

Mesh rounded_to_float(const Mesh& mesh) {
  Mesh out = mesh;
  for (Eigen::Index i = 0; i < out.V.size(); ++i)
    out.V.data()[i] = static_cast<float>(out.V.data()[i]);
  return out;
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_binary_stl(const std::filesystem::path& path, const Mesh& mesh) {
  std::string out(80, ' ');
  out.replace(0, 22, "binary STL for a test ");
  put<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) put<float>(out, 0.0f);  // normal: readers recompute it
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(mesh.V(mesh.F(f, c), k)));
    put<std::uint16_t>(out, 0);
  }
  write_bytes(path, out);
}

void write_ascii_stl(const std::filesystem::path& path, const Mesh& mesh) {
  std::string out = "solid test\n";
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out += "  facet normal 0 0 0\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      out += "      vertex";
      for (int k = 0; k < 3; ++k) out += " " + float_text(mesh.V(mesh.F(f, c), k));
      out += "\n";
    }
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid test\n";
  write_bytes(path, out);
}

void write_ascii_off(const std::filesystem::path& path, const Mesh& mesh) {
  std::string out =
      "OFF\n" + std::to_string(mesh.V.rows()) + " " + std::to_string(mesh.F.rows()) + " 0\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out += float_text(mesh.V(v, 0)) + " " + float_text(mesh.V(v, 1)) + " " +
           float_text(mesh.V(v, 2)) + "\n";
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out += "3 " + std::to_string(mesh.F(f, 0)) + " " + std::to_string(mesh.F(f, 1)) + " " +
           std::to_string(mesh.F(f, 2)) + "\n";
  write_bytes(path, out);
}

void write_ascii_ply(const std::filesystem::path& path, const Mesh& mesh) {
  std::string out = "ply\nformat ascii 1.0\ncomment written by a test\nelement vertex " +
                    std::to_string(mesh.V.rows()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(mesh.F.rows()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out += float_text(mesh.V(v, 0)) + " " + float_text(mesh.V(v, 1)) + " " +
           float_text(mesh.V(v, 2)) + "\n";
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out += "3 " + std::to_string(mesh.F(f, 0)) + " " + std::to_string(mesh.F(f, 1)) + " " +
           std::to_string(mesh.F(f, 2)) + "\n";
  write_bytes(path, out);
}

void write_binary_float_ply(const std::filesystem::path& path, const Mesh& mesh, bool big_endian) {
  std::string out =
      std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex " + std::to_string(mesh.V.rows()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(mesh.F.rows()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(mesh.V(v, k)), big_endian);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    put<std::uint8_t>(out, 3);
    for (int k = 0; k < 3; ++k) put<std::int32_t>(out, mesh.F(f, k), big_endian);
  }
  write_bytes(path, out);
}

}  // namespace tessella::testing
