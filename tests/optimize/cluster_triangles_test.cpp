#include "optimize/cluster_triangles.h"

#include <limits>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/topology.h"
#include "optimize/place_panels.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

// A gently curved, irregular sheet: every triangle differs a little.
Mesh wavy_jittered_grid(int n, unsigned seed) {
  Mesh mesh = testing::square_grid(n, n, 1.0 / n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.2 / n, 0.2 / n);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    mesh.V(v, 0) += u(rng);
    mesh.V(v, 1) += u(rng);
    mesh.V(v, 2) = 0.1 * std::sin(3 * mesh.V(v, 0)) * std::cos(2 * mesh.V(v, 1));
  }
  return mesh;
}

TEST(ClusterTriangles, a_grid_of_two_shapes_is_recovered_with_two_classes_at_zero_distance) {
  // Rectangles 1 × 0.6 split alternately along both diagonals: the four right triangles are all
  // congruent... so stretch every other column to make exactly two shapes.
  Mesh mesh = testing::square_grid(6, 5, 1.0);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const double i = mesh.V(v, 0);
    mesh.V(v, 0) = std::floor(i / 2) * 3.0 + (static_cast<int>(i) % 2 == 1 ? 1.0 : 0.0);
  }
  // Columns alternate widths 1 and 2, rows height 1: right triangles 1×1 and 2×1.
  const ClusterResult one = cluster_triangles(mesh, {.types = 1});
  EXPECT_GT(one.total_distance, 1e-3);
  const ClusterResult two = cluster_triangles(mesh, {.types = 2});
  EXPECT_NEAR(two.total_distance, 0.0, 1e-20);
  std::vector<int> count(2, 0);
  for (int t : two.type_of_face) ++count[t];
  EXPECT_EQ(count[0] + count[1], mesh.F.rows());
  EXPECT_GT(count[0], 0);
  EXPECT_GT(count[1], 0);
}

TEST(ClusterTriangles, a_regular_grid_is_one_class_at_zero_distance) {
  const ClusterResult result = cluster_triangles(testing::square_grid(8, 8, 0.5), {.types = 1});
  EXPECT_NEAR(result.total_distance, 0.0, 1e-20);
}

TEST(ClusterTriangles, adding_a_class_never_raises_the_summed_distance) {
  const Mesh mesh = wavy_jittered_grid(14, 3);
  const ClusterResult result = cluster_triangles(mesh, {.types = 16});
  ASSERT_EQ(result.total_distance_by_types.size(), 16u);
  for (size_t k = 1; k < result.total_distance_by_types.size(); ++k)
    EXPECT_LE(result.total_distance_by_types[k], result.total_distance_by_types[k - 1] * (1 + 1e-12)) << k;
  EXPECT_LT(result.total_distance_by_types.back(), 0.5 * result.total_distance_by_types.front());
}

TEST(ClusterTriangles, the_error_sum_never_rises_across_kmeans_iterations) {
  const Mesh mesh = wavy_jittered_grid(12, 4);
  CongruenceClasses classes;
  classes.set_surface(mesh);
  classes.grow_to(5, 2);  // deliberately unconverged
  double previous = classes.total_distance();
  for (int iteration = 0; iteration < 20; ++iteration) {
    classes.assign();
    const double after_assign = classes.total_distance();
    EXPECT_LE(after_assign, previous * (1 + 1e-12));
    classes.refit();
    const double after_refit = classes.total_distance();
    EXPECT_LE(after_refit, after_assign * (1 + 1e-12));
    previous = after_refit;
  }
}

TEST(ClusterTriangles, assignment_is_to_the_nearest_canonical) {
  const Mesh mesh = wavy_jittered_grid(10, 5);
  const ClusterResult result = cluster_triangles(mesh, {.types = 6});
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const double own = triangle_distance(canonical_corners(result.types[result.type_of_face[f]]), face_corners(mesh, f))
                           .squared_distance;
    for (const auto& type : result.types)
      EXPECT_LE(own, triangle_distance(canonical_corners(type), face_corners(mesh, f)).squared_distance * (1 + 1e-9) + 1e-18);
  }
}

