#include "fabricate/installation_sequence.h"

#include <deque>
#include <limits>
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

}  // namespace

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
  std::vector<char> queued(face_count, 0);
  int zone = 0, in_zone = 0;  // zones are numbered from 1, like the sequence
  while (static_cast<int>(result.order.size()) < face_count) {
    const int start = start_face(mesh, topology, faces_at_vertex, queued);
    result.start_faces.push_back(start);
    ++zone, in_zone = 0;
    std::deque<int> queue{start};
    queued[start] = 1;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      if (in_zone == options.max_zone_panels) ++zone, in_zone = 0;
      ++in_zone;
      result.zone[f] = zone;
      result.order.push_back(f);
      result.sequence[f] = static_cast<int>(result.order.size());
      int placed_neighbours = 0;
      for (int k = 0; k < 3; ++k) {
        const int g = topology.face_neighbours(f, k);
        if (g < 0) continue;
        if (result.sequence[g] > 0 && g != f) ++placed_neighbours;
        if (!queued[g]) {
          queued[g] = 1;
          queue.push_back(g);
        }
      }
      result.is_closing[f] = placed_neighbours == 3;
    }
  }
  return result;
}

}  // namespace tessella
