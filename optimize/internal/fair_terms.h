#pragma once
// The terms of skew fairing's objective (seed eq. 4.10 plus the face-turn barrier and the surface
// tolerance band), stated once: every solver of fair_skew — internal::block_levenberg_marquardt and
// the Ceres reference (optimize/internal/fair_reference.h) — evaluates these functions and nothing
// else. Positions are in fair_skew's working frame (unit mean edge length).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "optimize/internal/skew_edge.h"
#include "optimize/internal/skew_lm.h"
#include "optimize/skew_energy.h"

namespace tessella::internal {

/// One interior edge (u, v) between faces (u, v, p) and (v, u, q).
struct FairEdgeTerm {
  int edge = 0;
  std::array<int, 4> vertex = {0, 0, 0, 0};  ///< u, v, p, q
  /// Input orientations of the two faces: a step that turns either over is refused (the skew
  /// energy uses unsigned areas and would not notice a fold).
  Eigen::Vector3d normal_p = Eigen::Vector3d::Zero(), normal_q = Eigen::Vector3d::Zero();
};

/// The face-turn barrier of one face: γ (1/cos θ − 1), θ its turn from the unit input normal.
struct FairFaceTerm {
  std::array<int, 3> vertex = {0, 0, 0};
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Where the proximity terms hold one free vertex during a solve (refreshed between solves).
struct FairAnchor {
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();  ///< closest input point p_v
  /// The offsets x − p_v that count for α: n nᵀ (the seed's normal offset) when p_v lies inside
  /// the input, I − t tᵀ when it lies on the input boundary (t: that edge's direction), so that a
  /// vertex cannot leave the surface across its boundary for free.
  Eigen::Matrix3d offset_projector = Eigen::Matrix3d::Zero();
  bool has_boundary_term = false;  ///< a boundary vertex under β
  Eigen::Vector3d boundary_origin = Eigen::Vector3d::Zero();  ///< y_1 of eq. 4.10
  /// d of eq. 4.10: the closest input boundary edge's unit direction; zero at a held corner (the
  /// whole offset counts).
  Eigen::Vector3d boundary_direction = Eigen::Vector3d::Zero();
};

/// Residual rows per anchored vertex: 3 surface (α), 1 band, 3 boundary (β).
constexpr int fair_anchor_residual_count = 7;
using FairAnchorJacobian = Eigen::Matrix<double, fair_anchor_residual_count, 3, Eigen::RowMajor>;

struct FairTerms {
  SkewMapping mapping = SkewMapping::min;
  double parallelogram_length = 1.0;  ///< working frame
  double face_turn_weight = 0.1;
  double alpha = 50.0, beta = 50.0;
  /// Surface tolerance band (working frame; 0: none): an offset |P (x − p)| beyond band_hold costs
  /// band_weight (offset − band_hold)², so that the solve itself stays inside the tolerance.
  double band_hold = 0.0;
  double band_weight = 0.0;
  std::vector<FairEdgeTerm> edges;
  std::vector<char> uses_rotation;  ///< per edge term: the `min` mapping's current choice
  std::vector<FairFaceTerm> faces;
  std::vector<int> anchored;        ///< free vertices with proximity terms
  std::vector<FairAnchor> anchors;  ///< per vertex (used for the anchored ones)
};

/// The residuals of edge term `k` at corners x (u, v, p, q): skew_edge_residual_count rows
/// (parallelogram_residual_count for the parallelogram rule, the rest zero). False when the step
/// is refused: a face turned over or degenerate.
bool fair_edge_residuals(const FairTerms& terms, int k, const std::array<Eigen::Vector3d, 4>& x,
                         double* residuals, SkewEdgeJacobian* jacobian);

/// The face-turn residual of face term `k`; false when the face is degenerate or turned by 90°.
bool fair_face_residual(const FairTerms& terms, int k, const std::array<Eigen::Vector3d, 3>& x,
                        double& residual, Eigen::Matrix<double, 1, 9>* gradient);

/// The proximity residuals of anchored vertex v at x: √α P (x − p), the band's hinge, and
/// √β (I − d dᵀ)(x − y_1) (rows of an inactive term are zero).
void fair_anchor_residuals(const FairTerms& terms, int v, const Eigen::Vector3d& x,
                           double* residuals, FairAnchorJacobian* jacobian);

/// The vertex sets the terms couple, for BlockHessian's pattern.
std::vector<std::vector<int>> fair_stencils(const FairTerms& terms);

/// block_levenberg_marquardt's evaluate for these terms, with block indices resolved once in H.
class FairAssembly {
 public:
  FairAssembly(const FairTerms& terms, int vertex_count);
  BlockHessian& hessian() { return hessian_; }
  /// ½ Σ r² at X; with H, also JᵀJ into H and Jᵀr into gradient. False when X is refused.
  bool evaluate(const VertexMatrix& X, double& cost, BlockHessian* H, VertexMatrix* gradient) const;

 private:
  const FairTerms& terms_;
  BlockHessian hessian_;
  std::vector<std::array<int, 16>> edge_blocks_;
  std::vector<std::array<int, 9>> face_blocks_;
  std::vector<int> anchor_blocks_;
};

}  // namespace tessella::internal
