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
#include "optimize/internal/design_symmetry.h"
#include "core/weld_vertices.h"
#include <functional>
#include <Eigen/Geometry>

namespace tessella {
namespace {

// The relative ε the loop defaults to (RationalizeOptions' tolerance).
constexpr double default_estimate_share = 0.0005;
// A turn maps the design onto itself when every vertex lands within this share of the diagonal
// of it (the architect's own rounding), and the wedge's cut slivers shorter than cut_weld_share go.
constexpr double symmetry_tolerance_share = 1e-5;
constexpr double cut_weld_share = 1e-9;
constexpr int max_symmetry_order = 16;  // a dome turns by any angle: 16 wedges of 22.5°
// A vault of equal bays is laid out on one bay when there are at least `min_bays`: at fewer the
// loop does not start from the bays' repeated classes (class_count_search's design path needs every
// shape six times over) and the bays' cut strips cost classes — a test vault of 5 bays took 156
// classes laid out by bays, 126 whole; of 8 bays 61 by bays, 203 whole (3 mm / 50 mm).
constexpr int min_bays = 6;
constexpr int max_bays = 32;  // more, shorter bays are tried first
// Each bay at least this many edges long: a shorter bay is mostly the strips along its two ends.
constexpr double min_bay_edges = 3.0;
// No bays where the whole layout's flattening is this close to an isometry: a developed vault's
// lattice lifts to one shape already, and bays would only add the strips along their cuts.
constexpr double developable_distortion = 1e-9;
// Estimates of turned and whole layouts against the loop's classes at 3 mm / 50 mm: Xochimilco 48
// against 521 (45 classes against ε missed), the dome 48 against 52 (32 against 35), Neumünster's
// half-turn 93 against 96 (53 against 37): the cuts' strips cost more than the estimate sees, so
// the turned layout must be estimated 5 % lower to be kept. Three points: a rule of thumb.
constexpr double turned_layout_margin = 0.95;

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

using LinkCurves = std::function<std::vector<internal::LinkedLines>(const Mesh&, const std::vector<internal::FeaturePolyline>&)>;

// The lattice of least estimate over the flattenings, directions and offsets, laid on `part`.
RemeshResult best_lattice(const Mesh& part, const Topology& topology, const RemeshOptions& options, double cell,
                          const LinkCurves& link_curves) {
  const double h = options.edge_length;
  const internal::FeatureCurves curves = internal::feature_curves(
      part, topology, {.crease_angle_deg = options.crease_angle_deg, .corner_angle_deg = options.corner_angle_deg});
  const std::vector<internal::FeaturePolyline> lines = internal::feature_polylines(part, topology, curves);
  const std::vector<internal::LinkedLines> links = link_curves ? link_curves(part, lines) : std::vector<internal::LinkedLines>{};
  std::vector<Flattened> flattenings;
  for (internal::SurfaceParameterization& p : internal::surface_flattenings(part, topology)) {
    Flattened& flat = flattenings.emplace_back();
    flat.parameterization = std::move(p);
    flat.flat.F = part.F;
    flat.flat.V.setZero(part.V.rows(), 3);
    flat.flat.V.leftCols<2>() = flat.parameterization.uv;
    flat.oracle = std::make_unique<internal::SurfaceOracle>(flat.flat, topology);
    flat.origin = 0.5 * (flat.flat.V.leftCols<2>().colwise().minCoeff() + flat.flat.V.leftCols<2>().colwise().maxCoeff()).transpose();
    // A flattening keeps area on the whole, not every edge: one trial layout measures how long its
    // lattice edges come out in 3D and corrects the flat spacing once.
    const internal::LatticeLayout trial =
        internal::lay_out_lattice(part, flat.flat, *flat.oracle, lines, links, flat.frame(LayoutCandidate{}, h), h, options.snap);
    const double measured = mean_lattice_edge(trial);
    if (!(measured > 0.0))
      throw InvalidInput("the edge length " + std::to_string(h) + " is larger than the shape: no lattice triangle fits inside its boundary");
    flat.spacing = h * h / measured;
  }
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
    layouts[c] = internal::lay_out_lattice(part, flat.flat, *flat.oracle, lines, links, flat.frame(candidates[c], flat.spacing), h,
                                           options.snap);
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
  result.flattening_distortion = flat.parameterization.distortion;
  if (flat.parameterization.flipped_faces > 0)
    result.warnings.push_back(std::to_string(flat.parameterization.flipped_faces) +
                              " faces of the design turned over in the flattening: the layout may fold there");
  return result;
}

// A cut polyline lies on the half-plane through the axis at `direction` (all its vertices within
// `tolerance` of the plane, on the side of `direction`).
bool on_half_plane(const Mesh& part, const internal::FeaturePolyline& line, const internal::RotationalSymmetry& symmetry,
                   const Eigen::Vector3d& direction, double tolerance) {
  const Eigen::Vector3d normal = symmetry.axis.cross(direction).normalized();
  for (const int v : line.vertices) {
    const Eigen::Vector3d r = part.V.row(v).transpose() - symmetry.centre;
    if (std::abs(r.dot(normal)) > tolerance || r.dot(direction) < -tolerance) return false;
  }
  return true;
}

double axis_distance(const Mesh& part, int v, const internal::RotationalSymmetry& symmetry) {
  const Eigen::Vector3d r = part.V.row(v).transpose() - symmetry.centre;
  return (r - r.dot(symmetry.axis) * symmetry.axis).norm();
}

// The wedge's two cuts are one curve and its turned image: sampled alike (from the axis out), so
// that the turned copies of the wedge's layout meet node for node.
std::vector<internal::LinkedLines> link_cuts(const Mesh& part, const std::vector<internal::FeaturePolyline>& lines,
                                             const internal::RotationalSymmetry& symmetry, const Eigen::Vector3d& start,
                                             const Eigen::Vector3d& end, double tolerance) {
  std::vector<int> on_start, on_end;
  for (size_t l = 0; l < lines.size(); ++l) {
    if (!lines[l].is_boundary) continue;
    if (on_half_plane(part, lines[l], symmetry, start, tolerance)) on_start.push_back(static_cast<int>(l));
    else if (on_half_plane(part, lines[l], symmetry, end, tolerance)) on_end.push_back(static_cast<int>(l));
  }
  if (on_start.size() != 1 || on_end.size() != 1)
    throw InvalidInput("the wedge's cuts are not one curve each (" + std::to_string(on_start.size()) + " and " +
                       std::to_string(on_end.size()) + " polylines)");
  const auto outward = [&](int l) {
    return axis_distance(part, lines[l].vertices.front(), symmetry) < axis_distance(part, lines[l].vertices.back(), symmetry);
  };
  return {{.leader = on_start[0], .follower = on_end[0], .reversed = outward(on_start[0]) != outward(on_end[0])}};
}

// The design's boundary vertex nearest the axis (a notch, where a groin meets the boundary): the
// wedge is cut through it, so that the cut follows a line the design already has.
Eigen::Vector3d cut_reference(const Mesh& design, const Topology& topology, const internal::RotationalSymmetry& symmetry) {
  int nearest = -1;
  for (int v = 0; v < design.V.rows(); ++v)
    if (topology.is_boundary_vertex(v) &&
        (nearest < 0 || axis_distance(design, v, symmetry) < axis_distance(design, nearest, symmetry) - 1e-12))
      nearest = v;
  Eigen::Vector3d r = design.V.row(nearest).transpose() - symmetry.centre;
  r -= r.dot(symmetry.axis) * symmetry.axis;
  if (r.norm() == 0.0) r = symmetry.axis.unitOrthogonal();
  return r.normalized();
}

// The copies of a wedge's layout that cover the design: turned round, and with mirrors each also
// reflected in the wedge's far cut (a mirror image's faces reversed to face the same way).
Mesh turned_copies(const Mesh& part, const internal::RotationalSymmetry& symmetry, const Eigen::Matrix3d* reflection) {
  const int copies = symmetry.order * (reflection ? 2 : 1);
  const long nv = part.V.rows(), nf = part.F.rows();
  Mesh whole;
  whole.V.resize(nv * copies, 3);
  whole.F.resize(nf * copies, 3);
  for (int c = 0; c < copies; ++c) {
    const int k = reflection ? c / 2 : c;
    const bool is_mirror_image = reflection && c % 2 == 1;
    Eigen::Matrix3d map = internal::turn_about(symmetry.axis, 2.0 * M_PI * k / symmetry.order);
    if (is_mirror_image) map = map * *reflection;
    for (long v = 0; v < nv; ++v)
      whole.V.row(c * nv + v) = (symmetry.centre + map * (part.V.row(v).transpose() - symmetry.centre)).transpose();
    for (long f = 0; f < nf; ++f)
      for (int j = 0; j < 3; ++j) whole.F(c * nf + f, j) = part.F(f, is_mirror_image ? (3 - j) % 3 : j) + static_cast<int>(c * nv);
  }
  return whole;
}

// A piece's layout as the whole: its `copies` (the piece's mesh `count` times over) welded at
// `weld`, its strip flags repeated per copy, and every node put back onto the design itself (the
// copies meet it only to rounding and the design's own asymmetry).
RemeshResult joined_copies(RemeshResult piece, const Mesh& copies, int count, double weld, const Mesh& design,
                           const Topology& topology) {
  piece.mesh = weld_vertices(copies, {.tolerance = weld}).mesh;
  const std::vector<char> strip = piece.is_strip_face;
  piece.is_strip_face.clear();
  for (int k = 0; k < count; ++k) piece.is_strip_face.insert(piece.is_strip_face.end(), strip.begin(), strip.end());
  const internal::SurfaceOracle oracle(design, topology);
  for (long v = 0; v < piece.mesh.V.rows(); ++v)
    piece.mesh.V.row(v) = oracle.closest_point(piece.mesh.V.row(v).transpose()).point.transpose();
  return piece;
}

// Lays the lattice on one wedge of a rotationally symmetric design and turns it round: every
// panel of the wedge repeats `order` times (docs/design.md §3.8). When the cut is also a mirror
// plane, the wedge is halved at the next one and its layout reflected: twice the repeats.
RemeshResult remesh_by_symmetry(const Mesh& design, const Topology& topology, const internal::RotationalSymmetry& symmetry,
                                const RemeshOptions& options, double cell) {
  const double diagonal = bounding_box_diagonal(design);
  const Eigen::Vector3d start = cut_reference(design, topology, symmetry);
  const double tolerance = symmetry_tolerance_share * diagonal;
  const Eigen::Vector3d half = internal::turn_about(symmetry.axis, M_PI / symmetry.order) * start;
  const Eigen::Vector3d far_normal = symmetry.axis.cross(half).normalized();
  const bool mirrored = internal::is_mirror_plane(design, topology, symmetry.centre, symmetry.axis.cross(start), tolerance) &&
                        internal::is_mirror_plane(design, topology, symmetry.centre, far_normal, tolerance);
  internal::RotationalSymmetry piece = symmetry;
  if (mirrored) piece.order *= 2;  // the half-wedge between two mirror planes
  const Eigen::Vector3d end = internal::turn_about(symmetry.axis, 2.0 * M_PI / piece.order) * start;
  // A design stored in single precision turns onto itself only to its rounding: the cut passes that
  // near the vertices along it, and the slivers it leaves there are welded away.
  const double cut_weld = std::max(cut_weld_share * diagonal, 2.0 * symmetry.deviation);
  const Mesh wedge = internal::wedge_of_surface(design, piece, start, 0.0, cut_weld);
  if (wedge.F.rows() == 0) throw InvalidInput("the wedge is empty");
  const Topology wedge_topology = build_topology(wedge);
  const double plane_tolerance = 10.0 * cut_weld;
  // A mirror cut is its own image: its samples meet their reflections without a link.
  const LinkCurves links = mirrored ? LinkCurves{} : LinkCurves([&](const Mesh& m, const auto& lines) {
    return link_cuts(m, lines, symmetry, start, end, plane_tolerance);
  });
  RemeshResult part = best_lattice(wedge, wedge_topology, options, cell, links);
  const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2.0 * far_normal * far_normal.transpose();
  const Mesh whole = turned_copies(part.mesh, symmetry, mirrored ? &reflection : nullptr);
  // The cuts' samples of neighbouring copies meet to rounding and the design's own asymmetry.
  const double weld = std::max(cut_weld_share * diagonal, 4.0 * symmetry.deviation);
  RemeshResult result = joined_copies(std::move(part), whole, piece.order, weld, design, topology);
  result.symmetry_order = symmetry.order;
  result.mirror_symmetric = mirrored;
  return result;
}

// A polyline whose every vertex lies within `tolerance` of the plane v·direction = offset.
bool on_plane(const Mesh& part, const internal::FeaturePolyline& line, const Eigen::Vector3d& direction, double offset,
              double tolerance) {
  for (const int v : line.vertices)
    if (std::abs(part.V.row(v).dot(direction) - offset) > tolerance) return false;
  return true;
}

// The first bay's two ends — the design's own end and the cut a bay along — are one curve and its
// image moved on: sampled alike, so that the moved copies of the bay meet node for node.
std::vector<internal::LinkedLines> link_bay_ends(const Mesh& part, const std::vector<internal::FeaturePolyline>& lines,
                                                 const internal::BaySymmetry& bays, double tolerance) {
  std::vector<int> at_start, at_cut;
  for (size_t l = 0; l < lines.size(); ++l) {
    if (!lines[l].is_boundary) continue;
    if (on_plane(part, lines[l], bays.direction, bays.start, tolerance)) at_start.push_back(static_cast<int>(l));
    else if (on_plane(part, lines[l], bays.direction, bays.start + bays.length, tolerance)) at_cut.push_back(static_cast<int>(l));
  }
  if (at_start.size() != 1 || at_cut.size() != 1)
    throw InvalidInput("the bay's ends are not one straight-across curve each (" + std::to_string(at_start.size()) + " and " +
                       std::to_string(at_cut.size()) + " polylines)");
  const internal::FeaturePolyline& lead = lines[at_start[0]];
  const internal::FeaturePolyline& follow = lines[at_cut[0]];
  const Eigen::Vector3d moved = part.V.row(lead.vertices.front()).transpose() + bays.length * bays.direction;
  const bool reversed = (part.V.row(follow.vertices.back()).transpose() - moved).norm() <
                        (part.V.row(follow.vertices.front()).transpose() - moved).norm();
  return {{.leader = at_start[0], .follower = at_cut[0], .reversed = reversed}};
}

// The copies of the first bay's layout moved on bay by bay over the design.
Mesh moved_copies(const Mesh& part, const internal::BaySymmetry& bays) {
  const long nv = part.V.rows(), nf = part.F.rows();
  Mesh whole;
  whole.V.resize(nv * bays.bays, 3);
  whole.F.resize(nf * bays.bays, 3);
  for (int k = 0; k < bays.bays; ++k) {
    whole.V.middleRows(k * nv, nv) = part.V.rowwise() + (k * bays.length * bays.direction).transpose();
    whole.F.middleRows(k * nf, nf) = part.F.array() + static_cast<int>(k * nv);
  }
  return whole;
}

// Lays the lattice on the first bay of a design of equal bays and moves it on: every panel of the
// bay repeats once per bay (docs/design.md §3.8).
RemeshResult remesh_by_bays(const Mesh& design, const Topology& topology, const internal::BaySymmetry& bays,
                            const RemeshOptions& options, double cell) {
  const double diagonal = bounding_box_diagonal(design);
  const double cut_weld = std::max(cut_weld_share * diagonal, 2.0 * bays.deviation);
  const Mesh bay = internal::part_below_plane(design, bays.direction, bays.start + bays.length, cut_weld);
  if (bay.F.rows() == 0) throw InvalidInput("the first bay is empty");
  const Topology bay_topology = build_topology(bay);
  const double plane_tolerance = std::max(10.0 * cut_weld, symmetry_tolerance_share * diagonal);
  const LinkCurves links = [&](const Mesh& m, const auto& lines) { return link_bay_ends(m, lines, bays, plane_tolerance); };
  RemeshResult part = best_lattice(bay, bay_topology, options, cell, links);
  const Mesh whole = moved_copies(part.mesh, bays);
  const double weld = std::max(cut_weld_share * diagonal, 4.0 * bays.deviation);
  RemeshResult result = joined_copies(std::move(part), whole, bays.bays, weld, design, topology);
  result.bays = bays.bays;
  return result;
}

// The layout laid by a symmetry of the design (`lay_out`), kept when `keep` says so of it; a
// symmetry that cannot be used is a warning in `unused`.
void keep_if(RemeshResult& result, const std::function<RemeshResult()>& lay_out,
             const std::function<bool(RemeshResult&)>& keep, const std::string& what, std::vector<std::string>& unused) {
  try {
    RemeshResult laid = lay_out();
    if (!keep(laid)) return;
    laid.candidates.insert(laid.candidates.end(), result.candidates.begin(), result.candidates.end());
    result = std::move(laid);
  } catch (const InvalidInput& why) {
    unused.push_back("the design's " + what + " could not be used (" + why.what() + "): laid out without it");
  }
}

}  // namespace

RemeshResult remesh_surface(const Mesh& design, const Topology& topology, const RemeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (design.F.rows() == 0) throw InvalidInput("the surface has no faces");
  require_edge_length(design, options);
  require_one_component(design, topology);
  const double cell = estimate_cell_share *
                      (options.estimate_tolerance > 0.0 ? options.estimate_tolerance : default_estimate_share * bounding_box_diagonal(design));
  RemeshResult result = best_lattice(design, topology, options, cell, {});
  if (options.use_symmetry) {
    const double tolerance = symmetry_tolerance_share * bounding_box_diagonal(design);
    std::vector<std::string> unused;
    const internal::RotationalSymmetry symmetry =
        internal::find_rotational_symmetry(design, topology, tolerance, max_symmetry_order);
    // A wedge's cuts add strips of their own: the turned layout is kept only when its estimate
    // (over the whole design, where the copies count once) is clearly lower (turned_layout_margin).
    const double whole_estimate = result.estimated_classes;
    if (symmetry.order >= 2)
      keep_if(
          result, [&] { return remesh_by_symmetry(design, topology, symmetry, options, cell); },
          [&](RemeshResult& turned) {
            turned.estimated_classes = internal::distinct_shape_count(turned.mesh, cell);
            return turned.estimated_classes < turned_layout_margin * whole_estimate;
          },
          std::to_string(symmetry.order) + "-fold symmetry", unused);
    // Bays, on a layout no turn laid and no isometry lifts to one shape, are kept when there are
    // enough for the loop to start from their repeated classes.
    const bool bays_may_help = result.symmetry_order == 1 && result.flattening_distortion > developable_distortion;
    const internal::BaySymmetry bays =
        bays_may_help ? internal::find_bay_symmetry(design, topology, tolerance, max_bays, min_bay_edges * options.edge_length)
                      : internal::BaySymmetry{};
    if (bays.bays >= min_bays)
      keep_if(
          result, [&] { return remesh_by_bays(design, topology, bays, options, cell); },
          [&](RemeshResult& moved) {
            moved.estimated_classes = internal::distinct_shape_count(moved.mesh, cell);
            return true;
          },
          std::to_string(bays.bays) + " equal bays", unused);
    result.warnings.insert(result.warnings.end(), unused.begin(), unused.end());
  }
  const Topology layout_topology = build_topology(result.mesh);
  result.quality = layout_quality(result.mesh, layout_topology, design, topology, &result.is_strip_face);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tessella
