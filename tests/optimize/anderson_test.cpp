// Anderson acceleration (optimize/internal/anderson.h) on fixed-point maps whose answer is known.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "optimize/internal/anderson.h"

namespace tessella {
namespace {

// x ← M x + b with a slow contraction (spectral radius 0.98): plain iteration needs ~1,400 steps
// for 1e-12, Anderson(5) far fewer; both must reach the fixed point (I − M)⁻¹ b.
struct LinearMap {
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
  Eigen::VectorXd fixed_point() const {
    return (Eigen::MatrixXd::Identity(M.rows(), M.cols()) - M).partialPivLu().solve(b);
  }
};

LinearMap slow_contraction(int n) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Q(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
  const Eigen::MatrixXd R = qr.householderQ();
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = 0.98 * (1.0 - 1.5 * i / n);  // in (−0.5, 0.98]
  LinearMap map{R * eigenvalues.asDiagonal() * R.transpose(), Eigen::VectorXd::LinSpaced(n, -1.0, 2.0)};
  return map;
}

int steps_to_converge(const LinearMap& map, int depth, double tolerance, Eigen::VectorXd& x) {
  internal::AndersonAcceleration anderson(depth);
  x = Eigen::VectorXd::Zero(map.b.size());
  for (int step = 1; step <= 5000; ++step) {
    const Eigen::VectorXd g = map.M * x + map.b;
    if ((g - x).norm() < tolerance) return step;
    x = depth > 0 ? anderson.next(x, g) : g;
  }
  return 5000;
}

TEST(AndersonAcceleration, reaches_the_fixed_point_of_a_slow_contraction_in_far_fewer_steps) {
  const LinearMap map = slow_contraction(40);
  const Eigen::VectorXd exact = map.fixed_point();
  Eigen::VectorXd plain, accelerated;
  const int plain_steps = steps_to_converge(map, 0, 1e-10, plain);
  const int accelerated_steps = steps_to_converge(map, 5, 1e-10, accelerated);
  EXPECT_LT((plain - exact).norm(), 1e-8);
  EXPECT_LT((accelerated - exact).norm(), 1e-8);
  EXPECT_GT(plain_steps, 500);
  EXPECT_LT(accelerated_steps * 5, plain_steps);  // at least 5× fewer
}

TEST(AndersonAcceleration, after_reset_the_next_iterate_is_the_plain_image) {
  internal::AndersonAcceleration anderson(3);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 1.0), g = Eigen::VectorXd::Constant(4, 0.5);
  anderson.next(x, g);
  anderson.next(g, 0.5 * g);
  EXPECT_EQ(anderson.history_size(), 1);
  anderson.reset();
  EXPECT_EQ(anderson.history_size(), 0);
  EXPECT_EQ(anderson.next(x, g), g);
}

}  // namespace
}  // namespace tessella
