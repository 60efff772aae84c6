#include "examples/membrane.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/errors.h"
#include "core/topology.h"
#include "examples/internal/shape_builders.h"

namespace tessella {
namespace {

constexpr int sides = 5;
constexpr double support_radius_m = 12.0;
// Three low anchors and two masts, alternating as far as five points allow.
constexpr std::array<double, sides> support_height_m = {2.0, 8.0, 2.5, 7.0, 1.5};

}  // namespace

MembraneResult form_find_membrane(const MembraneOptions& options) {
  if (options.rings < 2 || options.rings > 1000)
    throw InvalidInput("membrane: rings must be between 2 and 1000, got " + std::to_string(options.rings));
  if (!(options.cable_force_ratio > 0.0))
    throw InvalidInput("membrane: cable_force_ratio must be positive");
  const int rings = options.rings;

  MembraneResult result;
  Mesh& mesh = result.mesh;
  const int vertex_count = examples_internal::ring_disk_offset(sides, rings + 1);
  mesh.F = examples_internal::ring_disk_faces(sides, rings);
  mesh.V.setZero(vertex_count, 3);

  std::vector<char> is_fixed(vertex_count, 0);
  result.support_vertices.resize(sides);
  for (int s = 0; s < sides; ++s) {
    const int v = examples_internal::ring_disk_offset(sides, rings) + s * rings;
    const double angle = 0.5 * std::numbers::pi + 2.0 * std::numbers::pi * s / sides;
    mesh.V.row(v) << support_radius_m * std::cos(angle), support_radius_m * std::sin(angle), support_height_m[s];
    result.support_vertices(s) = v;
    is_fixed[v] = 1;
  }

  // A cable segment carries q_c · h with h ~ 1/rings while the membrane pulls on it with a stress
  // independent of h, so q_c ∝ rings keeps the cable curvature the same at every resolution.
  const Topology topology = build_topology(mesh);
  result.edges = topology.edges;
  result.force_density.resize(topology.edge_count());
  const double cable_q = options.cable_force_ratio * rings;
  for (int e = 0; e < topology.edge_count(); ++e) result.force_density(e) = topology.is_boundary_edge(e) ? cable_q : 1.0;

  std::vector<int> unknown(vertex_count, -1);
  int unknown_count = 0;
  for (int v = 0; v < vertex_count; ++v)
    if (!is_fixed[v]) unknown[v] = unknown_count++;

  // Free rows of the force density matrix: D_ff x_f = −D_fs x_s (all loads zero).
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * static_cast<size_t>(topology.edge_count()));
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(unknown_count, 3);
  for (int e = 0; e < topology.edge_count(); ++e) {
    const double q = result.force_density(e);
    const std::array<int, 2> ends = {topology.edges(e, 0), topology.edges(e, 1)};
    for (int side = 0; side < 2; ++side) {
      const int i = ends[side], j = ends[1 - side];
      if (unknown[i] < 0) continue;
      triplets.emplace_back(unknown[i], unknown[i], q);
      if (unknown[j] >= 0) triplets.emplace_back(unknown[i], unknown[j], -q);
      else rhs.row(unknown[i]) += q * mesh.V.row(j);
    }
  }
  Eigen::SparseMatrix<double> D(unknown_count, unknown_count);
  D.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factorisation(D);
  if (factorisation.info() != Eigen::Success)
    throw InvalidInput("membrane: the force density matrix could not be factorised");
  const Eigen::MatrixX3d free_positions = factorisation.solve(rhs);
  for (int v = 0; v < vertex_count; ++v)
    if (unknown[v] >= 0) mesh.V.row(v) = free_positions.row(unknown[v]);
  return result;
}

Mesh make_membrane(int approx_triangles) {
  if (approx_triangles < 20 || approx_triangles > 5'000'000)
    throw InvalidInput("membrane: the triangle count must be between 20 and 5000000, got " +
                       std::to_string(approx_triangles));
  const int rings = static_cast<int>(std::lround(std::sqrt(approx_triangles / static_cast<double>(sides))));
  return form_find_membrane({.rings = rings}).mesh;
}

}  // namespace tessella
