#pragma once
#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

/// How the two triangles on an interior edge are put in correspondence (seed §IV.E, docs/design.md
/// §3.7).
enum class SkewMapping {
  min,            ///< per edge the smaller of reflection and rotation (keeps parameter lines)
  reflection,     ///< shared corners to themselves, apex to apex: zero for mirror-image pairs
  rotation,       ///< shared corners swapped: zero for pairs that form a parallelogram
  parallelogram,  ///< linear parallelogram rule [Touma–Gotsman], for comparison (seed Fig. 41)
};

struct SkewEnergyOptions {
  SkewMapping mapping = SkewMapping::min;
  /// Only for `parallelogram`: the length its residual is divided by (model units); 0 means the
  /// mesh's mean edge length, which makes the energy invariant under uniform scale.
  double parallelogram_length = 0.0;
};

struct SkewEnergyResult {
  double total = 0.0;          ///< Σ over interior edges of edge_error
  Eigen::VectorXd edge_error;  ///< #E; Err²(P,Q) + Err²(Q,P), 0 on boundary edges
  Eigen::VectorXd face_error;  ///< #F; sum over the face's edges (Σ = 2 total)
  Eigen::Matrix<bool, Eigen::Dynamic, 1> edge_uses_rotation;  ///< #E; the mapping `min` chose
};

/// Skew energy E_s of seed eq. 4.4: for each interior edge shared by P and Q,
/// Err²(P,Q) + Err²(Q,P) = |I − R(A)ᵀA|²_F both ways, A the affine map between the two triangles
/// laid into one plane (eq. 4.7/4.8, docs/design.md §3.7), under the chosen mapping. Dimension-free:
/// invariant under rigid motion, reflection and uniform scale; 0 exactly when each pair is
/// congruent under its mapping. Throws InvalidInput when a face adjacent to an interior edge has
/// zero area or topology does not belong to mesh.
SkewEnergyResult skew_energy(const Mesh& mesh, const Topology& topology,
                             const SkewEnergyOptions& options = {});

}  // namespace tessella
