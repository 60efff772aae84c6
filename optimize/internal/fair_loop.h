#pragma once
// fair_skew's outer loop with the inner solve left open: fair_skew() passes the block
// Levenberg–Marquardt solver, the Ceres reference (fair_reference.h) its own, so both solve the
// same terms (fair_terms.h) from the same footpoints, mappings and projections.
#include <functional>
#include <string>
#include <vector>

#include "optimize/fair_skew.h"
#include "optimize/internal/fair_terms.h"

namespace tessella::internal {

struct FairSolveRequest {
  const FairTerms& terms;
  /// Per vertex: the orthogonal projector onto its admissible moves (identity: free; zero: pinned
  /// or a held corner; a tangent plane or boundary line in on-surface mode).
  const std::vector<Eigen::Matrix3d>& projector;
  int max_iterations = 0;
  double function_tolerance = 1e-3;
  bool exact_steps = false;  ///< sparse Cholesky steps instead of conjugate gradients
  int max_cg_iterations = 10;
};

struct FairSolveOutcome {
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;  ///< ½ Σ r²
  bool failed = false;
  std::string message;  ///< why, when failed
};

/// One solve from X (updated in place); `record` after every iteration (iteration 0: the start).
using FairSolver = std::function<FairSolveOutcome(const FairSolveRequest& request, VertexMatrix& X,
                                                  const std::function<void(const BlockLmIteration&)>& record)>;

/// fair_skew with each solve done by `solver`.
FairSkewResult fair_skew_with(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options,
                              const FairSolver& solver);

}  // namespace tessella::internal
