#include "optimize/skew_energy.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/topology.h"
#include "optimize/internal/skew_edge.h"
#include "tests/support/skew_shapes.h"

namespace tessella {
namespace {

using testing::equilateral_grid;
using testing::height_grid;
using testing::lattice_grid;

double total(const Mesh& mesh, SkewMapping mapping) {
  return skew_energy(mesh, build_topology(mesh), {.mapping = mapping}).total;
}

Mesh bumpy_grid(unsigned seed) {
  return height_grid({.cells = 7, .jitter = 0.35, .seed = seed, .height = [](double x, double y) {
                        return 0.6 * std::exp(-(x * x + y * y)) + 0.1 * x * y;
                      }});
}

// Err²(P,Q) straight from eq. 4.3: unfold both triangles into the plane (shared corners at (0,0)
// and (L,0), apexes above the x axis), form the affine map A with A·P = Q, take S from the polar
// decomposition A = R S by SVD and return |I − S|²_F. Independent of the dimension-free form.
double canonical_error(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p,
                       const Eigen::Vector3d& a2, const Eigen::Vector3d& b2,
                       const Eigen::Vector3d& q) {
  auto unfold = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                   const Eigen::Vector3d& apex) {
    const Eigen::Vector3d x = (to - from).normalized();
    const double along = (apex - from).dot(x);
    return Eigen::Vector2d(along, (apex - from - along * x).norm());
  };
  const double L = (b - a).norm();
  const Eigen::Vector2d p2 = unfold(a, b, p), q2 = unfold(a2, b2, q);
  Eigen::Matrix2d source, target;
  source << L, p2.x(), 0.0, p2.y();
  target << L, q2.x(), 0.0, q2.y();
  const Eigen::Matrix2d A = target * source.inverse();
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d S =
      svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
  return (Eigen::Matrix2d::Identity() - S).squaredNorm();
}

TEST(SkewEnergy, translated_copies_of_one_triangle_have_zero_energy_under_rotation) {
  const Mesh mesh = lattice_grid(6, 5, {1.3, 0.1}, {0.45, 0.9});
  // Each term is a difference of O(1) numbers: exact zero up to rounding.
  EXPECT_NEAR(total(mesh, SkewMapping::rotation), 0.0, 1e-24);
  EXPECT_NEAR(total(mesh, SkewMapping::min), 0.0, 1e-24);
  EXPECT_NEAR(total(mesh, SkewMapping::parallelogram), 0.0, 1e-24);
  // The same pairs are no mirror images: the reflection mapping must see them.
  EXPECT_GT(total(mesh, SkewMapping::reflection), 0.1);
}

TEST(SkewEnergy, equilateral_grid_has_zero_energy_under_every_mapping) {
  const Mesh mesh = equilateral_grid(7, 6);
  for (SkewMapping mapping : {SkewMapping::min, SkewMapping::reflection, SkewMapping::rotation,
                              SkewMapping::parallelogram})
    EXPECT_NEAR(total(mesh, mapping), 0.0, 1e-24) << static_cast<int>(mapping);
}

TEST(SkewEnergy, is_invariant_under_rigid_motion_mirroring_and_uniform_scale) {
  const Mesh mesh = bumpy_grid(3);
  for (SkewMapping mapping : {SkewMapping::min, SkewMapping::reflection, SkewMapping::rotation,
                              SkewMapping::parallelogram}) {
    const SkewEnergyResult reference =
        skew_energy(mesh, build_topology(mesh), {.mapping = mapping});
    ASSERT_GT(reference.total, 0.1);
    for (bool mirror : {false, true}) {
      const Mesh other =
          testing::moved(mesh, testing::random_rotation(11), {3.0, -7.0, 20.0}, 37.5, mirror);
      const SkewEnergyResult result =
          skew_energy(other, build_topology(other), {.mapping = mapping});
      // Relative rounding of a few operations on coordinates of size ~100.
      EXPECT_NEAR(result.total, reference.total, 1e-10 * reference.total);
      EXPECT_LT((result.face_error - reference.face_error).cwiseAbs().maxCoeff(),
                1e-10 * reference.total);
    }
  }
}

TEST(SkewEnergy, faces_sum_their_edges_and_boundary_edges_count_zero) {
  const Mesh mesh = bumpy_grid(5);
  const Topology topology = build_topology(mesh);
  const SkewEnergyResult result = skew_energy(mesh, topology);
  for (int e = 0; e < topology.edge_count(); ++e) {
    if (topology.is_boundary_edge(e)) {
      EXPECT_EQ(result.edge_error(e), 0.0);
    }
  }
  for (int f = 0; f < mesh.F.rows(); ++f) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += result.edge_error(topology.face_edges(f, k));
    EXPECT_NEAR(result.face_error(f), sum, 1e-14 * (1.0 + sum));
  }
  EXPECT_NEAR(result.face_error.sum(), 2.0 * result.total, 1e-12 * result.total);
  EXPECT_NEAR(result.total, result.edge_error.sum(), 1e-12 * result.total);
}

