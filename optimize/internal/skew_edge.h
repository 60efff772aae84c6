#pragma once
// The residuals of one interior edge for the skew energy (seed eq. 4.7/4.8, docs/design.md §3.7) and
// their analytic Jacobian, shared by skew_energy() and the Levenberg–Marquardt cost of fair_skew().
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "optimize/skew_energy.h"

namespace tessella::internal {

/// Residuals per edge: 3 per direction for the skew mappings, 3 for the parallelogram rule.
constexpr int skew_edge_residual_count = 6;
constexpr int parallelogram_residual_count = 3;

/// d residual / d corners, columns [u v p q] × (x y z).
using SkewEdgeJacobian = Eigen::Matrix<double, skew_edge_residual_count, 12, Eigen::RowMajor>;

/// Unsigned area of triangle (a,b,c) and its gradient with respect to a, b, c (∂Δ/∂a = ½ n̂ × (c −
/// b), cyclically). Returns false for a triangle whose area is not positive.
inline bool triangle_area_gradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c, double& area,
                                   Eigen::Matrix<double, 1, 9>* gradient) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double twice_area = normal.norm();
  area = 0.5 * twice_area;
  if (!(twice_area > 0.0) || !std::isfinite(twice_area)) return false;
  if (gradient) {
    const Eigen::Vector3d unit = normal / twice_area;
    gradient->segment<3>(0) = 0.5 * unit.cross(c - b).transpose();
    gradient->segment<3>(3) = 0.5 * unit.cross(a - c).transpose();
    gradient->segment<3>(6) = 0.5 * unit.cross(b - a).transpose();
  }
  return true;
}

/// One direction of eq. 4.7 from the 4 entries of I − R(A)ᵀA, with the 2×2 affine map
/// A = [[1, −s], [0, t]] of the canonical frame and R(A) its closest rotation: R(A)ᵀA is the
/// symmetric stretch, so its two off-diagonal entries are equal and are kept as one entry × √2
/// (the same squared norm and Gauss–Newton matrix, a quarter fewer Jacobian rows). r = (1 − S₀₀,
/// −√2 S₀₁, 1 − S₁₁) and |r|² = 3 + s² + t² − 2√(s² + (1+t)²). n = √(s² + (1+t)²) ≥ 1 + t > 1, so r
/// is smooth wherever t > 0 (no square root of the error itself). Derivatives are by s and t.
inline void skew_direction_residual(double s, double t, double* r, double* dr_ds, double* dr_dt) {
  constexpr double sqrt2 = 1.4142135623730950488;
  const double one_t = 1.0 + t;
  const double n2 = s * s + one_t * one_t;
  const double n = std::sqrt(n2);
  const double g = s * s + t * one_t;
  r[0] = 1.0 - one_t / n;
  r[1] = sqrt2 * s / n;
  r[2] = 1.0 - g / n;
  if (dr_ds) {
    const double n3 = n2 * n;
    dr_ds[0] = one_t * s / n3;
    dr_dt[0] = -s * s / n3;
    dr_ds[1] = sqrt2 * one_t * one_t / n3;
    dr_dt[1] = -sqrt2 * s * one_t / n3;
    dr_ds[2] = s * (g - 2.0 * n2) / n3;
    dr_dt[2] = (g * one_t - (1.0 + 2.0 * t) * n2) / n3;
  }
}

