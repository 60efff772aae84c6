#pragma once
#include <vector>

namespace tessella::internal {

/// Residuals below this share of the scale count as this much, so that a weight never reaches 0 and
/// a term that was met can come back when it is not.
inline constexpr double kLawsonResidualFloor = 1e-3;

/// Lawson's rule for a minimax fit by weighted least squares (Lawson 1961; Rice & Usow 1968): each
/// weight is multiplied by its term's residual, `residual[i] / scale` (at least the floor), and the
/// weights are renormalised to mean 1. Repeated with a least-squares solve between updates, the
/// weights gather on the terms whose residuals are largest, and the fit tends to the one whose
/// largest residual is least. The loop polishes a stalled merge attempt this way (docs/design.md
/// §3.2): ε bounds the worst joint, which least squares does not minimise.
void update_lawson_weights(const std::vector<double>& residual, double scale, std::vector<double>& weights);

}  // namespace tessella::internal