TEST(SkewEnergy, min_mapping_takes_the_smaller_of_reflection_and_rotation_per_edge) {
  const Mesh mesh = bumpy_grid(8);
  const Topology topology = build_topology(mesh);
  const SkewEnergyResult min = skew_energy(mesh, topology, {.mapping = SkewMapping::min});
  const SkewEnergyResult reflection =
      skew_energy(mesh, topology, {.mapping = SkewMapping::reflection});
  const SkewEnergyResult rotation = skew_energy(mesh, topology, {.mapping = SkewMapping::rotation});
  int rotations = 0;
  for (int e = 0; e < topology.edge_count(); ++e) {
    EXPECT_EQ(min.edge_error(e), std::min(reflection.edge_error(e), rotation.edge_error(e)));
    rotations += min.edge_uses_rotation(e);
  }
  EXPECT_GT(rotations, 0);
  EXPECT_LT(rotations, topology.edge_count());
}

TEST(SkewEnergy, dimension_free_form_matches_the_polar_decomposition_of_the_affine_map) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d u(unit(random), unit(random), unit(random)),
        v(unit(random), unit(random), unit(random)), p(unit(random), unit(random), unit(random)),
        q(unit(random), unit(random), unit(random));
    const double reflection = canonical_error(u, v, p, u, v, q) + canonical_error(u, v, q, u, v, p);
    const double rotation = canonical_error(u, v, p, v, u, q) + canonical_error(v, u, q, u, v, p);
    const double tolerance = 1e-9 * (1.0 + reflection + rotation);  // SVD of an ill-conditioned A
    EXPECT_NEAR(internal::skew_edge_error(SkewMapping::reflection, u, v, p, q, 0.0), reflection,
                tolerance);
    EXPECT_NEAR(internal::skew_edge_error(SkewMapping::rotation, u, v, p, q, 0.0), rotation,
                tolerance);
  }
}

