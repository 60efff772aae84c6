#include "fabricate/internal/plane_geometry.h"

#include <algorithm>
#include <limits>

namespace tessella::internal {

// A + (−B) is the convex hull of the 9 corner differences; B + t stays ≥ gap from A iff t keeps
// ≥ gap from that hull. The hull grown by `gap` is the union of the discs around its corners and
// the bands along its edges, and every segment between two difference points lies inside the
// hull, so the far end of the line's intersection with all 9 discs and all 36 segments (moved by
// ±gap along their normals) is the far end of the line's intersection with the grown hull.
double last_contact(const Tri& A, const Tri& B, const Vec2& base, const Vec2& u, double gap) {
  std::array<Vec2, 9> d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[3 * i + j] = A[i] - B[j] - base;
  const Vec2 n(-u.y(), u.x());
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec2& p : d) {
    const double off = n.dot(p);
    if (std::abs(off) <= gap) best = std::max(best, u.dot(p) + std::sqrt(gap * gap - off * off));
  }
  for (int i = 0; i < 9; ++i)
    for (int j = i + 1; j < 9; ++j) {
      const Vec2 e = d[j] - d[i];
      const double length = e.norm();
      if (length <= 0.0) continue;
      const Vec2 normal = Vec2(-e.y(), e.x()) / length;
      // The segment itself lies inside the grown bands when gap > 0: only its offsets count.
      for (const double side : gap > 0.0 ? std::array{-1.0, 1.0} : std::array{0.0, 0.0}) {
        const Vec2 p = d[i] + side * gap * normal;
        const double det = cross(u, -e);  // line s·u meets p + λ·e: s·u − λ·e = p
        if (std::abs(det) < 1e-14 * length) continue;
        const double s = cross(p, -e) / det;
        const double lambda = cross(u, p) / det;
        if (lambda >= -1e-12 && lambda <= 1.0 + 1e-12) best = std::max(best, s);
      }
    }
  return best;
}

std::array<double, 2> segment_inside_triangle(const Vec2& a, const Vec2& b, const Tri& tri, double tolerance) {
  // Clip a + s (b − a) against the three inner half-planes of the (counter-clockwise) triangle.
  double lo = 0.0, hi = 1.0;
  const double orientation = triangle_area(tri) >= 0 ? 1.0 : -1.0;
  for (int k = 0; k < 3; ++k) {
    const Vec2 p = tri[k], q = tri[(k + 1) % 3];
    const Vec2 edge = q - p;
    const double length = edge.norm();
    if (length <= 0) return {1.0, 0.0};
    // Signed distance inside the edge, less the tolerance: f(s) = f0 + s · df.
    const double f0 = orientation * cross(edge, a - p) / length - tolerance;
    const double df = orientation * cross(edge, b - a) / length;
    if (std::abs(df) < 1e-15) {
      if (f0 <= 0) return {1.0, 0.0};
      continue;
    }
    const double s = -f0 / df;
    if (df > 0) lo = std::max(lo, s);
    else hi = std::min(hi, s);
  }
  return {lo, hi};
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double length2 = e.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(e) / length2, 0.0, 1.0) : 0.0;
  return (a + s * e - p).norm();
}

}  // namespace tessella::internal
