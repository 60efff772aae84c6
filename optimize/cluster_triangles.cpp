#include "optimize/cluster_triangles.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "optimize/internal/planar_triangle.h"
#include "optimize/internal/procrustes.h"

namespace tessella {

namespace {

using internal::PlanarCanonical;
using internal::PlanarTriangle;

std::array<double, 3> sorted_edge_lengths(const std::array<Eigen::Vector2d, 3>& c) {
  std::array<double, 3> l{(c[1] - c[0]).norm(), (c[2] - c[1]).norm(), (c[0] - c[2]).norm()};
  std::sort(l.begin(), l.end());
  return l;
}

// Lower bound on the rigid distance from edge lengths: with corner errors d_l,
// Σ_pairs |d_a − d_b|² = 3 Σ|d_l|² − |Σ d_l|² ≤ 3 D, and each edge-length difference is at most
// |d_a − d_b|; sorted-to-sorted is the best matching of lengths. Lets assignment skip most classes.
double distance_lower_bound(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return (d0 * d0 + d1 * d1 + d2 * d2) / 3.0;
}

// The classes in the order of their longest edge, for scans that stop early: a class whose longest
// edge differs from a face's by δ lies at least δ²/3 from it (the bound above, one of its terms).
struct ClassesByLongestEdge {
  std::vector<int> order;       // class indices, longest edge ascending (ties by index)
  std::vector<double> longest;  // their longest edges, in that order
};

ClassesByLongestEdge by_longest_edge(const std::vector<std::array<double, 3>>& lengths) {
  ClassesByLongestEdge c;
  c.order.resize(lengths.size());
  std::iota(c.order.begin(), c.order.end(), 0);
  std::stable_sort(c.order.begin(), c.order.end(), [&](int a, int b) { return lengths[a][2] < lengths[b][2]; });
  for (int k : c.order) c.longest.push_back(lengths[k][2]);
  return c;
}

// Calls visit(k) for every class whose longest edge is within √(3 best) of `face_longest`, walking
// outward from it on both sides. `best` may shrink while visit runs; the walk then stops sooner.
// A class left out has its bound above best, so whatever a full scan would pick is visited.
template <class Visit>
void for_each_class_near(const ClassesByLongestEdge& c, double face_longest, const double& best, Visit&& visit) {
  const auto size = static_cast<std::ptrdiff_t>(c.longest.size());
  const std::ptrdiff_t start = std::lower_bound(c.longest.begin(), c.longest.end(), face_longest) - c.longest.begin();
  for (std::ptrdiff_t i = start; i < size; ++i) {
    const double d = c.longest[i] - face_longest;
    if (d * d / 3.0 > best) break;
    visit(c.order[i]);
  }
  for (std::ptrdiff_t i = start - 1; i >= 0; --i) {
    const double d = c.longest[i] - face_longest;
    if (d * d / 3.0 > best) break;
    visit(c.order[i]);
  }
}

}  // namespace

struct CongruenceClasses::State {
  bool allow_mirror = true;
  Mesh surface;
  std::vector<PlanarTriangle> faces;
  std::vector<std::array<double, 3>> face_lengths;
  std::vector<char> is_custom;
  std::vector<CanonicalTriangle> types;
  std::vector<int> type_of_face;
  std::vector<double> distance;
  std::vector<char> is_class_changed;  // classes that gained or lost members in the last assign
  // Each face's match to its class's canonical, as of the last assign or distance update (the
  // placement reuses it instead of matching again); stale once faces or canonicals change.
  std::vector<internal::PlanarMatch> match;
  bool match_current = false;

  int face_count() const { return static_cast<int>(faces.size()); }

  // Each canonical in the plane, with its sorted edge lengths (for the distance lower bound).
  std::pair<std::vector<PlanarCanonical>, std::vector<std::array<double, 3>>> planar_canonicals() const {
    std::pair<std::vector<PlanarCanonical>, std::vector<std::array<double, 3>>> out;
    for (const auto& t : types) {
      out.first.push_back(internal::make_planar(t));
      out.second.push_back(sorted_edge_lengths(out.first.back().c));
    }
    return out;
  }

  std::vector<std::vector<const PlanarTriangle*>> members_by_type() const {
    std::vector<std::vector<const PlanarTriangle*>> members(types.size());
    for (int f = 0; f < face_count(); ++f)
      if (type_of_face[f] >= 0) members[type_of_face[f]].push_back(&faces[f]);
    return members;
  }

