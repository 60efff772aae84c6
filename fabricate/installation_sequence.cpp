#include "fabricate/installation_sequence.h"

#include <algorithm>
#include <deque>
#include <queue>
#include <limits>
#include <set>
#include <tuple>

#include "core/errors.h"

namespace tessella {
namespace {

double centroid_z(const Mesh& mesh, int f) {
  return (mesh.V(mesh.F(f, 0), 2) + mesh.V(mesh.F(f, 1), 2) + mesh.V(mesh.F(f, 2), 2)) / 3.0;
}

// The boundary loop with the lowest mean z among those that still touch an unplaced face, as a
// per-vertex mark; all false when none does (the rest is closed).
std::vector<char> support_loop(const Mesh& mesh, const Topology& topology,
                               const std::vector<std::vector<int>>& faces_at_vertex,
                               const std::vector<char>& done) {
  int best_loop = -1;
  double best_z = std::numeric_limits<double>::infinity();
  for (int l = 0; l < static_cast<int>(topology.boundary_loops.size()); ++l) {
    const std::vector<int>& loop = topology.boundary_loops[l];
    if (loop.empty()) continue;
    bool open = false;
    double z = 0.0;
    for (int v : loop) {
      z += mesh.V(v, 2);
      for (int f : faces_at_vertex[v]) open = open || !done[f];
    }
    z /= static_cast<double>(loop.size());
    if (open && z < best_z) {
      best_z = z;
      best_loop = l;
    }
  }
  std::vector<char> on_loop(mesh.V.rows(), 0);
  if (best_loop >= 0)
    for (int v : topology.boundary_loops[best_loop]) on_loop[v] = 1;
  return on_loop;
}

// The first face of the next component: the unplaced face on the lowest boundary edge of the
// support loop, or else the lowest unplaced face. A loop touching an unplaced face through a
// corner only (its edges' faces all placed) falls through to the lowest face of that component.
int start_face(const Mesh& mesh, const Topology& topology,
               const std::vector<std::vector<int>>& faces_at_vertex, const std::vector<char>& done) {
  const std::vector<char> on_loop = support_loop(mesh, topology, faces_at_vertex, done);
  const int face_count = static_cast<int>(mesh.F.rows());
  int best = -1;
  double best_z = std::numeric_limits<double>::infinity();
  for (int f = 0; f < face_count; ++f) {
    if (done[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.F(f, k), v = mesh.F(f, (k + 1) % 3);
      if (topology.face_neighbours(f, k) >= 0 || !on_loop[u] || !on_loop[v]) continue;
      const double z = 0.5 * (mesh.V(u, 2) + mesh.V(v, 2));
      if (z < best_z) best_z = z, best = f;
    }
  }
  if (best >= 0) return best;
  double lowest_z = std::numeric_limits<double>::infinity();
  for (int f = 0; f < face_count; ++f)
    if (!done[f] && centroid_z(mesh, f) < lowest_z) lowest_z = centroid_z(mesh, f), best = f;
  return best;
}

// The installation as zones, each a run of the order: per zone its faces in order.
struct Zones {
  std::vector<std::vector<int>> faces;
};

// Whether laying `blocks` in this order sets every face of blocks first…last against a face placed
// before it (or is its component's start). Faces outside that stretch keep what they had before.
bool sets_against_placed(const Topology& topology, const std::vector<std::vector<int>>& blocks, size_t first,
                         size_t last, const std::vector<char>& is_start, std::vector<long>& position) {
  long next = 0;
  for (size_t b = 0; b < first; ++b) next += static_cast<long>(blocks[b].size());
  for (size_t b = first; b <= last; ++b)
    for (const int f : blocks[b]) position[f] = next++;
  for (size_t b = first; b <= last; ++b)
    for (const int f : blocks[b]) {
      if (is_start[f]) continue;
      bool placed = false;
      for (int k = 0; k < 3 && !placed; ++k) {
        const int g = topology.face_neighbours(f, k);
        placed = g >= 0 && position[g] < position[f];
      }
      if (!placed) return false;
    }
  return true;
}

// Zones smaller than half max_zone_panels — the leftovers at an edge a full zone leaves — join an
// edge-adjacent zone of their component (docs/design.md §8.2): the smallest first, into a zone the
// merged one stays under 1.5 × max_zone_panels with if one can, of those the zone that follows or
// precedes it in the order (nothing moves), else the one giving the smallest merged zone, whose
// panels, laid right after the earlier zone's, must each still be set against a placed panel. The
// merged zone is two edge-connected patches sharing an edge, so it is edge-connected; a component
// smaller than half keeps its one zone.
void merge_small_zones(const Topology& topology, int max_zone_panels, const std::vector<char>& is_start,
                       Zones& zones) {
  const int face_count = static_cast<int>(is_start.size());
  std::vector<long> position(face_count, 0);
  std::vector<int> zone_of(face_count, 0);
  std::set<size_t> stuck;  // small zones no neighbour can take without breaking the order
  const auto number_faces = [&] {
    long next = 0;
    for (size_t z = 0; z < zones.faces.size(); ++z)
      for (const int f : zones.faces[z]) zone_of[f] = static_cast<int>(z), position[f] = next++;
  };
  for (;;) {
    number_faces();
    size_t small = zones.faces.size();
    for (size_t z = 0; z < zones.faces.size(); ++z)
      if (2 * static_cast<long>(zones.faces[z].size()) < max_zone_panels && !stuck.count(z) &&
          (small == zones.faces.size() || zones.faces[z].size() < zones.faces[small].size()))
        small = z;
    if (small == zones.faces.size()) return;
    std::set<size_t> touching;
    for (const int f : zones.faces[small])
      for (int k = 0; k < 3; ++k) {
        const int g = topology.face_neighbours(f, k);
        if (g >= 0 && zone_of[g] != static_cast<int>(small)) touching.insert(zone_of[g]);
      }
    std::vector<size_t> candidates(touching.begin(), touching.end());
    const auto rank = [&](size_t z) {
      const bool adjacent_in_order = z + 1 == small || small + 1 == z;
      const size_t merged_size = zones.faces[z].size() + zones.faces[small].size();
      const bool oversized = 2 * static_cast<long>(merged_size) >= 3L * max_zone_panels;
      return std::make_tuple(oversized, !adjacent_in_order, merged_size, z);
    };
    std::sort(candidates.begin(), candidates.end(), [&](size_t a, size_t b) { return rank(a) < rank(b); });
    bool merged = false;
    for (const size_t other : candidates) {
      const size_t earlier = std::min(small, other), later = std::max(small, other);
      std::vector<std::vector<int>> blocks = zones.faces;
      blocks[earlier].insert(blocks[earlier].end(), blocks[later].begin(), blocks[later].end());
      blocks.erase(blocks.begin() + static_cast<long>(later));
      if (!sets_against_placed(topology, blocks, earlier, later - 1, is_start, position)) {
        number_faces();  // the trial moved positions: back to the order as it stands
        continue;
      }
      zones.faces = std::move(blocks);
      std::set<size_t> renumbered;  // zones after `later` moved down by one
      for (const size_t z : stuck) renumbered.insert(z > later ? z - 1 : z);
      stuck = std::move(renumbered);
      merged = true;
      break;
    }
    if (!merged) stuck.insert(small);
  }
}

// The sequence, zones and closing marks of the laid zones.
void lay_out(const Topology& topology, const Zones& zones, InstallationSequence& result) {
  result.order.clear();
  std::vector<int> placed_count(result.zone.size(), 0);
  for (size_t z = 0; z < zones.faces.size(); ++z)
    for (const int f : zones.faces[z]) {
      result.order.push_back(f);
      result.zone[f] = static_cast<int>(z) + 1;
      result.sequence[f] = static_cast<int>(result.order.size());
      result.is_closing[f] = placed_count[f] == 3;
      for (int k = 0; k < 3; ++k) {
        const int g = topology.face_neighbours(f, k);
        if (g >= 0) ++placed_count[g];
      }
    }
}

}  // namespace

// Breadth-first distance over edge adjacency from `start` to every face of its component (-1 elsewhere).
std::vector<int> distances_from(const Topology& topology, int start, int face_count) {
  std::vector<int> distance(face_count, -1);
  std::deque<int> queue{start};
  distance[start] = 0;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int g = topology.face_neighbours(f, k);
      if (g >= 0 && distance[g] < 0) distance[g] = distance[f] + 1, queue.push_back(g);
    }
  }
  return distance;
}

