#pragma once
#include <vector>

#include "core/mesh.h"

namespace tessella {

struct WeldOptions {
  /// Vertices within this distance (model units) of an earlier kept vertex become that vertex;
  /// 0 merges only exactly coincident ones, a negative value merges none.
  double tolerance = 0.0;
};

struct WeldResult {
  Mesh mesh;                        ///< same faces in the same order, vertices renumbered
  std::vector<int> new_index;       ///< #V of the input: its vertex in `mesh`, -1 when dropped
  int merged_vertices = 0;          ///< input vertices that became an earlier one
  int unreferenced_vertices = 0;    ///< input vertices no face uses: dropped
};

/// Welds a triangle soup into a mesh: every vertex used by a face is merged into the first
/// (lowest-index) earlier kept vertex within `tolerance`, greedily in index order, so that chains
/// of near points never drift and the result is deterministic; a kept vertex keeps its exact
/// position. Vertices that no face uses are dropped. Kept vertices stay in the order of their
/// first index, so a mesh with nothing to merge or drop comes back unchanged. Faces whose corners
/// merge are kept (validate_mesh reports them as degenerate). Coordinates must be finite.
WeldResult weld_vertices(const Mesh& mesh, const WeldOptions& options = {});

/// Bounding-box diagonal of the vertices some face uses (all vertices when there are no faces):
/// stray unreferenced points do not set the scale of relative tolerances.
double used_bounding_box_diagonal(const Mesh& mesh);

}  // namespace tessella
