#include "core/triangulate_polygon.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace tessella {
namespace {

using Point = Eigen::Vector2d;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Proper or touching intersection of segments pq and rs (shared end points excluded by the caller).
bool segments_meet(const Point& p, const Point& q, const Point& r, const Point& s, double eps) {
  const double d1 = cross(r, s, p), d2 = cross(r, s, q), d3 = cross(p, q, r), d4 = cross(p, q, s);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  const auto on = [eps](const Point& a, const Point& b, const Point& c, double d) {
    return std::abs(d) <= eps && c.x() >= std::min(a.x(), b.x()) - eps && c.x() <= std::max(a.x(), b.x()) + eps &&
           c.y() >= std::min(a.y(), b.y()) - eps && c.y() <= std::max(a.y(), b.y()) + eps;
  };
  return on(r, s, p, d1) || on(r, s, q, d2) || on(p, q, r, d3) || on(p, q, s, d4);
}

bool is_simple(const std::vector<Point>& p, double eps) {
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a corner
      if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n], eps)) return false;
    }
  return true;
}

double smallest_angle(const Point& a, const Point& b, const Point& c) {
  const auto angle = [](const Point& o, const Point& u, const Point& v) {
    const Point x = u - o, y = v - o;
    return std::atan2(std::abs(x.x() * y.y() - x.y() * y.x()), x.dot(y));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

bool inside_or_on(const Point& p, const Point& a, const Point& b, const Point& c, double eps) {
  return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}

// Why the corners alone cannot make a polygon (too few, too many, two at one point); "" if they can.
std::string corner_problem(const std::vector<Eigen::Vector3d>& corners) {
  const int n = static_cast<int>(corners.size());
  if (n < 3) return "has fewer than 3 corners";
  if (n > kMaxPolygonCorners)  // clipping is cubic in the corner count
    return "has " + std::to_string(n) + " corners, more than the " + std::to_string(kMaxPolygonCorners) +
           " --triangulate takes";
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (corners[i] == corners[j])
        return "has corners " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " at one point";
  return "";
}

// The best-fit plane: Newell's normal (twice the vector area, exact for a planar polygon, the
// best-fit plane's normal for a warped one; its direction carries the polygon's winding) through
// the centroid, and the largest centroid-to-corner distance that scales the tolerances.
struct BestFitPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  double scale = 0.0;
};

BestFitPlane best_fit_plane(const std::vector<Eigen::Vector3d>& corners) {
  const int n = static_cast<int>(corners.size());
  BestFitPlane plane;
  for (int i = 0; i < n; ++i) {
    plane.normal += corners[i].cross(corners[(i + 1) % n]);
    plane.centroid += corners[i] / n;
  }
  for (int i = 0; i < n; ++i) plane.scale = std::max(plane.scale, (corners[i] - plane.centroid).norm());
  return plane;
}

// No vector area: a line, or a polygon whose parts cancel (a symmetric bow tie). The plane of
// least squares tells the two apart.
std::string zero_area_problem(const std::vector<Eigen::Vector3d>& corners, const BestFitPlane& plane) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& c : corners) covariance += (c - plane.centroid) * (c - plane.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (!(solver.eigenvalues()(1) > 1e-24 * plane.scale * plane.scale))
    return "has zero area (its corners lie on a line)";
  return "crosses itself (its parts have opposite windings)";
}

// The corners in the plane's coordinates (u, v) with u × v = the unit normal, so that the
// polygon's own winding is counter-clockwise.
std::vector<Point> projected(const std::vector<Eigen::Vector3d>& corners, const BestFitPlane& plane) {
  const Eigen::Vector3d normal = plane.normal.normalized();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Point> p(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i)
    p[i] = {(corners[i] - plane.centroid).dot(u), (corners[i] - plane.centroid).dot(v)};
  return p;
}

// The ear at ring position k with the largest smallest angle, or -1 when there is none.
int best_ear(const std::vector<Point>& p, const std::vector<int>& ring, double eps) {
  const int m = static_cast<int>(ring.size());
  int best = -1;
  double best_angle = -1.0;
  // From corner 1 on, so that a square (all ears alike) is cut as a fan from corner 0 would be.
  for (int j = 0; j < m; ++j) {
    const int k = (j + 1) % m;
    const int a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
    if (cross(p[a], p[b], p[c]) <= eps) continue;  // reflex or straight: not an ear
    bool is_ear = true;
    for (const int w : ring)
      if (w != a && w != b && w != c && inside_or_on(p[w], p[a], p[b], p[c], eps)) {
        is_ear = false;
        break;
      }
    if (!is_ear) continue;
    const double angle = smallest_angle(p[a], p[b], p[c]);
    if (angle > best_angle) best_angle = angle, best = k;
  }
  return best;
}

// Ear clipping of the simple polygon p (counter-clockwise); no triangles when it gets stuck.
std::vector<std::array<int, 3>> clipped_ears(const std::vector<Point>& p, double eps) {
  const int n = static_cast<int>(p.size());
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    const int best = best_ear(p, ring, eps);
    if (best < 0) return {};
    triangles.push_back({ring[(best + m - 1) % m], ring[best], ring[(best + 1) % m]});
    ring.erase(ring.begin() + best);
  }
  if (cross(p[ring[0]], p[ring[1]], p[ring[2]]) <= eps) return {};
  triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace

PolygonTriangulation triangulate_polygon(const std::vector<Eigen::Vector3d>& corners) {
  PolygonTriangulation result;
  result.problem = corner_problem(corners);
  if (!result.problem.empty()) return result;
  const BestFitPlane plane = best_fit_plane(corners);
  const double eps = 1e-12 * plane.scale * plane.scale;
  if (!(plane.normal.norm() > eps)) {
    result.problem = zero_area_problem(corners, plane);
    return result;
  }
  const std::vector<Point> p = projected(corners, plane);
  if (!is_simple(p, eps)) {
    result.problem = "crosses itself seen along its best-fit plane's normal";
    return result;
  }
  result.triangles = clipped_ears(p, eps);
  if (result.triangles.empty()) result.problem = "has no valid triangulation (corners in a line)";
  return result;
}

}  // namespace tessella
