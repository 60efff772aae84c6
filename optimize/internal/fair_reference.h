#pragma once
// The tests' reference for fair_skew: the same outer loop and terms (fair_loop.h, fair_terms.h) with
// each solve done by Ceres (trust-region Levenberg–Marquardt, SPARSE_NORMAL_CHOLESKY on
// SuiteSparse, one thread), so that the library's own block solver can be checked against it.
#include "optimize/fair_skew.h"

namespace tessella::internal {

/// fair_skew with Ceres solves; options.linear_solver is ignored and the result reports
/// sparse_cholesky (every step is exact).
FairSkewResult fair_skew_reference(const Mesh& mesh, const Topology& topology,
                                   const FairSkewOptions& options = {});

}  // namespace tessella::internal
