#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/layout_quality.h"

namespace tessella {

struct RemeshOptions {
  double edge_length = 0.0;              ///< target 3D edge of the new panels, model units (> 0)
  /// The lattice's direction in the flattening, degrees (the lattice repeats every 60°); none:
  /// searched over `directions` evenly spaced directions.
  std::optional<double> direction_deg = std::nullopt;
  int directions = 6;
  int offsets = 3;                       ///< lattice offsets tried per direction (along its diagonal)
  /// ε the candidates are scored at (model units): distinct sorted-edge-length triples on a grid
  /// of 4 ε, a cheap stand-in for the classes the loop will need. 0: 0.05 % of the diagonal.
  double estimate_tolerance = 0.0;
  double crease_angle_deg = 30.0;        ///< creases (edges folding more) are kept as edge lines; ≥ 180: none
  double corner_angle_deg = 30.0;        ///< boundary and crease vertices turning more are kept as nodes
  /// Lattice nodes nearer than this share of the edge to a boundary or crease move onto it (the
  /// lattice's rows along a curve become its samples); the strip between is triangulated.
  double snap = 0.5;
  long max_faces = 5'000'000;            ///< refuse layouts that would have more faces
  /// Where the design turns onto itself (a dome, a shell of n lobes: find_rotational_symmetry to
  /// 1e-5 of the diagonal), lay the lattice on one wedge and turn it round, so every panel repeats
  /// n times.
  bool use_symmetry = true;
};

struct LayoutCandidate {
  std::string flattening;     ///< which flattening the lattice was laid in
  double direction_deg = 0.0;
  double offset = 0.0;        ///< lattice steps along both lattice axes
  int faces = 0;
  int estimated_classes = 0;
};

struct RemeshResult {
  Mesh mesh;                           ///< the new layout: nodes on the design surface, oriented as it
  std::vector<char> is_strip_face;     ///< #F: 1 for faces of the strip along the boundary and creases
  std::string flattening;              ///< the flattening the chosen lattice was laid in
  int symmetry_order = 1;              ///< the wedges the layout was turned round from (1: laid out whole)
  int bays = 0;                        ///< the bays the layout was moved on over (0: none; then symmetry_order is 1)
  bool mirror_symmetric = false;       ///< each wedge was also halved at a mirror plane and reflected
  double direction_deg = 0.0, offset = 0.0;
  int estimated_classes = 0;
  std::vector<LayoutCandidate> candidates;  ///< every lattice tried, in order; the chosen is the first with the least estimate
  LayoutQuality quality;
  double area_ratio_p05 = 1.0, area_ratio_p95 = 1.0;  ///< the flattening's area distortion
  double flattening_distortion = 0.0;  ///< its isometric distortion (surface_parameterization.h); 0: an isometry
  double seconds = 0.0;
  std::vector<std::string> warnings;
};

/// A new triangulation of the design surface built for repetition (docs/design.md §3.8): a
/// regular triangle lattice laid in the as-rigid-as-possible flattening of the surface, its
/// nodes lifted exactly onto the design; the boundary and creases resampled at the edge length
/// and kept as edge lines (their corners as nodes), the strip between them and the lattice
/// triangulated by constrained Delaunay. The lattice's direction and offset are searched (or the
/// direction given) and scored by the estimate of RemeshOptions. Deterministic for any thread
/// count. Throws InvalidInput for a surface that does not flatten (closed, handles, several
/// components), an edge length ≤ 0, larger than the shape, or one that makes more than max_faces.
RemeshResult remesh_surface(const Mesh& design, const Topology& topology, const RemeshOptions& options);

}  // namespace tessella
