#pragma once
// The tests' reference for fit_canonical(): the same minimisation by another method.
#include <vector>

#include <Eigen/Core>

#include "optimize/fit_canonical.h"

namespace tessella::internal {

/// fit_canonical's minimisation by Levenberg–Marquardt (Eigen's LM, numeric Jacobian) on the
/// residuals √D(P_i, C) (defined in optimize/fit_canonical.cpp, whose polish step uses it).
CanonicalFit fit_canonical_levenberg_marquardt(const std::vector<Eigen::Matrix3d>& triangles,
                                               const CanonicalTriangle& initial,
                                               const FitCanonicalOptions& options = {});

}  // namespace tessella::internal
