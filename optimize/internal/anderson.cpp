#include "optimize/internal/anderson.h"

#include <Eigen/Dense>

namespace tessella::internal {

void AndersonAcceleration::reset() {
  has_last_ = false;
  residual_differences_.clear();
  image_differences_.clear();
}

Eigen::VectorXd AndersonAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  const Eigen::VectorXd f = g - x;
  if (has_last_) {
    residual_differences_.push_back(f - last_residual_);
    image_differences_.push_back(g - last_image_);
    if (static_cast<int>(residual_differences_.size()) > depth_) {
      residual_differences_.pop_front();
      image_differences_.pop_front();
    }
  }
  last_residual_ = f;
  last_image_ = g;
  has_last_ = true;
  const int m = static_cast<int>(residual_differences_.size());
  if (m == 0 || depth_ <= 0) return g;

  // Normal equations of the m-column least squares, scaled to unit diagonal and regularised a
  // little: the columns become nearly dependent as the iteration converges.
  Eigen::MatrixXd normal(m, m);
  Eigen::VectorXd right(m);
  for (int i = 0; i < m; ++i) {
    right(i) = residual_differences_[i].dot(f);
    for (int j = 0; j <= i; ++j) normal(i, j) = normal(j, i) = residual_differences_[i].dot(residual_differences_[j]);
  }
  Eigen::VectorXd scale = normal.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd scaled = scale.asDiagonal() * normal * scale.asDiagonal();
  scaled.diagonal().array() += 1e-10;
  const Eigen::VectorXd gamma = scale.asDiagonal() * scaled.ldlt().solve(scale.asDiagonal() * right);
  if (!gamma.allFinite()) return g;
  Eigen::VectorXd result = g;
  for (int i = 0; i < m; ++i) result -= gamma(i) * image_differences_[i];
  return result;
}

}  // namespace tessella::internal
