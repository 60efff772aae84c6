#include "optimize/internal/lawson_weights.h"

#include <algorithm>

namespace tessella::internal {

void update_lawson_weights(const std::vector<double>& residual, double scale, std::vector<double>& weights) {
  double sum = 0.0;
  for (size_t i = 0; i < weights.size(); ++i) {
    weights[i] *= std::max(residual[i] / scale, kLawsonResidualFloor);
    sum += weights[i];
  }
  if (!(sum > 0.0)) return;
  const double to_mean_one = static_cast<double>(weights.size()) / sum;
  for (double& w : weights) w *= to_mean_one;
}

}  // namespace tessella::internal
