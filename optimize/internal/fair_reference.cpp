// The only translation unit of fair_skew that includes Ceres.
#include "optimize/internal/fair_reference.h"

#include <ceres/ceres.h>

#include <algorithm>

#include "optimize/internal/fair_loop.h"

namespace tessella::internal {
namespace {

// Each cost evaluates the one statement of its term in fair_terms.h.
class EdgeCost final : public ceres::SizedCostFunction<skew_edge_residual_count, 3, 3, 3, 3> {
 public:
  EdgeCost(const FairTerms& terms, int k) : terms_(terms), k_(k) {}
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    SkewEdgeJacobian jacobian;
    if (!fair_edge_residuals(terms_, k_, {Eigen::Vector3d(x[0]), Eigen::Vector3d(x[1]), Eigen::Vector3d(x[2]), Eigen::Vector3d(x[3])},
                             residuals, jacobians ? &jacobian : nullptr))
      return false;
    for (int block = 0; jacobians && block < 4; ++block)
      if (jacobians[block]) {
        Eigen::Map<Eigen::Matrix<double, skew_edge_residual_count, 3, Eigen::RowMajor>> out(jacobians[block]);
        out = jacobian.block<skew_edge_residual_count, 3>(0, 3 * block);
      }
    return true;
  }

 private:
  const FairTerms& terms_;
  int k_;
};

class FaceCost final : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  FaceCost(const FairTerms& terms, int k) : terms_(terms), k_(k) {}
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    Eigen::Matrix<double, 1, 9> gradient;
    if (!fair_face_residual(terms_, k_, {Eigen::Vector3d(x[0]), Eigen::Vector3d(x[1]), Eigen::Vector3d(x[2])},
                            residuals[0], jacobians ? &gradient : nullptr))
      return false;
    for (int block = 0; jacobians && block < 3; ++block)
      if (jacobians[block]) {
        Eigen::Map<Eigen::RowVector3d> out(jacobians[block]);
        out = gradient.segment<3>(3 * block);
      }
    return true;
  }

 private:
  const FairTerms& terms_;
  int k_;
};

class AnchorCost final : public ceres::SizedCostFunction<fair_anchor_residual_count, 3> {
 public:
  AnchorCost(const FairTerms& terms, int v) : terms_(terms), v_(v) {}
  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    FairAnchorJacobian jacobian;
    fair_anchor_residuals(terms_, v_, Eigen::Vector3d(x[0]), residuals,
                          jacobians && jacobians[0] ? &jacobian : nullptr);
    if (jacobians && jacobians[0]) {
      Eigen::Map<FairAnchorJacobian> out(jacobians[0]);
      out = jacobian;
    }
    return true;
  }

 private:
  const FairTerms& terms_;
  int v_;
};

// A vertex restricted to x + P δ (P: the request's projector; a tangent plane or boundary line in
// on-surface mode). The tangent space keeps all three coordinates: JᵀJ is singular along the
// excluded ones, and the Levenberg–Marquardt damping keeps those steps zero.
class ProjectedManifold final : public ceres::Manifold {
 public:
  explicit ProjectedManifold(const Eigen::Matrix3d& projector) : P_(projector) {}
  int AmbientSize() const override { return 3; }
  int TangentSize() const override { return 3; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<Eigen::Vector3d> out(x_plus_delta);
    out = Eigen::Vector3d(x) + P_ * Eigen::Vector3d(delta);
    return true;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> out(jacobian);
    out = P_;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    Eigen::Map<Eigen::Vector3d> out(y_minus_x);
    out = P_ * (Eigen::Vector3d(y) - Eigen::Vector3d(x));
    return true;
  }
  bool MinusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> out(jacobian);
    out = P_;
    return true;
  }

 private:
  Eigen::Matrix3d P_;
};

class Recorder final : public ceres::IterationCallback {
 public:
  explicit Recorder(const std::function<void(const BlockLmIteration&)>& record) : record_(record) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    record_({.iteration = summary.iteration, .cost = summary.cost, .is_accepted = summary.step_is_successful});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(const BlockLmIteration&)>& record_;
};

void add_terms(const FairSolveRequest& request, VertexMatrix& X, ceres::Problem& problem) {
  const FairTerms& terms = request.terms;
  for (int k = 0; k < static_cast<int>(terms.edges.size()); ++k) {
    const std::array<int, 4>& c = terms.edges[k].vertex;
    problem.AddResidualBlock(new EdgeCost(terms, k), nullptr, X.row(c[0]).data(), X.row(c[1]).data(),
                             X.row(c[2]).data(), X.row(c[3]).data());
  }
  for (int k = 0; k < static_cast<int>(terms.faces.size()); ++k) {
    const std::array<int, 3>& c = terms.faces[k].vertex;
    problem.AddResidualBlock(new FaceCost(terms, k), nullptr, X.row(c[0]).data(), X.row(c[1]).data(),
                             X.row(c[2]).data());
  }
  for (int v : terms.anchored) problem.AddResidualBlock(new AnchorCost(terms, v), nullptr, X.row(v).data());
  for (int v = 0; v < X.rows(); ++v) {
    double* block = X.row(v).data();
    if (!problem.HasParameterBlock(block)) continue;
    const Eigen::Matrix3d& P = request.projector[v];
    if (P.isZero(0.0))
      problem.SetParameterBlockConstant(block);
    else if (!P.isIdentity(0.0))
      problem.SetManifold(block, new ProjectedManifold(P));  // owned by the problem
  }
}

FairSolveOutcome ceres_solve(const FairSolveRequest& request, VertexMatrix& X,
                             const std::function<void(const BlockLmIteration&)>& record) {
  ceres::Problem problem;
  add_terms(request, X, problem);
  Recorder recorder(record);
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.num_threads = 1;  // Ceres sums costs per thread in schedule order: keep it deterministic
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.max_num_iterations = request.max_iterations;
  options.function_tolerance = request.function_tolerance;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  options.callbacks.push_back(&recorder);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1),
          .initial_cost = summary.initial_cost,
          .final_cost = summary.final_cost,
          .failed = summary.termination_type == ceres::FAILURE,
          .message = summary.message};
}

}  // namespace

FairSkewResult fair_skew_reference(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options) {
  FairSkewResult result = fair_skew_with(mesh, topology, options, ceres_solve);
  result.linear_solver = FairLinearSolver::sparse_cholesky;
  return result;
}

}  // namespace tessella::internal
