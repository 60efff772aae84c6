#pragma once
#include <filesystem>
#include <string>

#include "core/mesh.h"

// Test meshes and independent writers for the formats tessella reads but does not write (STL,
// OFF, ascii and float PLY), for round-trip tests of read_mesh. Written here from the format
// specifications, not through tessella's or OpenMesh's code.
namespace tessella::testing {

/// A wavy n × n grid of 2(n−1)² triangles with coordinates that are not float-representable
/// (so a float round trip shows), deterministic for a given seed.
Mesh wavy_grid(int n, unsigned seed = 1);

/// The mesh with every coordinate rounded to float, as a float-precision format stores it.
Mesh rounded_to_float(const Mesh& mesh);

/// Writes bytes to a file (for hand-made bad inputs).
void write_bytes(const std::filesystem::path& path, const std::string& bytes);
std::string read_bytes(const std::filesystem::path& path);

void write_binary_stl(const std::filesystem::path& path, const Mesh& mesh);
void write_ascii_stl(const std::filesystem::path& path, const Mesh& mesh);
void write_ascii_off(const std::filesystem::path& path, const Mesh& mesh);
/// Ascii PLY with float x y z (printed with 9 significant digits: exact for floats).
void write_ascii_ply(const std::filesystem::path& path, const Mesh& mesh);
/// Binary PLY with float x y z and `uchar int` index lists, little- or big-endian.
void write_binary_float_ply(const std::filesystem::path& path, const Mesh& mesh, bool big_endian);

}  // namespace tessella::testing