  // Per face: its nearest class other than its own (lower index on ties; −1 for custom faces).
  std::vector<int> nearest_other_class() const {
    const auto [canonicals, lengths] = planar_canonicals();
    const ClassesByLongestEdge sorted = by_longest_edge(lengths);
    std::vector<int> nearest(face_count(), -1);
    tbb::parallel_for(tbb::blocked_range<int>(0, face_count(), 512), [&](const tbb::blocked_range<int>& r) {
      for (int f = r.begin(); f < r.end(); ++f) {
        const int own = type_of_face[f];
        if (own < 0) continue;
        double best = std::numeric_limits<double>::infinity();
        for_each_class_near(sorted, face_lengths[f][2], best, [&](int k) {
          if (k == own || distance_lower_bound(lengths[k], face_lengths[f]) > best) return;
          const double d = internal::match_planar(canonicals[k].c, faces[f].q, allow_mirror).squared_distance;
          if (d < best || (d == best && k < nearest[f])) best = d, nearest[f] = k;
        });
      }
    });
    return nearest;
  }

  void update_distances() {
    const std::vector<PlanarCanonical> canonicals = planar_canonicals().first;
    tbb::parallel_for(tbb::blocked_range<int>(0, face_count(), 1024), [&](const tbb::blocked_range<int>& r) {
      for (int f = r.begin(); f < r.end(); ++f) {
        if (type_of_face[f] < 0) {
          distance[f] = 0.0;
          continue;
        }
        const PlanarCanonical& c = canonicals[type_of_face[f]];
        match[f] = internal::match_planar(c.c, faces[f].q, allow_mirror);
        distance[f] = match[f].squared_distance;
      }
    });
    match_current = true;
  }
};

CongruenceClasses::CongruenceClasses(bool allow_mirror) : state_(std::make_unique<State>()) {
  state_->allow_mirror = allow_mirror;
}
CongruenceClasses::~CongruenceClasses() = default;
CongruenceClasses::CongruenceClasses(CongruenceClasses&&) noexcept = default;
CongruenceClasses& CongruenceClasses::operator=(CongruenceClasses&&) noexcept = default;

void CongruenceClasses::set_surface(const Mesh& surface, bool refresh_distances) {
  State& s = *state_;
  const int face_count = static_cast<int>(surface.F.rows());
  const bool first = s.faces.size() != static_cast<size_t>(face_count);
  s.faces.resize(face_count);
  s.face_lengths.resize(face_count);
  s.match.resize(face_count);
  s.match_current = false;
  tbb::parallel_for(tbb::blocked_range<int>(0, face_count, 1024), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f < r.end(); ++f) {
      s.faces[f] = internal::make_planar(face_corners(surface, f));
      s.face_lengths[f] = sorted_edge_lengths(s.faces[f].q);
    }
  });
  if (first) {
    s.is_custom.assign(face_count, 0);
    s.type_of_face.assign(face_count, -1);
    s.distance.assign(face_count, 0.0);
    s.types.clear();
  }
  if (!s.types.empty() && refresh_distances) s.update_distances();
}

void CongruenceClasses::reset_to_one_class() {
  State& s = *state_;
  if (s.faces.empty()) throw InvalidInput("clustering needs at least one face");
  int seed = -1;
  for (int f = 0; f < s.face_count() && seed < 0; ++f)
    if (!s.is_custom[f]) seed = f;
  if (seed < 0) seed = 0;
  // Start from the first face's own shape; the Procrustes refit then moves it to the class mean.
  Eigen::Matrix3d corners;
  for (int l = 0; l < 3; ++l) corners.row(l) << s.faces[seed].q[l].x(), s.faces[seed].q[l].y(), 0.0;
  s.types.assign(1, canonicalize(corners));
  s.match_current = false;
  for (int f = 0; f < s.face_count(); ++f) s.type_of_face[f] = s.is_custom[f] ? -1 : 0;
  refit();
}

void CongruenceClasses::add_class_from_face(int f) {
  State& s = *state_;
  Eigen::Matrix3d corners;
  for (int l = 0; l < 3; ++l) corners.row(l) << s.faces[f].q[l].x(), s.faces[f].q[l].y(), 0.0;
  s.types.push_back(canonicalize(corners));
  s.match_current = false;
  if (!s.is_custom[f]) {
    s.type_of_face[f] = static_cast<int>(s.types.size()) - 1;
    s.distance[f] = 0.0;
  }
}

