#include "core/topology.h"

#include <algorithm>
#include <array>
#include <string>
#include <unordered_map>

#include "core/errors.h"

namespace tessella {
namespace {

struct HalfEdgeRef {
  int face;
  int corner;
};

std::vector<std::vector<int>> trace_boundary_loops(const Mesh& mesh, const Topology& topology) {
  // Boundary half-edges run from corner k to k+1 of their one face; follow them tail to head.
  const int vertex_count = static_cast<int>(mesh.V.rows());
  std::vector<int> next(vertex_count, -1);
  for (int e = 0; e < topology.edge_count(); ++e) {
    if (!topology.is_boundary_edge(e)) continue;
    const int f = topology.edge_faces(e, 0);
    for (int k = 0; k < 3; ++k) {
      if (topology.face_edges(f, k) != e) continue;
      const int from = mesh.F(f, k), to = mesh.F(f, (k + 1) % 3);
      if (next[from] >= 0) next[from] = -2;  // pinched vertex: several boundary fans
      else next[from] = to;
    }
  }
  std::vector<std::vector<int>> loops;
  std::vector<char> visited(vertex_count, 0);
  for (int start = 0; start < vertex_count; ++start) {
    if (next[start] < 0 || visited[start]) continue;
    std::vector<int> loop;
    int v = start;
    while (v >= 0 && !visited[v]) {
      visited[v] = 1;
      loop.push_back(v);
      v = next[v];
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

Topology build_topology(const Mesh& mesh) {
  const int face_count = static_cast<int>(mesh.F.rows());
  const int vertex_count = static_cast<int>(mesh.V.rows());
  Topology topology;
  topology.face_edges.resize(face_count, 3);
  topology.face_neighbours.setConstant(face_count, 3, -1);

  // Sort half-edges by their undirected key so that each edge's faces sit side by side; this is
  // deterministic and cache-friendly, unlike a hash map keyed on pairs.
  struct Key {
    long long key;
    int face;
    int corner;
  };
  std::vector<Key> half_edges;
  half_edges.reserve(3 * static_cast<size_t>(face_count));
  for (int f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k) {
      const long long a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      half_edges.push_back({std::min(a, b) * vertex_count + std::max(a, b), f, k});
    }
  std::sort(half_edges.begin(), half_edges.end(), [](const Key& x, const Key& y) {
    return x.key != y.key ? x.key < y.key : (x.face != y.face ? x.face < y.face : x.corner < y.corner);
  });

  std::vector<std::array<int, 2>> edges, edge_faces;
  edges.reserve(half_edges.size() / 2 + 16);
  edge_faces.reserve(half_edges.size() / 2 + 16);
  for (size_t i = 0; i < half_edges.size();) {
    size_t j = i;
    while (j < half_edges.size() && half_edges[j].key == half_edges[i].key) ++j;
    const int a = static_cast<int>(half_edges[i].key / vertex_count);
    const int b = static_cast<int>(half_edges[i].key % vertex_count);
    if (j - i > 2)
      throw InvalidInput("non-manifold edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") is shared by " + std::to_string(j - i) + " faces");
    const int e = static_cast<int>(edges.size());
    edges.push_back({a, b});
    const HalfEdgeRef h0{half_edges[i].face, half_edges[i].corner};
    topology.face_edges(h0.face, h0.corner) = e;
    if (j - i == 2) {
      const HalfEdgeRef h1{half_edges[i + 1].face, half_edges[i + 1].corner};
      if (mesh.F(h0.face, h0.corner) == mesh.F(h1.face, h1.corner))
        throw InvalidInput("inconsistent orientation: faces " + std::to_string(h0.face) + " and " +
                           std::to_string(h1.face) + " traverse edge (" + std::to_string(a) +
                           ", " + std::to_string(b) + ") in the same direction");
      topology.face_edges(h1.face, h1.corner) = e;
      topology.face_neighbours(h0.face, h0.corner) = h1.face;
      topology.face_neighbours(h1.face, h1.corner) = h0.face;
      edge_faces.push_back({h0.face, h1.face});
    } else {
      edge_faces.push_back({h0.face, -1});
    }
    i = j;
  }

  const int edge_count = static_cast<int>(edges.size());
  topology.edges.resize(edge_count, 2);
  topology.edge_faces.resize(edge_count, 2);
  topology.valence.setZero(vertex_count);
  topology.is_boundary_vertex.setConstant(vertex_count, false);
  for (int e = 0; e < edge_count; ++e) {
    topology.edges(e, 0) = edges[e][0];
    topology.edges(e, 1) = edges[e][1];
    topology.edge_faces(e, 0) = edge_faces[e][0];
    topology.edge_faces(e, 1) = edge_faces[e][1];
    ++topology.valence(edges[e][0]);
    ++topology.valence(edges[e][1]);
    if (edge_faces[e][1] < 0) {
      topology.is_boundary_vertex(edges[e][0]) = true;
      topology.is_boundary_vertex(edges[e][1]) = true;
    }
  }
  topology.boundary_loops = trace_boundary_loops(mesh, topology);
  return topology;
}

}  // namespace tessella
