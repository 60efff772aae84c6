#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace tessella::internal {

/// The global solve of docs/design.md §3.2 over vertex positions p (3V unknowns, x y z interleaved):
///   Σ_f Σ_{edges ab of f} w_ab |(p_a − p_b) − (ĉ_a − ĉ_b)|²      (gradient matching)
/// + α Σ_f (n_f · (c_f − x_f))²                                      (surface proximity)
/// + β Σ_boundary |(I − d dᵀ)(p_l − y_l)|²                            (boundary proximity)
/// + Σ_held γ_v (n_v · (p_v − q_v))² + κ_v |p_v − q_v|²               (vertex holds: the surface
///                                                                     band, pinned corners)
/// + μ Σ_v |p_v − p_v⁰|²                                              (tiny, keeps it definite)
/// Solved by preconditioned conjugate gradients, matrix-free on the 3V unknowns; the preconditioner
/// factors two scalar V × V matrices (normal and tangential displacements, CHOLMOD supernodal) whose
/// pattern is fixed by F: one symbolic analysis, numeric factorisations only when α, β or the edge
/// weights change. Parallel (TBB) with every output summed in a fixed order: results do not depend
/// on the thread count.
class PoissonSystem {
 public:
  PoissonSystem(const Eigen::MatrixX3i& F, int vertex_count);
  ~PoissonSystem();

  struct Terms {
    const Eigen::MatrixXd* targets = nullptr;        ///< #F × 9 target corners ĉ (corner k ↔ F(f,k))
    const Eigen::MatrixX3d* edge_weights = nullptr;  ///< #F × 3, weight of edge k→k+1 of face f; none: ⅓
    /// The edge weights change every solve (Lawson's polish): factors of earlier weights may
    /// precondition for up to a few solves, as when only the band's holds moved.
    bool edge_weights_vary = false;
    const Eigen::MatrixX3d* face_normals = nullptr;  ///< #F × 3, n_f (unit)
    const Eigen::MatrixX3d* face_feet = nullptr;     ///< #F × 3, x_f
    double alpha = 0.0;
    const std::vector<int>* boundary_vertices = nullptr;
    const Eigen::MatrixX3d* boundary_points = nullptr;      ///< per boundary vertex, y_l
    const Eigen::MatrixX3d* boundary_directions = nullptr;  ///< per boundary vertex, d_l (unit)
    double beta = 0.0;
    /// Optional, per boundary vertex: its own β (replaces `beta` there), e.g. stiffer where a
    /// vertex has left the surface band around the boundary curve.
    const std::vector<double>* boundary_weights = nullptr;
    /// Optional vertex holds (each vertex at most once): the normal part of p_v − q_v weighted by
    /// γ_v (a vertex held at the surface band's edge, free to slide), all of it by κ_v (a pin).
    struct Hold {
      int vertex = 0;
      Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< q_v
      Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< n_v (unit)
      double normal_weight = 0.0;                        ///< γ_v
      double full_weight = 0.0;                          ///< κ_v
    };
    const std::vector<Hold>* holds = nullptr;
    const Eigen::MatrixX3d* anchor = nullptr;  ///< p⁰ for the μ term
    double mu = 1e-9;
  };

  /// Assembles, factorises (numerically) and solves; returns the new positions (#V × 3).
  /// Throws std::runtime_error if the factorisation fails.
  Eigen::MatrixX3d solve(const Terms& terms);

  /// Seconds spent in the last solve's assembly, factorisation and back-substitution.
  double assembly_seconds() const { return assembly_seconds_; }
  double factor_seconds() const { return factor_seconds_; }
  double solve_seconds() const { return solve_seconds_; }
  /// Conjugate-gradient steps of the last solve.
  int solver_iterations() const;
  /// Numeric factorisations of a preconditioner since construction (the split trial's count too):
  /// unchanged by a solve that reused the factors.
  int factorisations() const;

 private:
  struct Impl;
  class Operator;
  bool refactor_if_changed(double alpha, double mu, const std::vector<double>& boundary_beta, bool weights_vary);
  std::unique_ptr<Impl> impl_;
  double assembly_seconds_ = 0.0, factor_seconds_ = 0.0, solve_seconds_ = 0.0;
};

}  // namespace tessella::internal
