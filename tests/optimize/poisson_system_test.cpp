#include "optimize/internal/poisson_system.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>  // cross() is defined here, not in Core
#include <Eigen/Sparse>
#include <tbb/global_control.h>

#include "core/topology.h"
#include "examples/examples.h"

namespace tessella {
namespace {

// The system of docs/design.md §3.2 assembled the plain way — full 3 × 3 blocks per vertex pair, as the
// header states the energy — and solved directly, to check the matrix-free PCG solve against.
struct Problem {
  Mesh mesh;
  Eigen::MatrixXd targets;
  Eigen::MatrixX3d weights, normals, feet, boundary_points, boundary_directions;
  std::vector<int> boundary;
  double alpha = 0.05, beta = 0.2, mu = 1e-9;

  internal::PoissonSystem::Terms terms() const {
    internal::PoissonSystem::Terms t;
    t.targets = &targets;
    t.edge_weights = &weights;
    t.face_normals = &normals;
    t.face_feet = &feet;
    t.alpha = alpha;
    t.boundary_vertices = &boundary;
    t.boundary_points = &boundary_points;
    t.boundary_directions = &boundary_directions;
    t.beta = beta;
    t.anchor = &mesh.V;
    t.mu = mu;
    return t;
  }

  Eigen::MatrixX3d direct_solution() const {
    const int n = static_cast<int>(mesh.V.rows());
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
    auto add_block = [&](int r, int c, const Eigen::Matrix3d& block) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) entries.emplace_back(3 * r + i, 3 * c + j, block(i, j));
    };
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    for (int f = 0; f < mesh.F.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3, a = mesh.F(f, k), c = mesh.F(f, k1);
        const double w = weights(f, k);
        const Eigen::Vector3d g = targets.block<1, 3>(f, 3 * k).transpose() - targets.block<1, 3>(f, 3 * k1).transpose();
        add_block(a, a, w * I), add_block(c, c, w * I), add_block(a, c, -w * I), add_block(c, a, -w * I);
        b.segment<3>(3 * a) += w * g;
        b.segment<3>(3 * c) -= w * g;
      }
      const Eigen::Vector3d nf = normals.row(f).transpose();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) add_block(mesh.F(f, r), mesh.F(f, c), alpha / 9.0 * nf * nf.transpose());
        b.segment<3>(3 * mesh.F(f, r)) += alpha / 3.0 * nf.dot(feet.row(f).transpose()) * nf;
      }
    }
    for (size_t i = 0; i < boundary.size(); ++i) {
      const Eigen::Vector3d d = boundary_directions.row(i).transpose();
      const Eigen::Matrix3d P = I - d * d.transpose();
      add_block(boundary[i], boundary[i], beta * P);
      b.segment<3>(3 * boundary[i]) += beta * P * boundary_points.row(i).transpose();
    }
    for (int v = 0; v < n; ++v) {
      add_block(v, v, mu * I);
      b.segment<3>(3 * v) += mu * mesh.V.row(v).transpose();
    }
    Eigen::SparseMatrix<double> A(3 * n, 3 * n);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    const Eigen::VectorXd x = ldlt.solve(b);
    Eigen::MatrixX3d result(n, 3);
    for (int v = 0; v < n; ++v) result.row(v) = x.segment<3>(3 * v).transpose();
    return result;
  }
};

// A perturbed membrane with random targets near the current corners, random weights and normals
// near the vertical: every term of the energy is active and none is special.
Problem make_problem(const std::string& example, unsigned seed) {
  Problem p;
  p.mesh = make_example(example);
  const Eigen::Vector3d center = 0.5 * (p.mesh.V.colwise().maxCoeff() + p.mesh.V.colwise().minCoeff()).transpose();
  const double diagonal = (p.mesh.V.colwise().maxCoeff() - p.mesh.V.colwise().minCoeff()).norm();
  p.mesh.V = (p.mesh.V.rowwise() - center.transpose()) / diagonal;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3), weight(0.2, 0.5);
  const int faces = static_cast<int>(p.mesh.F.rows());
  p.targets.resize(faces, 9);
  p.weights.resize(faces, 3);
  p.normals.resize(faces, 3);
  p.feet.resize(faces, 3);
  for (int f = 0; f < faces; ++f) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d corner = p.mesh.V.row(p.mesh.F(f, k)).transpose();
      centroid += corner / 3.0;
      for (int j = 0; j < 3; ++j) p.targets(f, 3 * k + j) = corner(j) + jitter(random);
      p.weights(f, k) = weight(random);
    }
    const Eigen::Vector3d a = p.mesh.V.row(p.mesh.F(f, 0)), b = p.mesh.V.row(p.mesh.F(f, 1)), c = p.mesh.V.row(p.mesh.F(f, 2));
    const Eigen::Vector3d n = ((b - a).cross(c - a).normalized() + Eigen::Vector3d(jitter(random), jitter(random), 0) * 50).normalized();
    p.normals.row(f) = n.transpose();
    p.feet.row(f) = (centroid + Eigen::Vector3d(jitter(random), jitter(random), jitter(random))).transpose();
  }
  const Topology topology = build_topology(p.mesh);
  for (int v = 0; v < topology.is_boundary_vertex.size(); ++v)
    if (topology.is_boundary_vertex(v)) p.boundary.push_back(v);
  p.boundary_points.resize(p.boundary.size(), 3);
  p.boundary_directions.resize(p.boundary.size(), 3);
  for (size_t i = 0; i < p.boundary.size(); ++i) {
    const Eigen::Vector3d d(jitter(random) * 500, 1.0, jitter(random) * 300);
    p.boundary_directions.row(i) = d.normalized().transpose();
    p.boundary_points.row(i) = p.mesh.V.row(p.boundary[i]) + Eigen::RowVector3d(jitter(random), jitter(random), jitter(random));
  }
  return p;
}

