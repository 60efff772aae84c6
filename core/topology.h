#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"

namespace tessella {

/// Connectivity of a triangle mesh, built once and shared by every stage.
/// Edge e joins vertices edges(e,0) < edges(e,1); edge_faces(e,·) are the one or two faces on it
/// (-1 where there is none: a boundary edge). face_edges(f,k) is the edge from corner k to corner
/// k+1 of face f, and face_neighbours(f,k) the face across it (-1 on the boundary).
struct Topology {
  Eigen::MatrixX2i edges;
  Eigen::MatrixX2i edge_faces;
  Eigen::MatrixX3i face_edges;
  Eigen::MatrixX3i face_neighbours;
  std::vector<std::vector<int>> boundary_loops;  ///< vertex indices, each loop in boundary order
  Eigen::VectorXi valence;                        ///< #V, number of edges at each vertex
  Eigen::Matrix<bool, Eigen::Dynamic, 1> is_boundary_vertex;

  int edge_count() const { return static_cast<int>(edges.rows()); }
  bool is_boundary_edge(int e) const { return edge_faces(e, 1) < 0; }
};

/// Builds the connectivity of mesh. Throws InvalidInput when an edge has more than two faces
/// (non-manifold) or when two faces traverse a shared edge in the same direction (inconsistent
/// orientation). Indices must already be in range (see validate_mesh).
Topology build_topology(const Mesh& mesh);

}  // namespace tessella