TEST(SkewEnergy, analytic_jacobian_matches_central_differences_on_random_meshes) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Mesh mesh = bumpy_grid(seed);
    std::mt19937 random(seed + 100);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (int v = 0; v < mesh.V.rows(); ++v)
      for (int k = 0; k < 3; ++k) mesh.V(v, k) += noise(random);
    const Topology topology = build_topology(mesh);
    for (int e = 0; e < topology.edge_count(); ++e) {
      if (topology.is_boundary_edge(e)) continue;
      int corner[4] = {topology.edges(e, 0), topology.edges(e, 1), -1, -1};
      for (int side = 0; side < 2; ++side) {
        const int f = topology.edge_faces(e, side);
        for (int k = 0; k < 3; ++k)
          if (topology.face_edges(f, k) == e) corner[2 + side] = mesh.F(f, (k + 2) % 3);
      }
      for (bool rotation : {false, true}) {
        Eigen::Matrix<double, 12, 1> x;
        for (int c = 0; c < 4; ++c) x.segment<3>(3 * c) = mesh.V.row(corner[c]).transpose();
        auto residuals = [&](const Eigen::Matrix<double, 12, 1>& y) {
          Eigen::Matrix<double, internal::skew_edge_residual_count, 1> r;
          EXPECT_TRUE(internal::skew_edge_residuals(rotation, y.segment<3>(0), y.segment<3>(3),
                                                    y.segment<3>(6), y.segment<3>(9), r.data(),
                                                    nullptr));
          return r;
        };
        internal::SkewEdgeJacobian analytic;
        Eigen::Matrix<double, internal::skew_edge_residual_count, 1> r;
        ASSERT_TRUE(internal::skew_edge_residuals(rotation, x.segment<3>(0), x.segment<3>(3),
                                                  x.segment<3>(6), x.segment<3>(9), r.data(),
                                                  &analytic));
        EXPECT_NEAR(r.squaredNorm(),
                    internal::skew_edge_error(
                        rotation ? SkewMapping::rotation : SkewMapping::reflection, x.segment<3>(0),
                        x.segment<3>(3), x.segment<3>(6), x.segment<3>(9), 0.0),
                    1e-12);
        // Central differences: truncation ~h², rounding ~1e-16/h; both far below 1e-6 at h = 1e-5.
        const double h = 1e-5;
        internal::SkewEdgeJacobian numeric;
        for (int i = 0; i < 12; ++i) {
          Eigen::Matrix<double, 12, 1> plus = x, minus = x;
          plus(i) += h;
          minus(i) -= h;
          numeric.col(i) = (residuals(plus) - residuals(minus)) / (2 * h);
        }
        const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
        EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * scale)
            << "edge " << e << (rotation ? " rotation" : " reflection");
      }
    }
  }
}

TEST(SkewEnergy, face_turn_barrier_gradient_matches_central_differences) {
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Matrix<double, 9, 1> x;
    for (int i = 0; i < 9; ++i) x(i) = unit(random);
    const Eigen::Vector3d m =
        Eigen::Vector3d(unit(random), unit(random), unit(random)).normalized();
    double r = 0.0;
    Eigen::Matrix<double, 1, 9> analytic;
    if (!internal::face_turn_residual(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), m, r,
                                      &analytic))
      continue;
    // Near 90° the barrier is too steep for a difference quotient: keep to cos θ > 0.2.
    if (r > internal::face_turn_weight * 4.0) continue;
    const double h = 1e-6;
    Eigen::Matrix<double, 1, 9> numeric;
    for (int i = 0; i < 9; ++i) {
      Eigen::Matrix<double, 9, 1> plus = x, minus = x;
      plus(i) += h;
      minus(i) -= h;
      double rp = 0.0, rm = 0.0;
      ASSERT_TRUE(internal::face_turn_residual(plus.segment<3>(0), plus.segment<3>(3),
                                               plus.segment<3>(6), m, rp, nullptr));
      ASSERT_TRUE(internal::face_turn_residual(minus.segment<3>(0), minus.segment<3>(3),
                                               minus.segment<3>(6), m, rm, nullptr));
      numeric(i) = (rp - rm) / (2 * h);
    }
    EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(),
              1e-6 * std::max(1.0, analytic.cwiseAbs().maxCoeff()));
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(SkewEnergy, zero_area_face_is_refused) {
  Mesh mesh = equilateral_grid(2, 2);
  mesh.V.row(4) = 0.5 * (mesh.V.row(0) + mesh.V.row(1));  // face (0, 1, 4) collapses onto a line
  EXPECT_THROW(skew_energy(mesh, build_topology(mesh)), InvalidInput);
}

}  // namespace
}  // namespace tessella
