// Skew fairing on other draws of the seed's sampling (Chapter IV §H: 200 uniform random interior
// points and 40 on the boundary, Delaunay) than the built-in examples, with `tessella fair`'s
// default surface tolerance (2 % of the diagonal). Issue 19 asks, over 20 draws per field, for a
// median ≤ 0.6 % and a worst ≤ 1.0 % of the input energy; that is not reached (bench/results/
// skew-draws.md: 0.74–0.79 % and 1.69–1.84 %): the final energy is nearly the same on every draw
// (110–170) while the input's varies 15-fold with the needles a draw happens to make, and lowering
// it further needs the surface to move (α = 10: median 0.40 %, mean deviation six times larger).
// This test holds what is reached on five draws per field, so that a change that loses it fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/topology.h"
#include "examples/examples.h"
#include "optimize/fair_skew.h"

namespace tessella {
namespace {

TEST(FairSkewDraws, five_draws_per_field_stay_near_the_seeds_floor_within_the_surface_tolerance) {
  std::vector<double> ratios;
  for (const char* field : {"bump", "saddle", "wavy"})
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Mesh mesh = algebraic_patch_draw(field, seed);
      ASSERT_EQ(mesh.V.rows(), 240) << field << seed;
      const double tolerance = 0.02 * bounding_box_diagonal(mesh);
      const FairSkewResult r = fair_skew(mesh, build_topology(mesh), {.surface_tolerance = tolerance});
      EXPECT_TRUE(r.met_surface_tolerance) << field << seed;
      EXPECT_LE(r.max_surface_deviation, tolerance) << field << seed;
      EXPECT_LT(r.ratio, 0.012) << field << seed;  // measured worst of these 15: 1.11 %
      ratios.push_back(r.ratio);
    }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LT(ratios[ratios.size() / 2], 0.0095);  // measured median: 0.86 %
}

TEST(FairSkewDraws, the_built_in_example_is_the_draw_of_the_examples_seed) {
  for (const char* field : {"bump", "saddle", "wavy", "paraboloid"}) {
    const Mesh example = make_example(field);
    const Mesh draw = algebraic_patch_draw(field, 20110901);
    EXPECT_TRUE(example.F == draw.F && example.V == draw.V) << field;
    EXPECT_FALSE(algebraic_patch_draw(field, 1).V == draw.V) << field;
  }
}

}  // namespace
}  // namespace tessella
