// Lawson's reweighting (optimize/internal/lawson_weights.h) on a minimax fit whose answer is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Dense>

#include "optimize/internal/lawson_weights.h"

namespace tessella {
namespace {

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

TEST(LawsonWeights, one_update_from_uniform_weights_is_proportional_to_the_residuals_with_mean_one) {
  std::vector<double> weights(4, 1.0);
  internal::update_lawson_weights({1.0, 2.0, 3.0, 6.0}, 1.0, weights);  // mean residual 3
  EXPECT_NEAR(mean(weights), 1.0, 1e-15);
  const double residual[] = {1.0, 2.0, 3.0, 6.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(weights[i], residual[i] / 3.0, 1e-15);
}

TEST(LawsonWeights, a_zero_residual_keeps_a_floored_weight_so_that_it_can_come_back) {
  std::vector<double> weights(3, 1.0);
  internal::update_lawson_weights({0.0, 1.0, 1.0}, 1.0, weights);
  EXPECT_GT(weights[0], 0.0);
  EXPECT_NEAR(weights[0] / weights[1], internal::kLawsonResidualFloor, 1e-15);
}

// The best straight line to y = x² on [0, 1] in the maximum norm is y = x − 1/8 (the error
// equioscillates at 0, ½ and 1, all on the grid), with error 1/8; least squares leaves about 1/6 at
// the ends. Weighted least squares with Lawson's weights must approach 1/8.
TEST(LawsonWeights, reweighted_least_squares_approaches_the_chebyshev_line_of_a_parabola) {
  const int n = 21;
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / (n - 1);
    A(i, 0) = 1.0, A(i, 1) = x, y(i) = x * x;
  }
  std::vector<double> weights(n, 1.0), residual(n);
  auto fit = [&] {
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) w(i) = weights[i];
    const Eigen::VectorXd c = (A.transpose() * w.asDiagonal() * A).ldlt().solve(A.transpose() * w.asDiagonal() * y);
    for (int i = 0; i < n; ++i) residual[i] = std::abs(A.row(i).dot(c) - y(i));
    return *std::max_element(residual.begin(), residual.end());
  };
  const double least_squares = fit();
  EXPECT_GT(least_squares, 0.15);
  double max_error = least_squares;
  for (int step = 0; step < 200; ++step) {
    internal::update_lawson_weights(residual, 1.0, weights);
    max_error = fit();
  }
  EXPECT_NEAR(max_error, 0.125, 0.125 * 1e-3);
  EXPECT_NEAR(mean(weights), 1.0, 1e-12);
}

}  // namespace
}  // namespace tessella
