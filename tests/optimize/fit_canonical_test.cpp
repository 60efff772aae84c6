#include "optimize/fit_canonical.h"
#include "optimize/internal/fit_canonical_reference.h"

#include <gtest/gtest.h>

#include "optimize/triangle_distance.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

using testing::random_rotation;
using testing::rigidly_moved;

// A class of noisy copies of one triangle, each moved rigidly and reordered.
std::vector<Eigen::Matrix3d> noisy_class(const Eigen::Matrix3d& base, int count, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<Eigen::Matrix3d> triangles;
  const std::array<std::array<int, 3>, 3> orders{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}};
  for (int i = 0; i < count; ++i) {
    Eigen::Matrix3d t = base;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 2; ++c) t(r, c) += n(rng);
    triangles.push_back(rigidly_moved(t, random_rotation(seed * 100 + i), {i * 0.1, 2.0, -1.0}, orders[i % 3]));
  }
  return triangles;
}

double summed(const std::vector<Eigen::Matrix3d>& triangles, const CanonicalTriangle& c) {
  double sum = 0.0;
  for (const auto& t : triangles) sum += triangle_distance(canonical_corners(c), t).squared_distance;
  return sum;
}

Eigen::Matrix3d base_triangle() {
  Eigen::Matrix3d t;
  t << 0, 0, 0, 1.3, 0, 0, 0.4, 0.9, 0;
  return t;
}

TEST(FitCanonical, recovers_an_exact_class_at_zero_distance) {
  const auto triangles = noisy_class(base_triangle(), 30, 0.0, 1);
  const CanonicalFit fit = fit_canonical(triangles, {1.0, 0.5, 0.5});
  EXPECT_NEAR(fit.total_distance, 0.0, 1e-20);
  EXPECT_NEAR(summed(triangles, fit.shape), 0.0, 1e-20);
}

TEST(FitCanonical, reported_sum_equals_the_recomputed_sum_and_never_exceeds_the_start) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto triangles = noisy_class(base_triangle(), 40, 0.03, seed);
    const CanonicalTriangle start = canonicalize(triangles[0]);
    const CanonicalFit fit = fit_canonical(triangles, start);
    EXPECT_NEAR(fit.total_distance, summed(triangles, fit.shape), 1e-12);
    EXPECT_LE(fit.total_distance, summed(triangles, start) + 1e-15);
    EXPECT_GT(fit.shape.y2, 0.0);
    EXPECT_GT(fit.shape.x1, 0.0);
  }
}

TEST(FitCanonical, procrustes_reaches_a_sum_no_higher_than_levenberg_marquardt) {
  // docs/design.md §3.1: the shipped Procrustes fit (with its LM polish) reaches an equal or lower sum
  // than plain LM from the same start on classes as tight as k-means makes them (corner noise up
  // to 3 % of the size). 1e-9 relative covers LM's own stopping tolerance. (Much looser classes
  // are multi-modal: there either method can end in the better basin.)
  for (unsigned seed = 1; seed <= 12; ++seed) {
    for (bool mirror : {true, false}) {
      const auto triangles = noisy_class(base_triangle(), 50, 0.0025 * seed, seed);
      const CanonicalTriangle start = canonicalize(triangles[seed % triangles.size()]);
      const CanonicalFit procrustes = fit_canonical(triangles, start, {.allow_mirror = mirror, .max_iterations = 5000});
      const CanonicalFit lm = internal::fit_canonical_levenberg_marquardt(triangles, start, {.allow_mirror = mirror});
      EXPECT_LE(procrustes.total_distance, lm.total_distance * (1 + 1e-9) + 1e-15) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace tessella
