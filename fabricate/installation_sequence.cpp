#include "fabricate/installation_sequence.h"

#include <algorithm>
#include <limits>

namespace tessella {
namespace {

double centroid_z(const Mesh& mesh, int f) {
  return (mesh.V(mesh.F(f, 0), 2) + mesh.V(mesh.F(f, 1), 2) + mesh.V(mesh.F(f, 2), 2)) / 3.0;
}

// The seed faces of the not yet sequenced component with the lowest support: faces touching the
// lowest boundary loop that still has unsequenced faces, or else the lowest unsequenced face.
std::vector<int> support_faces(const Mesh& mesh, const Topology& topology,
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
  std::vector<int> seeds;
  if (best_loop >= 0) {
    for (int v : topology.boundary_loops[best_loop])
      for (int f : faces_at_vertex[v])
        if (!done[f]) seeds.push_back(f);
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    return seeds;
  }
  // A closed component (or the rest of one): its lowest face. Reached only when no boundary loop
  // touches an unsequenced face, so this face's whole component is closed.
  int lowest = -1;
  double lowest_z = std::numeric_limits<double>::infinity();
  for (int f = 0; f < static_cast<int>(mesh.F.rows()); ++f)
    if (!done[f] && centroid_z(mesh, f) < lowest_z) {
      lowest_z = centroid_z(mesh, f);
      lowest = f;
    }
  if (lowest >= 0) seeds.push_back(lowest);
  return seeds;
}

}  // namespace

InstallationSequence installation_sequence(const Mesh& mesh, const Topology& topology) {
  const int face_count = static_cast<int>(mesh.F.rows());
  std::vector<std::vector<int>> faces_at_vertex(mesh.V.rows());
  for (int f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k) faces_at_vertex[mesh.F(f, k)].push_back(f);

  InstallationSequence result;
  result.zone.assign(face_count, -1);
  result.sequence.assign(face_count, 0);
  result.order.reserve(face_count);
  std::vector<char> done(face_count, 0);
  while (static_cast<int>(result.order.size()) < face_count) {
    std::vector<int> layer = support_faces(mesh, topology, faces_at_vertex, done);
    for (int f : layer) done[f] = 1;
    for (int zone = 0; !layer.empty(); ++zone) {
      std::vector<int> next;
      for (int f : layer) {
        result.zone[f] = zone;
        result.order.push_back(f);
        result.sequence[f] = static_cast<int>(result.order.size());
        for (int k = 0; k < 3; ++k) {
          const int g = topology.face_neighbours(f, k);
          if (g >= 0 && !done[g]) {
            done[g] = 1;
            next.push_back(g);
          }
        }
      }
      std::sort(next.begin(), next.end());
      layer = std::move(next);
    }
  }
  return result;
}

}  // namespace tessella