TEST(PoissonSystem, matches_a_direct_solve_of_the_assembled_system) {
  for (const std::string example : {"membrane", "torus"}) {
    const Problem p = make_problem(example, 7);
    internal::PoissonSystem system(p.mesh.F, static_cast<int>(p.mesh.V.rows()));
    const Eigen::MatrixX3d pcg = system.solve(p.terms());
    const Eigen::MatrixX3d direct = p.direct_solution();
    // The solutions move vertices by about 1e-3 (the jitter); PCG stops at a relative residual of
    // 1e-8, so they agree far below the jitter.
    EXPECT_LT((pcg - direct).cwiseAbs().maxCoeff(), 1e-7) << example;
    EXPECT_GT((direct - p.mesh.V).cwiseAbs().maxCoeff(), 1e-5) << example << ": the test must move vertices";
    EXPECT_GT(system.solver_iterations(), 0);
    EXPECT_LT(system.solver_iterations(), 60) << example << ": the preconditioner should keep PCG short";
  }
}

TEST(PoissonSystem, reuses_factors_and_is_identical_across_thread_counts) {
  Problem p = make_problem("membrane", 11);
  std::vector<Eigen::MatrixX3d> results;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    internal::PoissonSystem system(p.mesh.F, static_cast<int>(p.mesh.V.rows()));
    results.push_back(system.solve(p.terms()));
    const int factored = system.factorisations();
    ASSERT_GT(factored, 0) << "the first solve factors";
    // Same weights, α and β: the second solve reuses the factors (no factorisation) and still
    // solves its own system.
    Problem moved = p;
    moved.mesh.V = results.back();
    const Eigen::MatrixX3d second = system.solve(moved.terms());
    EXPECT_EQ(system.factorisations(), factored) << threads << " threads: the factors were not reused";
    EXPECT_LT((second - moved.direct_solution()).cwiseAbs().maxCoeff(), 1e-7);
    results.push_back(second);
    // Another α changes the preconditioner's matrix: that solve factors again, which the count sees.
    Problem stiffer = moved;
    stiffer.mesh.V = second;
    stiffer.alpha *= 2.0;
    const Eigen::MatrixX3d third = system.solve(stiffer.terms());
    EXPECT_GT(system.factorisations(), factored) << threads << " threads: a new α must refactor";
    EXPECT_LT((third - stiffer.direct_solution()).cwiseAbs().maxCoeff(), 1e-7);
  }
  EXPECT_TRUE(results[0] == results[2]) << "1 and 2 threads must give the same bits";
  EXPECT_TRUE(results[1] == results[3]);
}

// Lawson's polish changes the edge weights every solve (edge_weights_vary): factors of earlier
// weights may precondition the next solves, which must still solve their own systems.
TEST(PoissonSystem, solves_with_weights_that_vary_every_time_solve_their_own_systems) {
  Problem p = make_problem("membrane", 13);
  internal::PoissonSystem system(p.mesh.F, static_cast<int>(p.mesh.V.rows()));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  for (int solve = 0; solve < 6; ++solve) {
    for (int f = 0; f < p.weights.rows(); ++f) p.weights.row(f) *= factor(random);  // Lawson-like drift
    internal::PoissonSystem::Terms terms = p.terms();
    terms.edge_weights_vary = true;
    const Eigen::MatrixX3d x = system.solve(terms);
    EXPECT_LT((x - p.direct_solution()).cwiseAbs().maxCoeff(), 1e-7) << "solve " << solve;
    p.mesh.V = x;
  }
  // Steady weights again: a solve of its own system too.
  const Eigen::MatrixX3d steady = system.solve(p.terms());
  EXPECT_LT((steady - p.direct_solution()).cwiseAbs().maxCoeff(), 1e-7);
}

}  // namespace
}  // namespace tessella
