#pragma once
#include <vector>

#include <Eigen/Core>

#include "optimize/canonical_triangle.h"

namespace tessella {

struct CanonicalFit {
  CanonicalTriangle shape;
  double total_distance = 0.0;  ///< Σ_i D(P_i, shape), model units²
  int iterations = 0;
};

struct FitCanonicalOptions {
  bool allow_mirror = true;
  int max_iterations = 100;
  double relative_tolerance = 1e-12;  ///< stop when the sum falls by less than this share
};

/// The canonical triangle of a class (docs/design.md §3.1, seed eq. 3.2): the (x1, x2, y2) minimising the
/// summed rigid distance to the class's triangles (corner rows), by alternating Procrustes: align
/// every triangle to the current canonical, average the aligned corners, re-canonicalise. Each step
/// never raises the sum. Starts from `initial`. Precondition: triangles non-empty, non-degenerate.
CanonicalFit fit_canonical(const std::vector<Eigen::Matrix3d>& triangles, const CanonicalTriangle& initial,
                           const FitCanonicalOptions& options = {});

}  // namespace tessella