/// The 6 residuals of edge (u,v) between faces P = (u,v,p) and Q = (v,u,q): Err(P,Q) then Err(Q,P),
/// squared sum = the edge's skew error. Reflection maps u→u, v→v, p→q; rotation maps u→v, v→u, p→q.
/// In dimension-free form s = d / (2Δ_P) with d = (p − q)·(v − u) (reflection) or
/// d = (p + q − u − v)·(v − u) (rotation), t = Δ_Q/Δ_P, and the roles of P and Q swapped for the
/// reverse direction. Returns false (residuals undefined) when either triangle is degenerate.
inline bool skew_edge_residuals(bool use_rotation, const Eigen::Vector3d& u,
                                const Eigen::Vector3d& v, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& q, double* residuals,
                                SkewEdgeJacobian* jacobian) {
  const Eigen::Vector3d e = v - u;
  const Eigen::Vector3d w = use_rotation ? Eigen::Vector3d(p + q - u - v) : Eigen::Vector3d(p - q);
  const double d = w.dot(e);
  double area_p = 0.0, area_q = 0.0;
  Eigen::Matrix<double, 1, 9> grad_p, grad_q;
  if (!triangle_area_gradient(u, v, p, area_p, jacobian ? &grad_p : nullptr)) return false;
  if (!triangle_area_gradient(u, v, q, area_q, jacobian ? &grad_q : nullptr)) return false;

  const double s_pq = d / (2.0 * area_p), t_pq = area_q / area_p;
  const double s_qp = d / (2.0 * area_q), t_qp = area_p / area_q;
  double dr_ds[6], dr_dt[6];
  skew_direction_residual(s_pq, t_pq, residuals, jacobian ? dr_ds : nullptr, dr_dt);
  skew_direction_residual(s_qp, t_qp, residuals + 3, jacobian ? dr_ds + 3 : nullptr, dr_dt + 3);
  if (!jacobian) return true;

  // Gradients over the 12 coordinates [u v p q].
  Eigen::Matrix<double, 1, 12> grad_d, grad_ap = Eigen::Matrix<double, 1, 12>::Zero(),
                                       grad_aq = Eigen::Matrix<double, 1, 12>::Zero();
  if (use_rotation) {
    grad_d << (-e - w).transpose(), (w - e).transpose(), e.transpose(), e.transpose();
  } else {
    grad_d << -w.transpose(), w.transpose(), e.transpose(), -e.transpose();
  }
  grad_ap.segment<9>(0) = grad_p;
  grad_aq.segment<6>(0) = grad_q.segment<6>(0);
  grad_aq.segment<3>(9) = grad_q.segment<3>(6);

  const Eigen::Matrix<double, 1, 12> ds_pq =
      grad_d / (2.0 * area_p) - (d / (2.0 * area_p * area_p)) * grad_ap;
  const Eigen::Matrix<double, 1, 12> dt_pq =
      grad_aq / area_p - (area_q / (area_p * area_p)) * grad_ap;
  const Eigen::Matrix<double, 1, 12> ds_qp =
      grad_d / (2.0 * area_q) - (d / (2.0 * area_q * area_q)) * grad_aq;
  const Eigen::Matrix<double, 1, 12> dt_qp =
      grad_ap / area_q - (area_p / (area_q * area_q)) * grad_aq;
  for (int i = 0; i < 3; ++i) {
    jacobian->row(i) = dr_ds[i] * ds_pq + dr_dt[i] * dt_pq;
    jacobian->row(3 + i) = dr_ds[3 + i] * ds_qp + dr_dt[3 + i] * dt_qp;
  }
  return true;
}

/// The linear parallelogram rule of Touma and Gotsman: q predicted as u + v − p, residual
/// (p + q − u − v) / length, made dimension-free by a reference edge length. Its Jacobian is
/// ±I/length (−I for u and v, +I for p and q).
inline void parallelogram_edge_residuals(const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                         const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                         double length, double* residuals) {
  const Eigen::Vector3d r = (p + q - u - v) / length;
  residuals[0] = r.x();
  residuals[1] = r.y();
  residuals[2] = r.z();
}

/// Default weight γ of the face-turn barrier below.
constexpr double face_turn_weight = 0.1;

/// Barrier against a face turning over: γ (1/cos θ − 1), θ the angle between the normal of
/// triangle (a,b,c) and the unit input normal m. 0 with zero slope at θ = 0, 0.04 at 45°, → ∞ at
/// 90°. Gradient over [a b c]: with g = (m − cos θ n̂)/|n| and n = (b − a) × (c − a),
/// ∂cos θ/∂a = g × (c − b), ∂/∂b = g × (a − c), ∂/∂c = g × (b − a). Returns false when the face
/// is degenerate or turned by 90° or more.
inline bool face_turn_residual(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, const Eigen::Vector3d& m, double& residual,
                               Eigen::Matrix<double, 1, 9>* gradient,
                               double weight = face_turn_weight) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const double length = normal.norm();
  if (!(length > 0.0)) return false;
  const Eigen::Vector3d unit = normal / length;
  const double cosine = unit.dot(m);
  if (!(cosine > 0.0)) return false;
  residual = weight * (1.0 / cosine - 1.0);
  if (gradient) {
    const Eigen::Vector3d g = (m - cosine * unit) / length;
    const double factor = -weight / (cosine * cosine);
    gradient->segment<3>(0) = factor * g.cross(c - b).transpose();
    gradient->segment<3>(3) = factor * g.cross(a - c).transpose();
    gradient->segment<3>(6) = factor * g.cross(b - a).transpose();
  }
  return true;
}

/// Squared sum of the residuals of one interior edge under a fixed (non-min) mapping; +∞ for a
/// degenerate triangle.
inline double skew_edge_error(SkewMapping mapping, const Eigen::Vector3d& u,
                              const Eigen::Vector3d& v, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& q, double parallelogram_length) {
  if (mapping == SkewMapping::parallelogram) {
    double r[parallelogram_residual_count];
    parallelogram_edge_residuals(u, v, p, q, parallelogram_length, r);
    return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  }
  double r[skew_edge_residual_count];
  if (!skew_edge_residuals(mapping == SkewMapping::rotation, u, v, p, q, r, nullptr))
    return INFINITY;
  double sum = 0.0;
  for (double x : r) sum += x * x;
  return sum;
}

}  // namespace tessella::internal
