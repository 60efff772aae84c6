#pragma once
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace tessella::internal {

/// Plane geometry of the cutting plan, in sheet millimetres.
using Vec2 = Eigen::Vector2d;
using Tri = std::array<Vec2, 3>;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

inline double triangle_area(const Tri& t) { return 0.5 * cross(t[1] - t[0], t[2] - t[0]); }

inline Eigen::Matrix2d rotation(double angle_rad) {
  Eigen::Matrix2d r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return r;
}

/// A rotation without reflection followed by a translation: p ↦ R(angle) p + t.
struct Rigid {
  double angle_rad = 0.0;
  Vec2 t = Vec2::Zero();
  Vec2 operator()(const Vec2& p) const { return rotation(angle_rad) * p + t; }
};

/// a ∘ b: first b, then a.
inline Rigid compose(const Rigid& a, const Rigid& b) { return {a.angle_rad + b.angle_rad, a(b.t)}; }

inline Tri moved(const Tri& tri, const Rigid& motion) { return {motion(tri[0]), motion(tri[1]), motion(tri[2])}; }

/// The largest s at which B + base + s·u still comes closer than `gap` to A (touches A when
/// gap = 0), or −∞ when it never does: sliding B along u from s = +∞, the last contact. Exact
/// (no search): the far end of the line's intersection with the Minkowski difference A − B grown
/// by `gap`. u is a unit vector.
double last_contact(const Tri& A, const Tri& B, const Vec2& base, const Vec2& u, double gap);

/// The segment's parameter interval [lo, hi] ⊂ [0, 1] that lies inside the open triangle `tri`
/// shrunk by `tolerance`; lo > hi when the segment stays out of it.
std::array<double, 2> segment_inside_triangle(const Vec2& a, const Vec2& b, const Tri& tri, double tolerance);

/// Distance from p to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace tessella::internal
