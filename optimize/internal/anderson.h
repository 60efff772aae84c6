#pragma once
#include <deque>

#include <Eigen/Core>

namespace tessella::internal {

/// Anderson acceleration of a fixed-point iteration x ← G(x) (Walker & Ni 2011; Peng et al.,
/// "Anderson Acceleration for Geometry Optimization and Physics Simulation", SIGGRAPH 2018). From
/// the last `depth` residuals f_i = G(x_i) − x_i it takes the combination of the images G(x_i)
/// whose linearised residual is least:
///   γ = argmin |f_k − ΔF γ|,   x_{k+1} = G(x_k) − ΔG γ,
/// ΔF, ΔG the differences of consecutive residuals and images. The caller safeguards it (Peng et
/// al. §3.2): an accelerated iterate whose energy is higher than the last accepted one is replaced
/// by the plain G(x_k), and reset() starts the history afresh when the map itself changes (a class
/// added or removed). Deterministic: plain dense least squares on at most `depth` columns.
class AndersonAcceleration {
 public:
  explicit AndersonAcceleration(int depth) : depth_(depth) {}

  /// Forgets the history: the next call returns g as it is.
  void reset();
  /// x = the iterate G was applied to, g = G(x); returns the next iterate.
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& g);
  /// Columns in the history (0 right after reset()).
  int history_size() const { return static_cast<int>(residual_differences_.size()); }

 private:
  int depth_;
  Eigen::VectorXd last_residual_, last_image_;
  bool has_last_ = false;
  std::deque<Eigen::VectorXd> residual_differences_, image_differences_;
};

}  // namespace tessella::internal