void CongruenceClasses::remove_class(int k) {
  State& s = *state_;
  if (s.types.size() < 2 || k < 0 || k >= static_cast<int>(s.types.size()))
    throw InvalidInput("remove_class: class out of range or the last class");
  s.types.erase(s.types.begin() + k);
  // The removed class's members start their search at class 0 (assign keeps the nearest).
  for (int& t : s.type_of_face) t = t == k ? 0 : (t > k ? t - 1 : t);  // −1 (custom) stays
  s.match_current = false;
  assign();
}

std::vector<double> CongruenceClasses::removal_misfits(int procrustes_steps) const {
  const State& s = *state_;
  const int type_count = static_cast<int>(s.types.size());
  if (type_count < 2) throw InvalidInput("removal_misfits: needs at least two classes");
  const std::vector<int> heir = s.nearest_other_class();
  std::vector<std::vector<int>> member_faces(type_count);
  for (int f = 0; f < s.face_count(); ++f)
    if (s.type_of_face[f] >= 0) member_faces[s.type_of_face[f]].push_back(f);
  std::vector<double> misfit(type_count, 0.0);
  tbb::parallel_for(0, type_count, [&](int k) {  // each k writes its own slot: thread-independent
    std::vector<int> heirs;
    for (int f : member_faces[k]) heirs.push_back(heir[f]);
    std::sort(heirs.begin(), heirs.end());
    heirs.erase(std::unique(heirs.begin(), heirs.end()), heirs.end());
    for (int j : heirs) {
      std::vector<const PlanarTriangle*> merged;
      for (int f : member_faces[j]) merged.push_back(&s.faces[f]);
      for (int f : member_faces[k])
        if (heir[f] == j) merged.push_back(&s.faces[f]);
      double sum = 0.0;
      int iterations = 0;
      const CanonicalTriangle refitted =
          internal::refine_canonical(merged, s.types[j], s.allow_mirror, procrustes_steps, 1e-12, sum, iterations);
      const PlanarCanonical planar = internal::make_planar(refitted);
      for (const PlanarTriangle* face : merged)
        misfit[k] = std::max(misfit[k], internal::match_planar(planar.c, face->q, s.allow_mirror).squared_distance);
    }
  });
  return misfit;
}

CongruenceClasses CongruenceClasses::copy() const {
  CongruenceClasses other(state_->allow_mirror);
  *other.state_ = *state_;
  return other;
}

void CongruenceClasses::set_custom_faces(const std::vector<char>& is_custom) {
  State& s = *state_;
  s.is_custom = is_custom;
  s.is_custom.resize(s.faces.size(), 0);
  for (int f = 0; f < s.face_count(); ++f)
    if (s.is_custom[f]) s.type_of_face[f] = -1;
    else if (s.type_of_face[f] < 0 && !s.types.empty()) s.type_of_face[f] = 0;
  if (!s.types.empty()) s.update_distances();
}

int CongruenceClasses::assign() {
  State& s = *state_;
  const auto [canonicals, lengths] = s.planar_canonicals();
  const ClassesByLongestEdge sorted = by_longest_edge(lengths);
  std::vector<int> changed(s.face_count(), 0);
  std::vector<int> previous = s.type_of_face;
  tbb::parallel_for(tbb::blocked_range<int>(0, s.face_count(), 512), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f < r.end(); ++f) {
      if (s.is_custom[f]) continue;
      const PlanarTriangle& face = s.faces[f];
      // Start from the current class so that pruning bites at once; ties still go to the lower index.
      int best = s.type_of_face[f] >= 0 ? s.type_of_face[f] : 0;
      internal::PlanarMatch best_match = internal::match_planar(canonicals[best].c, face.q, s.allow_mirror);
      for_each_class_near(sorted, s.face_lengths[f][2], best_match.squared_distance, [&](int k) {
        if (k == best) return;
        const double bound = distance_lower_bound(lengths[k], s.face_lengths[f]);
        if (bound > best_match.squared_distance) return;
        const internal::PlanarMatch m = internal::match_planar(canonicals[k].c, face.q, s.allow_mirror);
        if (m.squared_distance < best_match.squared_distance ||
            (m.squared_distance == best_match.squared_distance && k < best)) {
          best = k;
          best_match = m;
        }
      });
      changed[f] = best != s.type_of_face[f];
      s.type_of_face[f] = best;
      s.distance[f] = best_match.squared_distance;
      s.match[f] = best_match;
    }
  });
  s.match_current = true;
  int count = 0;
  s.is_class_changed.assign(s.types.size(), 0);
  for (int f = 0; f < s.face_count(); ++f)
    if (changed[f]) {
      ++count;
      if (previous[f] >= 0) s.is_class_changed[previous[f]] = 1;
      s.is_class_changed[s.type_of_face[f]] = 1;
    }
  return count;
}

