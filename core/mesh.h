#pragma once
#include <Eigen/Core>

namespace tessella {

/// The one mesh type that crosses module boundaries: vertex positions (#V × 3, model units) and
/// triangles (#F × 3, 0-based vertex indices, counter-clockwise seen from the outside).
struct Mesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

/// Corners of face f as rows (3 × 3).
inline Eigen::Matrix3d face_corners(const Mesh& mesh, int f) {
  Eigen::Matrix3d corners;
  for (int k = 0; k < 3; ++k) corners.row(k) = mesh.V.row(mesh.F(f, k));
  return corners;
}

/// Length of the diagonal of the axis-aligned bounding box; 0 for an empty mesh.
inline double bounding_box_diagonal(const Mesh& mesh) {
  if (mesh.V.rows() == 0) return 0.0;
  return (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
}

}  // namespace tessella
