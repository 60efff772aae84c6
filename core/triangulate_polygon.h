#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tessella {

/// Larger polygons are refused: ear clipping takes time cubic in the corner count.
constexpr int kMaxPolygonCorners = 1000;

struct PolygonTriangulation {
  std::vector<std::array<int, 3>> triangles;  ///< corner indices (0 … n-1), same winding as the polygon
  std::string problem;                        ///< empty on success; else why it cannot be triangulated
};

/// Triangulates a simple polygon, planar or not, by ear clipping in its best-fit plane: the plane
/// of Newell's normal through the centroid. Of the ears available at each step the one with the
/// largest smallest angle is cut (ties: the first from corner 1 on, so that a convex polygon of
/// equal ears is cut as the fan from corner 0), so a non-planar quad is split along its better
/// diagonal and the result is deterministic. Every triangle has positive area in that
/// plane with the polygon's own winding, so none is flipped and none overlaps another. Fails
/// (non-empty `problem`) for fewer than 3 corners, a repeated corner, a polygon of (nearly) zero
/// area, or one whose projection crosses itself (a bow tie, or a surface too warped to have a
/// plane) or more than kMaxPolygonCorners corners. n corners give n − 2 triangles.
PolygonTriangulation triangulate_polygon(const std::vector<Eigen::Vector3d>& corners);

}  // namespace tessella
