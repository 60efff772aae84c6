#pragma once
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

struct ValidationOptions {
  long long max_faces = 5'000'000;  ///< larger inputs are refused rather than risking memory
};

struct ValidatedMesh {
  Topology topology;
  std::vector<std::string> warnings;  ///< accepted-with-warning cases (isolated vertices, components)
  int component_count = 0;
};

/// Coordinates are finite and within ±kMaxCoordinate model units, the diagonal of the used
/// vertices at least kMinDiagonal and at least kMinDiagonalShare of the largest coordinate.
/// Beyond these, squared lengths overflow or underflow and the tests of zero area fail for the
/// wrong reason (a vertex at 1e308 made every face "degenerate").
constexpr double kMaxCoordinate = 1e12;
constexpr double kMinDiagonal = 1e-6;
constexpr double kMinDiagonalShare = 1e-9;

/// Throws InvalidInput "vertex N has coordinate X, beyond …" (N the 0-based index in `mesh`) for
/// a NaN, infinite or out-of-range coordinate, or a model too small for its scale or position.
void check_coordinates(const Mesh& mesh);

/// Checks a mesh against docs/design.md §6 and builds its topology. Throws InvalidInput (one line, no
/// file name: the caller adds it) for: no faces, too many faces, vertex indices out of range,
/// coordinates (check_coordinates), degenerate (zero-area) faces, duplicate faces, non-manifold edges and
/// inconsistent orientation. Isolated vertices and several connected components become warnings.
ValidatedMesh validate_mesh(const Mesh& mesh, const ValidationOptions& options = {});

}  // namespace tessella
