#include "examples/membrane.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "core/topology.h"
#include "core/validate_mesh.h"
#include "examples/examples.h"

namespace tessella {
namespace {

// Largest FDM residual |Σ_j q_ij (x_j − x_i)| over the free nodes, relative to the largest sum of
// bar-force magnitudes Σ_j q_ij |x_j − x_i| at a node: 0 in exact equilibrium.
double relative_residual(const MembraneResult& net) {
  const int vertex_count = static_cast<int>(net.mesh.V.rows());
  Eigen::MatrixX3d residual = Eigen::MatrixX3d::Zero(vertex_count, 3);
  Eigen::VectorXd force_sum = Eigen::VectorXd::Zero(vertex_count);
  for (int e = 0; e < net.edges.rows(); ++e) {
    const int i = net.edges(e, 0), j = net.edges(e, 1);
    const Eigen::RowVector3d force = net.force_density(e) * (net.mesh.V.row(j) - net.mesh.V.row(i));
    residual.row(i) += force;
    residual.row(j) -= force;
    force_sum(i) += force.norm();
    force_sum(j) += force.norm();
  }
  for (int s : net.support_vertices) residual.row(s).setZero();
  return residual.rowwise().norm().maxCoeff() / force_sum.maxCoeff();
}

TEST(Membrane, the_named_example_is_the_1280_triangle_form_found_net) {
  const MembraneResult net = form_find_membrane();
  EXPECT_EQ(net.mesh.F.rows(), 1280);
  EXPECT_TRUE(make_example("membrane").V == net.mesh.V);
  EXPECT_TRUE(make_example("membrane").F == net.mesh.F);
  EXPECT_TRUE(make_membrane(1280).V == net.mesh.V);
}

TEST(Membrane, free_nodes_are_in_equilibrium) {
  for (int rings : {4, 16, 45}) {
    const MembraneResult net = form_find_membrane({.rings = rings});
    // A direct sparse solve leaves round-off only (~1e-15); 1e-9 leaves room for ill-conditioning.
    EXPECT_LT(relative_residual(net), 1e-9) << rings << " rings";
  }
}

TEST(Membrane, the_residual_check_detects_a_node_out_of_equilibrium) {
  MembraneResult net = form_find_membrane();
  net.mesh.V(0, 2) += 1e-3;  // vertex 0 is the free centre node
  EXPECT_GT(relative_residual(net), 1e-6);
}

TEST(Membrane, is_held_at_five_boundary_supports_three_low_two_high) {
  const MembraneResult net = form_find_membrane();
  ASSERT_EQ(net.support_vertices.size(), 5);
  const Topology topology = build_topology(net.mesh);
  ASSERT_EQ(topology.boundary_loops.size(), 1u);
  const std::vector<int>& loop = topology.boundary_loops[0];
  std::vector<double> heights_m;
  for (int s : net.support_vertices) {
    EXPECT_NE(std::find(loop.begin(), loop.end(), s), loop.end());
    EXPECT_NEAR(net.mesh.V.row(s).head<2>().norm(), 12.0, 1e-12);
    heights_m.push_back(net.mesh.V(s, 2));
  }
  std::sort(heights_m.begin(), heights_m.end());
  EXPECT_LT(heights_m[2], 3.0);  // three anchors near the ground
  EXPECT_GT(heights_m[3], 6.0);  // two masts
  // Every other node hangs between the supports: tension structures carry no compression.
  const double low_m = heights_m.front(), high_m = heights_m.back();
  EXPECT_GE(net.mesh.V.col(2).minCoeff(), low_m - 1e-9);
  EXPECT_LE(net.mesh.V.col(2).maxCoeff(), high_m + 1e-9);
}

TEST(Membrane, is_a_fold_free_surface_over_its_plan) {
  for (int rings : {16, 60}) {
    const Mesh mesh = form_find_membrane({.rings = rings}).mesh;
    EXPECT_TRUE(validate_mesh(mesh).warnings.empty());
    for (int f = 0; f < mesh.F.rows(); ++f) {
      const Eigen::Matrix3d c = face_corners(mesh, f);
      ASSERT_GT((c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).z(), 0.0) << rings << " rings, face " << f;
    }
  }
}

TEST(Membrane, boundary_cables_sag_inward_between_supports) {
  const MembraneResult net = form_find_membrane();
  // The boundary node midway between supports 0 and 1 lies inside the chord joining them.
  const Eigen::Vector2d a = net.mesh.V.row(net.support_vertices(0)).head<2>();
  const Eigen::Vector2d b = net.mesh.V.row(net.support_vertices(1)).head<2>();
  const Eigen::Vector2d middle = net.mesh.V.row(net.support_vertices(0) + 8).head<2>();  // 16 rings: 16 segments a side
  const Eigen::Vector2d chord = b - a;
  const Eigen::Vector2d inward = Eigen::Vector2d(-chord.y(), chord.x()).normalized();  // CCW boundary: left is inside
  const double sag_m = (middle - 0.5 * (a + b)).dot(inward);
  EXPECT_GT(sag_m, 0.05 * chord.norm());
  EXPECT_LT(sag_m, 0.25 * chord.norm());
}

TEST(Membrane, the_form_does_not_depend_on_the_resolution) {
  // The same form at 1,280 and at 20,480 triangles: the centre node and the middle of a cable
  // move by less than 2 % of the 24 m span (discretisation error of a coarse net).
  const MembraneResult coarse = form_find_membrane({.rings = 16}), fine = form_find_membrane({.rings = 64});
  EXPECT_LT((coarse.mesh.V.row(0) - fine.mesh.V.row(0)).norm(), 0.02 * 24.0);
  const Eigen::RowVector3d coarse_middle = coarse.mesh.V.row(coarse.support_vertices(1) + 8);
  const Eigen::RowVector3d fine_middle = fine.mesh.V.row(fine.support_vertices(1) + 32);
  EXPECT_LT((coarse_middle - fine_middle).norm(), 0.02 * 24.0);
}

TEST(Membrane, triangle_sizes_vary_as_in_a_form_found_net) {
  // Not a uniform subdivision: the longest edge is well over twice the shortest.
  const MembraneResult net = form_find_membrane();
  Eigen::VectorXd lengths(net.edges.rows());
  for (int e = 0; e < net.edges.rows(); ++e)
    lengths(e) = (net.mesh.V.row(net.edges(e, 0)) - net.mesh.V.row(net.edges(e, 1))).norm();
  EXPECT_GT(lengths.maxCoeff() / lengths.minCoeff(), 2.0);
}

TEST(Membrane, make_membrane_reaches_the_requested_triangle_count) {
  for (int n : {1000, 10000}) {
    const Mesh mesh = make_membrane(n);
    EXPECT_NEAR(static_cast<double>(mesh.F.rows()), n, 0.1 * n) << n;
    EXPECT_TRUE(validate_mesh(mesh).warnings.empty());
  }
}

TEST(Membrane, out_of_range_requests_throw_invalid_input) {
  EXPECT_THROW(make_membrane(10), InvalidInput);
  EXPECT_THROW(make_membrane(6'000'000), InvalidInput);
  EXPECT_THROW(form_find_membrane({.rings = 1}), InvalidInput);
  EXPECT_THROW(form_find_membrane({.rings = 16, .cable_force_ratio = 0.0}), InvalidInput);
}

}  // namespace
}  // namespace tessella
