#include "optimize/internal/skew_lm.h"

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace tessella::internal {

BlockHessian::BlockHessian(int vertex_count, const std::vector<std::vector<int>>& stencils) {
  std::vector<std::vector<int>> columns(vertex_count);
  for (int v = 0; v < vertex_count; ++v) columns[v].push_back(v);
  for (const std::vector<int>& stencil : stencils)
    for (int a : stencil)
      for (int b : stencil) columns[a].push_back(b);
  row_start_.assign(vertex_count + 1, 0);
  diagonal_.resize(vertex_count);
  for (int v = 0; v < vertex_count; ++v) {
    std::sort(columns[v].begin(), columns[v].end());
    columns[v].erase(std::unique(columns[v].begin(), columns[v].end()), columns[v].end());
    row_start_[v + 1] = row_start_[v] + static_cast<int>(columns[v].size());
  }
  column_.reserve(row_start_.back());
  for (int v = 0; v < vertex_count; ++v) {
    diagonal_[v] = static_cast<int>(column_.size()) +
                   static_cast<int>(std::lower_bound(columns[v].begin(), columns[v].end(), v) -
                                    columns[v].begin());
    column_.insert(column_.end(), columns[v].begin(), columns[v].end());
  }
  blocks_.assign(column_.size(), Eigen::Matrix3d::Zero());
}

int BlockHessian::find(int row, int column) const {
  const auto begin = column_.begin() + row_start_[row], end = column_.begin() + row_start_[row + 1];
  const auto found = std::lower_bound(begin, end, column);
  return found != end && *found == column ? static_cast<int>(found - column_.begin()) : -1;
}

void BlockHessian::set_zero() {
  for (Eigen::Matrix3d& b : blocks_) b.setZero();
}

void BlockHessian::multiply(const VertexMatrix& x, const std::vector<Eigen::Matrix3d>& projector,
                            const VertexMatrix& damping, VertexMatrix& y) const {
  const int n = vertex_count();
  // Projected input first, so each block is applied once.
  VertexMatrix px(n, 3);
  for (int v = 0; v < n; ++v) px.row(v) = (projector[v] * x.row(v).transpose()).transpose();
  for (int v = 0; v < n; ++v) {
    Eigen::Vector3d sum = damping.row(v).transpose().cwiseProduct(px.row(v).transpose());
    for (int k = row_start_[v]; k < row_start_[v + 1]; ++k)
      sum.noalias() += blocks_[k] * px.row(column_[k]).transpose();
    const Eigen::Vector3d xv = x.row(v).transpose();
    y.row(v) = (projector[v] * sum + xv - projector[v] * xv).transpose();
  }
}

double BlockHessian::quadratic(const VertexMatrix& x) const {
  double sum = 0.0;
  for (int v = 0; v < vertex_count(); ++v) {
    Eigen::Vector3d hx = Eigen::Vector3d::Zero();
    for (int k = row_start_[v]; k < row_start_[v + 1]; ++k)
      hx.noalias() += blocks_[k] * x.row(column_[k]).transpose();
    sum += x.row(v).dot(hx.transpose());
  }
  return sum;
}

namespace {

double dot(const VertexMatrix& a, const VertexMatrix& b) { return (a.array() * b.array()).sum(); }

// Solves A δ = b, A = P (H + diag(damping)) P + (I − P), by conjugate gradients preconditioned with
// the inverses of A's diagonal blocks; stops as Ceres' CG does for a Levenberg–Marquardt step
// (the quadratic model's relative decrease, η = 0.1) or after max_iterations.
void solve_step(const BlockHessian& H, const std::vector<Eigen::Matrix3d>& projector,
                const VertexMatrix& damping, const VertexMatrix& b, int max_iterations,
                VertexMatrix& x) {
  const int n = H.vertex_count();
  std::vector<Eigen::Matrix3d> inverse(n);
  for (int v = 0; v < n; ++v) {
    const Eigen::Matrix3d& P = projector[v];
    const Eigen::Matrix3d block =
        P * (H.diagonal(v) + Eigen::Matrix3d(damping.row(v).asDiagonal())) * P +
        (Eigen::Matrix3d::Identity() - P);
    inverse[v] = block.inverse();
  }
  auto precondition = [&](const VertexMatrix& r, VertexMatrix& z) {
    for (int v = 0; v < n; ++v) z.row(v) = (inverse[v] * r.row(v).transpose()).transpose();
  };
  x.setZero(n, 3);
  VertexMatrix r = b, z(n, 3), p(n, 3), q(n, 3);
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  double q0 = 0.0;
  constexpr double q_tolerance = 0.1;
  for (int i = 1; i <= max_iterations && rz > 0.0; ++i) {
    H.multiply(p, projector, damping, q);
    const double pq = dot(p, q);
    if (!(pq > 0.0)) break;
    const double alpha = rz / pq;
    x += alpha * p;
    r -= alpha * q;
    // Q(x) = ½ xᵀAx − bᵀx = −½ xᵀ(b + r).
    const double q1 = -0.5 * dot(x, b + r);
    if (i * (q1 - q0) / q1 < q_tolerance) break;
    q0 = q1;
    precondition(r, z);
    const double rz_next = dot(r, z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
}

// Exact steps: A = P (H + diag(damping)) P + (I − P) as a scalar sparse matrix (lower triangle)
// with the block pattern of H, factorised by LDLᵀ; the fill-reducing ordering and symbolic
// analysis are done once, since the pattern never changes.
class ExactStepSolver {
 public:
  explicit ExactStepSolver(const BlockHessian& H) {
    const int n = H.vertex_count();
    std::vector<Eigen::Triplet<double>> entries;
    for (int v = 0; v < n; ++v)
      for (int k = H.row_start()[v]; k < H.row_start()[v + 1]; ++k)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (3 * H.columns()[k] + j <= 3 * v + i)
              entries.emplace_back(3 * v + i, 3 * H.columns()[k] + j, 1.0);
    matrix_.resize(3 * n, 3 * n);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();
    solver_.analyzePattern(matrix_);
  }

  bool solve(const BlockHessian& H, const std::vector<Eigen::Matrix3d>& projector,
             const VertexMatrix& damping, const VertexMatrix& b, VertexMatrix& x) {
    const int n = H.vertex_count();
    for (int k = 0; k < matrix_.nonZeros(); ++k) matrix_.valuePtr()[k] = 0.0;
    for (int v = 0; v < n; ++v)
      for (int k = H.row_start()[v]; k < H.row_start()[v + 1]; ++k) {
        const int w = H.columns()[k];
        if (w > v) continue;
        Eigen::Matrix3d block = projector[v] * H.stored(k) * projector[w];
        if (w == v)
          block += projector[v] * Eigen::Matrix3d(damping.row(v).asDiagonal()) * projector[v] +
                   (Eigen::Matrix3d::Identity() - projector[v]);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (3 * w + j <= 3 * v + i) matrix_.coeffRef(3 * v + i, 3 * w + j) = block(i, j);
      }
    solver_.factorize(matrix_);
    if (solver_.info() != Eigen::Success) return false;
    Eigen::VectorXd rhs(3 * n);
    for (int v = 0; v < n; ++v) rhs.segment<3>(3 * v) = b.row(v).transpose();
    const Eigen::VectorXd solution = solver_.solve(rhs);
    x.resize(n, 3);
    for (int v = 0; v < n; ++v) x.row(v) = solution.segment<3>(3 * v).transpose();
    return solution.allFinite();
  }

 private:
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
};

}  // namespace

BlockLmResult block_levenberg_marquardt(
    VertexMatrix& X, BlockHessian& H, const std::vector<Eigen::Matrix3d>& projector,
    const BlockLmEvaluate& evaluate, const BlockLmOptions& options,
    const std::function<void(const BlockLmIteration&)>& record) {
  BlockLmResult result;
  const int n = static_cast<int>(X.rows());
  VertexMatrix gradient(n, 3);
  double cost = 0.0;
  H.set_zero();
  gradient.setZero();
  if (!evaluate(X, cost, &H, &gradient)) {
    result.failed = true;
    return result;
  }
  result.initial_cost = result.final_cost = cost;
  record({.iteration = 0, .cost = cost, .is_accepted = true});

  double radius = options.initial_radius, decrease_factor = 2.0;
  constexpr double min_diagonal = 1e-6, max_diagonal = 1e32, max_radius = 1e16, min_radius = 1e-32,
                   min_relative_decrease = 1e-3;
  VertexMatrix damping(n, 3), step(n, 3), candidate(n, 3), projected_gradient(n, 3);
  std::unique_ptr<ExactStepSolver> exact;
  if (options.exact_steps) exact = std::make_unique<ExactStepSolver>(H);
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    for (int v = 0; v < n; ++v)
      projected_gradient.row(v) = (projector[v] * gradient.row(v).transpose()).transpose();
    if (projected_gradient.cwiseAbs().maxCoeff() <= options.gradient_tolerance) break;
    for (int v = 0; v < n; ++v)
      for (int k = 0; k < 3; ++k)
        damping(v, k) = std::clamp(H.diagonal(v)(k, k), min_diagonal, max_diagonal) / radius;
    if (exact) {
      if (!exact->solve(H, projector, damping, -projected_gradient, step)) step.setZero(n, 3);
    } else {
      solve_step(H, projector, damping, -projected_gradient, options.max_cg_iterations, step);
    }
    for (int v = 0; v < n; ++v) step.row(v) = (projector[v] * step.row(v).transpose()).transpose();
    // Decrease the undamped Gauss–Newton model promises.
    const double predicted = -(dot(gradient, step) + 0.5 * H.quadratic(step));
    candidate = X + step;
    double candidate_cost = std::numeric_limits<double>::infinity();
    const bool admissible =
        predicted > 0.0 && evaluate(candidate, candidate_cost, nullptr, nullptr);
    const double ratio = admissible ? (cost - candidate_cost) / predicted : -1.0;
    result.iterations = iteration;
    if (admissible && ratio > min_relative_decrease) {
      const double previous = cost;
      X = candidate;
      H.set_zero();
      gradient.setZero();
      evaluate(X, cost, &H, &gradient);
      result.final_cost = cost;
      radius =
          std::min(max_radius, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3)));
      decrease_factor = 2.0;
      record({.iteration = iteration, .cost = cost, .is_accepted = true});
      if (std::abs(previous - cost) <= options.function_tolerance * previous) break;
    } else {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
      record({.iteration = iteration,
              .cost = admissible ? candidate_cost : std::numeric_limits<double>::infinity(),
              .is_accepted = false});
      if (radius < min_radius) break;
    }
  }
  return result;
}

}  // namespace tessella::internal
