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

/// Checks a mesh against docs/design.md (first design §8) and builds its topology. Throws InvalidInput (one line, no
/// file name: the caller adds it) for: no faces, too many faces, vertex indices out of range,
/// NaN/Inf coordinates, degenerate (zero-area) faces, duplicate faces, non-manifold edges and
/// inconsistent orientation. Isolated vertices and several connected components become warnings.
ValidatedMesh validate_mesh(const Mesh& mesh, const ValidationOptions& options = {});

}  // namespace tessella
