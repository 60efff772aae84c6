#pragma once
#include <vector>

#include "optimize/internal/planar_triangle.h"

namespace tessella::internal {

/// One alternating-Procrustes step for a class: aligns each member to `shape` (its best planar
/// match), averages the aligned corners and returns the re-canonicalised mean. `sum_before` gets
/// the class's summed distance to `shape`. Members are visited in the given order, so the result
/// is deterministic.
CanonicalTriangle procrustes_step(const std::vector<const PlanarTriangle*>& members,
                                  const CanonicalTriangle& shape, bool allow_mirror, double& sum_before);

/// Iterates procrustes_step until the sum falls by less than relative_tolerance (or
/// max_iterations); never returns a shape with a higher sum than `shape`.
CanonicalTriangle refine_canonical(const std::vector<const PlanarTriangle*>& members,
                                   const CanonicalTriangle& shape, bool allow_mirror, int max_iterations,
                                   double relative_tolerance, double& sum, int& iterations);

}  // namespace tessella::internal