// Assignment scans only the classes whose longest edge is near the face's; it must still pick what a
// scan of every class picks: the least distance, exact ties to the lower index. Many classes, ten
// of them added twice from the same face (exact twins, which their seed faces tie at distance 0).
TEST(ClusterTriangles, assignment_with_many_classes_and_exact_ties_is_the_full_scan_argmin) {
  const Mesh mesh = wavy_jittered_grid(16, 11);
  CongruenceClasses classes;
  classes.set_surface(mesh);
  classes.grow_to(40, 5);
  std::vector<int> seeds;
  for (int i = 0; i < 10; ++i) {
    const int f = 37 * i + 5;
    seeds.push_back(f);
    classes.add_class_from_face(f);
    classes.add_class_from_face(f);
  }
  classes.assign();
  const std::vector<CanonicalTriangle>& types = classes.types();
  auto same_shape = [&](size_t a, size_t b) {
    return types[a].x1 == types[b].x1 && types[a].x2 == types[b].x2 && types[a].y2 == types[b].y2;
  };
  for (int f = 0; f < mesh.F.rows(); ++f) {
    double least = std::numeric_limits<double>::infinity();
    for (const CanonicalTriangle& type : types)
      least = std::min(least, triangle_distance(canonical_corners(type), face_corners(mesh, f)).squared_distance);
    const int own = classes.type_of_face()[f];
    const double d = triangle_distance(canonical_corners(types[own]), face_corners(mesh, f)).squared_distance;
    EXPECT_LE(d, least * (1 + 1e-9) + 1e-18) << "face " << f;
    EXPECT_NEAR(classes.distance_of_face()[f], d, 1e-9 * d + 1e-18) << "face " << f;
    for (int k = 0; k < own; ++k) EXPECT_FALSE(same_shape(k, own)) << "face " << f << ": a twin with a lower index";
  }
  for (int i = 0; i < 10; ++i) {
    const int twin = 40 + 2 * i;  // each seed face sits at distance 0 from both twins: the first
    ASSERT_TRUE(same_shape(twin, twin + 1));
    EXPECT_EQ(classes.type_of_face()[seeds[i]], twin) << "seed " << i;
  }
}

// Removing a class moves each member to its nearest other class. Its removal misfit is the largest
// distance of a face in the classes that take those members, once they are refitted by the given
// Procrustes steps: from a fresh assignment, exactly what removing the class and refitting shows
// on those classes; removing itself refits nothing.
TEST(ClusterTriangles, removal_misfit_is_the_worst_fit_left_in_the_classes_that_take_the_members) {
  CongruenceClasses classes;
  classes.set_surface(wavy_jittered_grid(10, 7));
  classes.grow_to(6, 50);
  classes.assign();  // every face at its nearest canonical
  const std::vector<double> misfit = classes.removal_misfits(4);
  ASSERT_EQ(misfit.size(), 6u);
  const double before = classes.total_distance();
  for (int k = 0; k < 6; ++k) {
    CongruenceClasses trial = classes.copy();
    trial.remove_class(k);
    ASSERT_EQ(trial.type_count(), 5);
    for (int j = 0, kept = 0; j < 6; ++j) {  // removing refits nothing
      if (j == k) continue;
      EXPECT_EQ(trial.types()[kept].x1, classes.types()[j].x1);
      EXPECT_EQ(trial.types()[kept].y2, classes.types()[j].y2);
      ++kept;
    }
    // The classes that took members (indices after the removal), and the faces they hold.
    std::vector<char> takes(5, 0);
    for (size_t f = 0; f < trial.type_of_face().size(); ++f)
      if (classes.type_of_face()[f] == k) takes[trial.type_of_face()[f]] = 1;
    trial.refit(4);
    double worst = 0.0;
    for (size_t f = 0; f < trial.type_of_face().size(); ++f)
      if (takes[trial.type_of_face()[f]]) worst = std::max(worst, trial.distance_of_face()[f]);
    EXPECT_NEAR(misfit[k], worst, 1e-9 * worst) << "class " << k;
    for (int t : trial.type_of_face()) EXPECT_TRUE(t >= 0 && t < 5);
  }
  EXPECT_EQ(classes.type_count(), 6);  // the copies were independent
  EXPECT_EQ(classes.total_distance(), before);
  CongruenceClasses one;
  one.set_surface(wavy_jittered_grid(4, 1));
  one.grow_to(1, 10);
  EXPECT_THROW(one.remove_class(0), InvalidInput);
  EXPECT_THROW(one.removal_misfits(4), InvalidInput);
}

