#include "optimize/remesh_surface.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "optimize/internal/design_classes.h"
#include "optimize/internal/feature_curves.h"
#include "optimize/internal/feature_samples.h"
#include "optimize/internal/lattice_layout.h"
#include "optimize/internal/surface_oracle.h"
#include "optimize/internal/surface_parameterization.h"

namespace tessella {
namespace {

// The relative ε the loop defaults to (RationalizeOptions' tolerance).
constexpr double default_estimate_share = 0.0005;
// The estimate's grid, in ε: the loop moves vertices within the surface band, so shapes a few ε
// apart end in one class. Over the membrane's lattice directions the count on a grid of 4 ε
// ranked them as the loop's classes did (0° and 15°: 89 and 86 classes; 30° and 45°: 116 and
// 121), the count on a grid of ε did not.
constexpr double estimate_cell_share = 4.0;

void require_one_component(const Mesh& mesh, const Topology& topology) {
  std::vector<char> seen(mesh.F.rows(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  int reached = 0;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    ++reached;
    for (int k = 0; k < 3; ++k) {
      const int n = topology.face_neighbours(f, k);
      if (n >= 0 && !seen[n]) seen[n] = 1, stack.push_back(n);
    }
  }
  if (reached != mesh.F.rows())
    throw InvalidInput("the surface has several parts (" + std::to_string(reached) + " of " +
                       std::to_string(mesh.F.rows()) + " faces reach each other): remesh each part on its own");
}

double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

void require_edge_length(const Mesh& design, const RemeshOptions& options) {
  const double h = options.edge_length, diagonal = bounding_box_diagonal(design);
  if (!(h > 0.0) || !std::isfinite(h)) throw InvalidInput("the edge length must be a positive length");
  if (h >= 0.5 * diagonal)
    throw InvalidInput("the edge length " + std::to_string(h) + " is larger than the shape (bounding-box diagonal " +
                       std::to_string(diagonal) + "): no lattice fits inside its boundary");
  const double faces = surface_area(design) / (std::sqrt(3.0) / 4.0 * h * h);
  if (faces > static_cast<double>(options.max_faces))
    throw InvalidInput("the edge length " + std::to_string(h) + " gives about " + std::to_string(std::lround(faces)) +
                       " panels, more than max_faces (" + std::to_string(options.max_faces) + ")");
}

double mean_lattice_edge(const internal::LatticeLayout& layout) {
  double sum = 0.0;
  int count = 0;
  for (int f = 0; f < layout.mesh.F.rows(); ++f) {
    if (!layout.is_lattice_face[f]) continue;
    for (int k = 0; k < 3; ++k) sum += (layout.mesh.V.row(layout.mesh.F(f, k)) - layout.mesh.V.row(layout.mesh.F(f, (k + 1) % 3))).norm();
    count += 3;
  }
  return count > 0 ? sum / count : 0.0;
}

struct Flattened {
  internal::SurfaceParameterization parameterization;
  Mesh flat;
  std::unique_ptr<internal::SurfaceOracle> oracle;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double spacing = 0.0;  ///< flat lattice edge that lifts to the target edge on average

  internal::LatticeFrame frame(const LayoutCandidate& c, double flat_spacing) const {
    return {flat_spacing, c.direction_deg * M_PI / 180.0, origin, Eigen::Vector2d::Constant(c.offset)};
  }
};

std::vector<LayoutCandidate> candidate_frames(const RemeshOptions& options) {
  std::vector<LayoutCandidate> candidates;
  const int directions = options.direction_deg ? 1 : std::max(1, options.directions);
  for (int d = 0; d < directions; ++d)
    for (int o = 0; o < std::max(1, options.offsets); ++o)
      candidates.push_back({.direction_deg = options.direction_deg ? *options.direction_deg : 60.0 * d / directions,
                            .offset = static_cast<double>(o) / std::max(1, options.offsets)});
  return candidates;
}

}  // namespace

RemeshResult remesh_surface(const Mesh& design, const Topology& topology, const RemeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (design.F.rows() == 0) throw InvalidInput("the surface has no faces");
  require_edge_length(design, options);
  require_one_component(design, topology);
  const double h = options.edge_length;
  const internal::FeatureCurves curves = internal::feature_curves(
      design, topology, {.crease_angle_deg = options.crease_angle_deg, .corner_angle_deg = options.corner_angle_deg});

  const std::vector<internal::FeaturePolyline> lines = internal::feature_polylines(design, topology, curves);
  std::vector<Flattened> flattenings;
  for (internal::SurfaceParameterization& p : internal::surface_flattenings(design, topology)) {
    Flattened& flat = flattenings.emplace_back();
    flat.parameterization = std::move(p);
    flat.flat.F = design.F;
    flat.flat.V.setZero(design.V.rows(), 3);
    flat.flat.V.leftCols<2>() = flat.parameterization.uv;
    flat.oracle = std::make_unique<internal::SurfaceOracle>(flat.flat, topology);
    flat.origin = 0.5 * (flat.flat.V.leftCols<2>().colwise().minCoeff() + flat.flat.V.leftCols<2>().colwise().maxCoeff()).transpose();
    // A flattening keeps area on the whole, not every edge: one trial layout measures how long its
    // lattice edges come out in 3D and corrects the flat spacing once.
    const internal::LatticeLayout trial =
        internal::lay_out_lattice(design, flat.flat, *flat.oracle, lines, {}, flat.frame(LayoutCandidate{}, h), h, options.snap);
    const double measured = mean_lattice_edge(trial);
    if (!(measured > 0.0))
      throw InvalidInput("the edge length " + std::to_string(h) + " is larger than the shape: no lattice triangle fits inside its boundary");
    flat.spacing = h * h / measured;
  }

  const double cell = estimate_cell_share *
                      (options.estimate_tolerance > 0.0 ? options.estimate_tolerance : default_estimate_share * bounding_box_diagonal(design));
  std::vector<LayoutCandidate> candidates;
  std::vector<int> flattening_of;
  for (size_t k = 0; k < flattenings.size(); ++k)
    for (LayoutCandidate c : candidate_frames(options)) {
      c.flattening = flattenings[k].parameterization.method;
      candidates.push_back(c);
      flattening_of.push_back(static_cast<int>(k));
    }
  std::vector<internal::LatticeLayout> layouts(candidates.size());
  tbb::parallel_for(size_t(0), candidates.size(), [&](size_t c) {
    const Flattened& flat = flattenings[flattening_of[c]];
    layouts[c] = internal::lay_out_lattice(design, flat.flat, *flat.oracle, lines, {}, flat.frame(candidates[c], flat.spacing), h, options.snap);
    candidates[c].faces = static_cast<int>(layouts[c].mesh.F.rows());
    candidates[c].estimated_classes = internal::distinct_shape_count(layouts[c].mesh, cell);
  });
  size_t best = 0;
  for (size_t c = 1; c < candidates.size(); ++c)
    if (candidates[c].estimated_classes < candidates[best].estimated_classes) best = c;
  const Flattened& flat = flattenings[flattening_of[best]];

  RemeshResult result;
  internal::LatticeLayout& chosen = layouts[best];
  result.mesh = std::move(chosen.mesh);
  result.is_strip_face.resize(chosen.is_lattice_face.size());
  for (size_t f = 0; f < chosen.is_lattice_face.size(); ++f) result.is_strip_face[f] = !chosen.is_lattice_face[f];
  result.direction_deg = candidates[best].direction_deg;
  result.offset = candidates[best].offset;
  result.estimated_classes = candidates[best].estimated_classes;
  result.candidates = candidates;
  result.flattening = flat.parameterization.method;
  result.area_ratio_p05 = flat.parameterization.area_ratio_p05;
  result.area_ratio_p95 = flat.parameterization.area_ratio_p95;
  if (flat.parameterization.flipped_faces > 0)
    result.warnings.push_back(std::to_string(flat.parameterization.flipped_faces) +
                              " faces of the design turned over in the flattening: the layout may fold there");
  const Topology layout_topology = build_topology(result.mesh);
  result.quality = layout_quality(result.mesh, layout_topology, design, topology, &result.is_strip_face);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tessella