void CongruenceClasses::refit(int procrustes_iterations) { refit_classes(procrustes_iterations, false); }

void CongruenceClasses::refit_classes(int procrustes_iterations, bool only_changed) {
  State& s = *state_;
  const auto members = s.members_by_type();
  tbb::parallel_for(0, static_cast<int>(s.types.size()), [&](int k) {
    if (only_changed && (k >= static_cast<int>(s.is_class_changed.size()) || !s.is_class_changed[k])) return;
    if (members[k].empty()) return;  // an empty class keeps its shape; it may win faces back
    double sum = 0.0;
    int iterations = 0;
    s.types[k] = internal::refine_canonical(members[k], s.types[k], s.allow_mirror, procrustes_iterations, 1e-12,
                                            sum, iterations);
  });
  s.update_distances();
}

int CongruenceClasses::run_kmeans(int max_iterations, double settled_share, int polish_steps) {
  int iteration = 0;
  const int settled = static_cast<int>(settled_share * state_->face_count());
  while (iteration < max_iterations) {
    ++iteration;
    const int changed = assign();
    if (changed <= settled) break;
    // Warm-started, and only where members moved: a few Procrustes steps per round suffice.
    refit_classes(3, true);
  }
  if (polish_steps > 0) refit(polish_steps);
  return iteration;
}

std::vector<double> CongruenceClasses::grow_to(int types, int max_kmeans_iterations, double settled_share) {
  // Intermediate class counts only seed the next class, so they settle loosely (1 % of faces may
  // still move); the final count runs to the caller's criterion.
  const int loose_rounds = std::min(max_kmeans_iterations, 10);
  const double loose_share = std::max(settled_share, 0.01);
  std::vector<double> totals;
  if (state_->types.empty()) reset_to_one_class();
  auto settle = [&] {
    if (type_count() >= types) run_kmeans(max_kmeans_iterations, settled_share);
    else run_kmeans(loose_rounds, loose_share, 3);
  };
  settle();
  totals.push_back(total_distance());
  while (type_count() < types) {
    add_class_from_face(worst_face());
    settle();
    totals.push_back(total_distance());
  }
  return totals;
}

int CongruenceClasses::type_count() const { return static_cast<int>(state_->types.size()); }
const std::vector<CanonicalTriangle>& CongruenceClasses::types() const { return state_->types; }
const std::vector<int>& CongruenceClasses::type_of_face() const { return state_->type_of_face; }
const std::vector<double>& CongruenceClasses::distance_of_face() const { return state_->distance; }

double CongruenceClasses::total_distance() const {
  double sum = 0.0;
  for (double d : state_->distance) sum += d;
  return sum;
}

int CongruenceClasses::worst_face() const {
  const auto& d = state_->distance;
  int worst = 0;
  for (int f = 1; f < static_cast<int>(d.size()); ++f)
    if (d[f] > d[worst]) worst = f;
  return worst;
}

TriangleFit CongruenceClasses::fit_of_face(int f) const {
  const State& s = *state_;
  const PlanarTriangle& face = s.faces[f];
  if (s.type_of_face[f] < 0) {
    TriangleFit identity;
    return identity;
  }
  const PlanarCanonical c = internal::make_planar(s.types[s.type_of_face[f]]);
  if (s.match_current) return internal::fit_from_match(s.match[f], c, face);
  const internal::PlanarMatch match = internal::match_planar(c.c, face.q, s.allow_mirror);
  return internal::fit_from_match(match, c, face);
}

ClusterResult cluster_triangles(const Mesh& mesh, const ClusterOptions& options) {
  const int face_count = static_cast<int>(mesh.F.rows());
  if (options.types < 1 || options.types > face_count)
    throw InvalidInput("cluster_triangles: " + std::to_string(options.types) + " types must be between 1 and the face count " +
                       std::to_string(face_count));
  CongruenceClasses classes(options.allow_mirror);
  classes.set_surface(mesh);
  ClusterResult result;
  result.total_distance_by_types = classes.grow_to(options.types, options.max_kmeans_iterations);
  result.types = classes.types();
  result.type_of_face = classes.type_of_face();
  result.fits.resize(face_count);
  for (int f = 0; f < face_count; ++f) result.fits[f] = classes.fit_of_face(f);
  result.total_distance = classes.total_distance();
  return result;
}

}  // namespace tessella