// A grid of exactly two shapes (right triangles 1 × 1 and 2 × 1) with a third class repeating the
// first shape: either twin can go at no misfit, the other shape only by merging the two shapes.
TEST(ClusterTriangles, a_class_that_repeats_a_shape_is_removed_first) {
  Mesh mesh = testing::square_grid(6, 5, 1.0);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const double i = mesh.V(v, 0);
    mesh.V(v, 0) = std::floor(i / 2) * 3.0 + (static_cast<int>(i) % 2 == 1 ? 1.0 : 0.0);
  }
  CongruenceClasses classes;
  classes.set_surface(mesh);
  classes.grow_to(2, 50);
  ASSERT_NEAR(classes.total_distance(), 0.0, 1e-20);
  int twin_face = 0;
  while (classes.type_of_face()[twin_face] != 0) ++twin_face;
  classes.add_class_from_face(twin_face);
  classes.assign();
  const std::vector<double> misfit = classes.removal_misfits(4);
  ASSERT_EQ(misfit.size(), 3u);
  EXPECT_NEAR(misfit[0], 0.0, 1e-20);
  EXPECT_NEAR(misfit[2], 0.0, 1e-20);
  // Merging the shapes: the best common triangle misses a corner by a good share of a unit.
  EXPECT_GT(misfit[1], 1e-2);
}

TEST(ClusterTriangles, is_reproducible_bit_for_bit) {
  const Mesh mesh = wavy_jittered_grid(12, 6);
  const ClusterResult a = cluster_triangles(mesh, {.types = 9});
  const ClusterResult b = cluster_triangles(mesh, {.types = 9});
  EXPECT_EQ(a.type_of_face, b.type_of_face);
  ASSERT_EQ(a.types.size(), b.types.size());
  for (size_t k = 0; k < a.types.size(); ++k) {
    EXPECT_EQ(a.types[k].x1, b.types[k].x1);
    EXPECT_EQ(a.types[k].x2, b.types[k].x2);
    EXPECT_EQ(a.types[k].y2, b.types[k].y2);
  }
  EXPECT_EQ(a.total_distance, b.total_distance);
}

TEST(ClusterTriangles, placed_panels_are_exactly_congruent_to_their_type) {
  const Mesh mesh = wavy_jittered_grid(10, 7);
  CongruenceClasses classes;
  classes.set_surface(mesh);
  classes.grow_to(4, 50);
  const Panelization panels = place_panels(mesh, classes);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Matrix3d placed = panel_corner_rows(panels, f);
    const Eigen::Matrix3d c = canonical_corners(panels.types[panels.type_of_face[f]]);
    std::array<double, 3> a{(placed.row(1) - placed.row(0)).norm(), (placed.row(2) - placed.row(1)).norm(),
                            (placed.row(0) - placed.row(2)).norm()};
    std::array<double, 3> b{(c.row(1) - c.row(0)).norm(), (c.row(2) - c.row(1)).norm(), (c.row(0) - c.row(2)).norm()};
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-9 * b[k]);
  }
  // The corners' squared distances to the face add up to the clustering distance.
  double sum = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) sum += (panels.panel_corners.block<1, 3>(f, 3 * k) - mesh.V.row(mesh.F(f, k))).squaredNorm();
  EXPECT_NEAR(sum, classes.total_distance(), 1e-12 * (1 + sum));
}

TEST(ClusterTriangles, rejects_type_counts_out_of_range) {
  const Mesh mesh = testing::square_grid(2, 2, 1.0);
  EXPECT_THROW(cluster_triangles(mesh, {.types = 0}), std::invalid_argument);
  EXPECT_THROW(cluster_triangles(mesh, {.types = 9}), std::invalid_argument);
}

}  // namespace
}  // namespace tessella
