#include "optimize/internal/skew_lm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace tessella::internal {
namespace {

// Stencils of a small vertex chain with a triple, so that the pattern has gaps.
const std::vector<std::vector<int>> stencils = {{0, 1}, {1, 2, 3}, {3, 4}, {4, 5}};

TEST(BlockHessian, pattern_and_projected_damped_product_match_a_dense_matrix) {
  BlockHessian H(6, stencils);
  EXPECT_GE(H.find(1, 3), 0);
  EXPECT_GE(H.find(3, 1), 0);
  EXPECT_EQ(H.find(0, 2), -1);
  EXPECT_EQ(H.find(0, 5), -1);
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(18, 18);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      if (const int k = H.find(a, b); k >= 0)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            dense(3 * a + i, 3 * b + j) = H.block(k)(i, j) = normal(random);
  std::vector<Eigen::Matrix3d> projector(6, Eigen::Matrix3d::Identity());
  projector[2].setZero();                                                      // pinned
  projector[4] = Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal().toDenseMatrix();  // a plane
  VertexMatrix x(6, 3), damping(6, 3), y(6, 3);
  for (int v = 0; v < 6; ++v)
    for (int k = 0; k < 3; ++k) {
      x(v, k) = normal(random);
      damping(v, k) = std::abs(normal(random));
    }
  H.multiply(x, projector, damping, y);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(18, 18);
  for (int v = 0; v < 6; ++v) P.block<3, 3>(3 * v, 3 * v) = projector[v];
  Eigen::VectorXd flat(18), d(18);
  for (int v = 0; v < 6; ++v) {
    flat.segment<3>(3 * v) = x.row(v).transpose();
    d.segment<3>(3 * v) = damping.row(v).transpose();
  }
  const Eigen::MatrixXd A =
      P * (dense + Eigen::MatrixXd(d.asDiagonal())) * P + Eigen::MatrixXd::Identity(18, 18) - P;
  const Eigen::VectorXd expected = A * flat;
  for (int v = 0; v < 6; ++v)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(y(v, k), expected(3 * v + k), 1e-12);
  EXPECT_NEAR(H.quadratic(x), flat.dot(dense * flat), 1e-12);
}

// Springs between stencil neighbours toward offsets o_ab (x_b − x_a = o_ab) and an anchor on
// vertex 0: a linear least-squares problem with a known minimiser, reached in few steps; a pinned
// vertex stays, a vertex sliding in a plane keeps its normal coordinate.
TEST(BlockLevenbergMarquardt, solves_linear_least_squares_and_respects_projectors) {
  const int n = 6;
  const std::vector<std::pair<int, int>> springs = {{0, 1}, {1, 2}, {2, 3}, {1, 3}, {3, 4}, {4, 5}};
  Eigen::Matrix<double, 6, 3> target;
  target << 0, 0, 0, 1, 0, 0, 2, 1, 0, 2, 2, 1, 3, 2, 1, 4, 3, 2;
  auto evaluate = [&](const VertexMatrix& X, double& cost, BlockHessian* H, VertexMatrix* g) {
    double sum = (X.row(0) - target.row(0)).squaredNorm();
    if (H) {
      g->row(0) += X.row(0) - target.row(0);
      H->block(H->find(0, 0)) += Eigen::Matrix3d::Identity();
    }
    for (const auto& [a, b] : springs) {
      const Eigen::RowVector3d r = (X.row(b) - X.row(a)) - (target.row(b) - target.row(a));
      sum += r.squaredNorm();
      if (!H) continue;
      g->row(b) += r;
      g->row(a) -= r;
      H->block(H->find(a, a)) += Eigen::Matrix3d::Identity();
      H->block(H->find(b, b)) += Eigen::Matrix3d::Identity();
      H->block(H->find(a, b)) -= Eigen::Matrix3d::Identity();
      H->block(H->find(b, a)) -= Eigen::Matrix3d::Identity();
    }
    cost = 0.5 * sum;
    return true;
  };
  BlockHessian H(n, stencils);
  std::vector<Eigen::Matrix3d> free(n, Eigen::Matrix3d::Identity());
  VertexMatrix X = VertexMatrix::Zero(n, 3);
  std::vector<BlockLmIteration> steps;
  const BlockLmResult result = block_levenberg_marquardt(
      X, H, free, evaluate, {.max_iterations = 50, .max_cg_iterations = 40},
      [&](const BlockLmIteration& step) { steps.push_back(step); });
  EXPECT_FALSE(result.failed);
  EXPECT_LT(result.final_cost, 1e-16 * result.initial_cost);
  EXPECT_LT((X - VertexMatrix(target)).cwiseAbs().maxCoeff(), 1e-6);
  ASSERT_FALSE(steps.empty());
  for (size_t i = 1; i < steps.size(); ++i)
    if (steps[i].is_accepted) { EXPECT_LE(steps[i].cost, steps[i - 1].cost * (1.0 + 1e-15)); }

  std::vector<Eigen::Matrix3d> constrained = free;
  constrained[5].setZero();
  constrained[4] = Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal().toDenseMatrix();
  VertexMatrix Y = VertexMatrix::Constant(n, 3, 0.5);
  block_levenberg_marquardt(Y, H, constrained, evaluate,
                            {.max_cg_iterations = 40, .function_tolerance = 1e-14},
                            [](const BlockLmIteration&) {});
  EXPECT_EQ(Y.row(5), Eigen::RowVector3d::Constant(0.5));
  EXPECT_EQ(Y(4, 2), 0.5);
  // The constrained minimum: the gradient has no component along any admissible move.
  double cost = 0.0;
  VertexMatrix gradient = VertexMatrix::Zero(n, 3);
  H.set_zero();
  evaluate(Y, cost, &H, &gradient);
  for (int v = 0; v < n; ++v)
    EXPECT_LT((constrained[v] * gradient.row(v).transpose()).norm(), 1e-6) << v;
  EXPECT_GT(gradient.row(5).norm(), 1e-3);  // the pin holds against a force
}

}  // namespace
}  // namespace tessella::internal
