#pragma once
#include <Eigen/Core>

namespace tessella {

/// The shape of one congruence class (docs/design.md §3.1): three degrees of freedom, corners
/// c0 = (0,0,0), c1 = (x1,0,0), c2 = (x2,y2,0) with x1 > 0 and y2 > 0, so the triangle is
/// counter-clockwise seen from +z, its front face. Model units. This is also the type's drawing
/// frame (docs/design.md §8.3, issue 9).
struct CanonicalTriangle {
  double x1 = 1.0;
  double x2 = 0.5;
  double y2 = 0.8660254037844386;
};

/// Corners c0, c1, c2 as rows.
inline Eigen::Matrix3d canonical_corners(const CanonicalTriangle& c) {
  Eigen::Matrix3d corners;
  corners << 0.0, 0.0, 0.0, c.x1, 0.0, 0.0, c.x2, c.y2, 0.0;
  return corners;
}

inline double canonical_area(const CanonicalTriangle& c) { return 0.5 * c.x1 * c.y2; }

/// The canonical form of a triangle given by its corner rows, keeping corner order: corner 0 at
/// the origin, corner 1 on +x, corner 2 in the upper half-plane. Precondition: non-degenerate.
inline CanonicalTriangle canonicalize(const Eigen::Matrix3d& corners) {
  const Eigen::Vector3d e1 = (corners.row(1) - corners.row(0)).transpose();
  const Eigen::Vector3d e2 = (corners.row(2) - corners.row(0)).transpose();
  const double x1 = e1.norm();
  const Eigen::Vector3d u = e1 / x1;
  const double x2 = e2.dot(u);
  const double y2 = (e2 - x2 * u).norm();
  return {x1, x2, y2};
}

}  // namespace tessella
