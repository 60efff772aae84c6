#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// A flattening of the design surface for laying out a lattice (docs/design.md §3.8).
struct SurfaceParameterization {
  /// #V × 2: each vertex's position in the plane, in model units: scaled so that the flattened
  /// area equals the surface's, and oriented so that every face keeps its turning sense (the
  /// input's counter-clockwise faces stay counter-clockwise in the plane).
  Eigen::MatrixX2d uv;
  double scale = 1.0;           ///< the factor applied to the parameterizer's output
  int flipped_faces = 0;        ///< faces whose image turned over (0 for a valid flattening)
  /// Area distortion: the 5th and 95th percentile of (3D area / flat area) per face; 1, 1 for an
  /// isometry (a plane, a cylinder).
  double area_ratio_p05 = 1.0, area_ratio_p95 = 1.0;
  /// Area-weighted mean of (σ₁ − 1)² + (σ₂ − 1)², σ the map's singular values per face: 0 for an isometry.
  double distortion = 0.0;
  std::string method;  ///< which map was kept
};

/// The flattening with the least change of each triangle's shape, so that a regular lattice in
/// the plane lifts to nearly congruent triangles: of the free-border conformal map (LSCM, Lévy et
/// al. 2002) and the as-rigid-as-possible map (Liu et al. 2008), both CGAL
/// Surface_mesh_parameterization, the one with the least isometric distortion. Needs one
/// connected genus-0 surface with at least one boundary loop (a disk, or a disk with holes);
/// throws InvalidInput naming the condition otherwise, or when the parameterizer fails.
SurfaceParameterization parameterize_surface(const Mesh& mesh, const Topology& topology, int iterations = 50);

/// The flattenings a layout is tried on: parameterize_surface's, and the projection on the
/// best-fit plane (the roof's plan) when no face turns over in it and its stretch is bounded.
/// Throws as parameterize_surface.
std::vector<SurfaceParameterization> surface_flattenings(const Mesh& mesh, const Topology& topology, int iterations = 50);

}  // namespace tessella::internal
