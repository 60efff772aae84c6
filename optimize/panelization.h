#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "optimize/canonical_triangle.h"

namespace tessella {

/// A surface covered by panels drawn from a few congruence classes: what `cluster` and
/// `rationalize` produce and the run folder (docs/architecture.md §4) stores.
/// Panel f stands for face f of `surface`; its corner k stands for vertex F(f,k) and is the class
/// canonical moved rigidly: corner k = R · canonical_corner(correspondence(f,k)) + T.
struct Panelization {
  Mesh surface;                          ///< same vertices and faces, in the same order, as the input
  std::vector<CanonicalTriangle> types;  ///< one canonical per class
  std::vector<int> type_of_face;         ///< #F, index into types
  Eigen::MatrixXd panel_corners;         ///< #F × 9, placed corner k of panel f in columns 3k..3k+2
  std::vector<char> is_back;             ///< #F, 1 when the panel is turned over (front face inward)
};

/// Corners of panel f as rows.
inline Eigen::Matrix3d panel_corner_rows(const Panelization& p, int f) {
  Eigen::Matrix3d rows;
  for (int k = 0; k < 3; ++k) rows.row(k) = p.panel_corners.block<1, 3>(f, 3 * k);
  return rows;
}

}  // namespace tessella
