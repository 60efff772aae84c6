#include "optimize/internal/procrustes.h"

namespace tessella::internal {

CanonicalTriangle procrustes_step(const std::vector<const PlanarTriangle*>& members,
                                  const CanonicalTriangle& shape, bool allow_mirror, double& sum_before) {
  const PlanarCanonical canonical = make_planar(shape);
  std::array<Eigen::Vector2d, 3> mean{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  sum_before = 0.0;
  for (const PlanarTriangle* t : members) {
    const PlanarMatch match = match_planar(canonical.c, t->q, allow_mirror);
    sum_before += match.squared_distance;
    const auto& sigma = kCorrespondences[match.correspondence];
    const double s = match.flipped ? -1.0 : 1.0;
    for (int l = 0; l < 3; ++l) {
      // q_l ≈ Rθ S c_σ(l): bring q_l back into the canonical's frame, S⁻¹ Rθᵀ q_l.
      const Eigen::Vector2d& q = t->q[l];
      const double x = match.cos_theta * q.x() + match.sin_theta * q.y();
      const double y = -match.sin_theta * q.x() + match.cos_theta * q.y();
      mean[sigma[l]] += Eigen::Vector2d(x, s * y);
    }
  }
  const double n = static_cast<double>(members.size());
  for (auto& m : mean) m /= n;
  const Eigen::Vector2d e1 = mean[1] - mean[0], e2 = mean[2] - mean[0];
  const double x1 = e1.norm();
  if (!(x1 > 0.0)) return shape;
  const Eigen::Vector2d u = e1 / x1;
  const double x2 = e2.dot(u);
  const double y2 = u.x() * e2.y() - u.y() * e2.x();
  if (!(y2 > 0.0)) return shape;  // the mean collapsed; keep the last good shape
  return {x1, x2, y2};
}


CanonicalTriangle refine_canonical(const std::vector<const PlanarTriangle*>& members,
                                   const CanonicalTriangle& shape, bool allow_mirror, int max_iterations,
                                   double relative_tolerance, double& sum, int& iterations) {
  CanonicalTriangle current = shape;
  iterations = 0;
  if (members.empty()) {
    sum = 0.0;
    return current;
  }
  double current_sum = 0.0;
  CanonicalTriangle next = procrustes_step(members, current, allow_mirror, current_sum);
  while (iterations < max_iterations) {
    ++iterations;
    double next_sum = 0.0;
    const CanonicalTriangle after = procrustes_step(members, next, allow_mirror, next_sum);
    if (!(next_sum <= current_sum)) break;  // rounding: keep the better one
    const bool settled = current_sum - next_sum <= relative_tolerance * current_sum;
    current = next;
    current_sum = next_sum;
    next = after;
    if (settled) break;
  }
  sum = current_sum;
  return current;
}

}  // namespace tessella::internal