InstallationSequence installation_sequence(const Mesh& mesh, const Topology& topology,
                                           const InstallationSequenceOptions& options) {
  if (options.max_zone_panels < 1)
    throw InvalidInput("installation_sequence: max_zone_panels must be at least 1");
  const int face_count = static_cast<int>(mesh.F.rows());
  std::vector<std::vector<int>> faces_at_vertex(mesh.V.rows());
  for (int f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k) faces_at_vertex[mesh.F(f, k)].push_back(f);

  InstallationSequence result;
  result.zone.assign(face_count, -1);
  result.sequence.assign(face_count, 0);
  result.is_closing.assign(face_count, 0);
  result.order.reserve(face_count);
  std::vector<char> placed(face_count, 0), in_zone(face_count, 0);
  std::vector<int> placed_count(face_count, 0);  // placed neighbours of each face
  const auto place = [&](int f, int zone) {
    placed[f] = 1;
    result.zone[f] = zone;
    result.order.push_back(f);
    result.sequence[f] = static_cast<int>(result.order.size());
    result.is_closing[f] = placed_count[f] == 3;
  };
  int zone = 0;  // numbered from 1, like the sequence
  while (static_cast<int>(result.order.size()) < face_count) {
    const int start = start_face(mesh, topology, faces_at_vertex, placed);
    result.start_faces.push_back(start);
    // Zones are compact patches: each grows breadth-first from its seed, and the next seed is the
    // placed region's neighbour nearest the start edge, so the work moves away from the support.
    const std::vector<int> distance = distances_from(topology, start, face_count);
    using Entry = std::pair<int, int>;  // distance from the start face, face
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier;
    frontier.push({0, start});
    while (!frontier.empty()) {
      const int seed = frontier.top().second;
      frontier.pop();
      if (placed[seed]) continue;
      ++zone;
      // Within a zone, the candidate with most placed neighbours goes first (ties: first found), so
      // notches are filled as the patch grows instead of being left as pockets for later zones.
      using Candidate = std::tuple<int, long, int>;  // −placed neighbours, order found, face
      std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
      long found = 0;
      queue.push({-placed_count[seed], found++, seed});
      std::vector<int> queued{seed};
      in_zone[seed] = 1;
      int size = 0;
      while (!queue.empty() && size < options.max_zone_panels) {
        const auto [minus_count, order, f] = queue.top();
        queue.pop();
        if (placed[f] || -minus_count != placed_count[f]) continue;  // placed, or a stale entry
        place(f, zone);
        ++size;
        for (int k = 0; k < 3; ++k) {
          const int g = topology.face_neighbours(f, k);
          if (g < 0 || placed[g]) continue;
          ++placed_count[g];
          frontier.push({distance[g], g});
          if (!in_zone[g]) in_zone[g] = 1, queued.push_back(g);
          queue.push({-placed_count[g], found++, g});
        }
      }
      for (const int f : queued) in_zone[f] = 0;
    }
  }
  Zones zones;
  std::vector<char> is_start(face_count, 0);
  for (const int f : result.start_faces) is_start[f] = 1;
  for (const int f : result.order) {
    if (zones.faces.empty() || result.zone[f] != result.zone[zones.faces.back().front()]) zones.faces.emplace_back();
    zones.faces.back().push_back(f);
  }
  merge_small_zones(topology, options.max_zone_panels, is_start, zones);
  lay_out(topology, zones, result);
  return result;
}

}  // namespace tessella
