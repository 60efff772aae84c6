#pragma once
// Levenberg–Marquardt on vertex positions with the Gauss–Newton matrix JᵀJ assembled explicitly
// in 3×3 vertex blocks and each step solved by block-Jacobi preconditioned conjugate gradients.
// fair_skew uses it for large meshes: Ceres' CGNR multiplies by J and Jᵀ (6×12 per edge, sized at
// run time) twice per CG iteration, while JᵀJ has fewer entries (vertex 2-rings) in fixed-size
// blocks and is assembled once per accepted step. The step rule is Ceres' LEVENBERG_MARQUARDT
// (damping diag(JᵀJ)/radius, radius update by the gain ratio) so both paths behave alike.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace tessella::internal {

using VertexMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Symmetric block-sparse matrix of 3×3 blocks with a fixed pattern built from stencils (sets of
/// vertices that one residual couples). Rows are stored in full (both triangles).
class BlockHessian {
 public:
  /// The pattern: block (a, b) for every a, b sharing a stencil, and every diagonal block.
  BlockHessian(int vertex_count, const std::vector<std::vector<int>>& stencils);
  /// Block index of (row, column); −1 when the pair is outside the pattern.
  int find(int row, int column) const;
  void set_zero();
  Eigen::Matrix3d& block(int index) { return blocks_[index]; }
  const Eigen::Matrix3d& diagonal(int vertex) const { return blocks_[diagonal_[vertex]]; }
  int vertex_count() const { return static_cast<int>(diagonal_.size()); }
  /// y = (H + diag(damping)) x with rows and columns projected: y_v = P_v Σ_w H_vw P_w x_w +
  /// (I − P_v) x_v.
  void multiply(const VertexMatrix& x, const std::vector<Eigen::Matrix3d>& projector,
                const VertexMatrix& damping, VertexMatrix& y) const;
  /// x·(H x), unprojected and undamped (the model's curvature along x).
  double quadratic(const VertexMatrix& x) const;
  /// The pattern for sparse factorisation: (row start, column) per block row, as stored.
  const std::vector<int>& row_start() const { return row_start_; }
  const std::vector<int>& columns() const { return column_; }
  const Eigen::Matrix3d& stored(int index) const { return blocks_[index]; }

 private:
  std::vector<int> row_start_, column_, diagonal_;
  std::vector<Eigen::Matrix3d> blocks_;
};

struct BlockLmOptions {
  int max_iterations = 50;
  bool exact_steps = false;  ///< sparse Cholesky (Eigen, symbolic analysis once) instead of CG
  int max_cg_iterations = 10;
  double function_tolerance = 1e-3;  ///< stop at |Δcost| ≤ this × cost on an accepted step
  double gradient_tolerance = 1e-12;
  double initial_radius = 1e4;  ///< as Ceres' initial_trust_region_radius
};

struct BlockLmIteration {
  int iteration = 0;
  double cost = 0.0;  ///< ½ Σ r² (+∞ for a refused step)
  bool is_accepted = false;
};

struct BlockLmResult {
  int iterations = 0;  ///< LM iterations, accepted or not
  double initial_cost = 0.0, final_cost = 0.0;
  bool failed = false;  ///< the start was not admissible
};

/// evaluate(X, H, gradient): cost ½ Σ r² at X; when H is given, also JᵀJ into H (set to zero
/// first by the caller's callback) and Jᵀr into gradient. Returns false when X is not admissible
/// (a face turned over): the step is refused.
using BlockLmEvaluate = std::function<bool(const VertexMatrix& X, double& cost, BlockHessian* H,
                                           VertexMatrix* gradient)>;

/// Minimises from X (updated in place). projector[v] is the 3×3 orthogonal projector onto vertex
/// v's admissible moves (identity: free, zero: pinned, a plane or line: sliding). `record` is
/// called after every iteration (iteration 0: the start).
BlockLmResult block_levenberg_marquardt(VertexMatrix& X, BlockHessian& H,
                                        const std::vector<Eigen::Matrix3d>& projector,
                                        const BlockLmEvaluate& evaluate,
                                        const BlockLmOptions& options,
                                        const std::function<void(const BlockLmIteration&)>& record);

}  // namespace tessella::internal
