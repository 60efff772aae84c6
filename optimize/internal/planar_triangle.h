#pragma once
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "optimize/canonical_triangle.h"
#include "optimize/triangle_distance.h"

namespace tessella::internal {

/// A triangle expressed in its own plane: centroid, an orthonormal frame (columns u, w, n with
/// n the right-hand normal) and the centred 2D corners. The hot loops of clustering compare
/// canonicals against these, so each costs a few dozen flops per correspondence.
struct PlanarTriangle {
  Eigen::Vector3d centroid;
  Eigen::Matrix3d frame;                 ///< columns u, w, n
  std::array<Eigen::Vector2d, 3> q;      ///< centred 2D corners
};

inline PlanarTriangle make_planar(const Eigen::Matrix3d& corners) {
  PlanarTriangle t;
  t.centroid = corners.colwise().mean().transpose();
  const Eigen::Vector3d e1 = (corners.row(1) - corners.row(0)).transpose();
  const Eigen::Vector3d e2 = (corners.row(2) - corners.row(0)).transpose();
  const Eigen::Vector3d n = e1.cross(e2).normalized();
  const Eigen::Vector3d u = e1.normalized();
  const Eigen::Vector3d w = n.cross(u);
  t.frame.col(0) = u;
  t.frame.col(1) = w;
  t.frame.col(2) = n;
  for (int l = 0; l < 3; ++l) {
    const Eigen::Vector3d d = corners.row(l).transpose() - t.centroid;
    t.q[l] = Eigen::Vector2d(d.dot(u), d.dot(w));
  }
  return t;
}

/// A canonical triangle centred at its centroid, in 2D, front side up (+z of the drawing frame).
struct PlanarCanonical {
  std::array<Eigen::Vector2d, 3> c;
  Eigen::Vector2d centroid;
};

inline PlanarCanonical make_planar(const CanonicalTriangle& shape) {
  PlanarCanonical p;
  p.centroid = Eigen::Vector2d((shape.x1 + shape.x2) / 3.0, shape.y2 / 3.0);
  const Eigen::Vector2d corners[3] = {{0, 0}, {shape.x1, 0}, {shape.x2, shape.y2}};
  for (int l = 0; l < 3; ++l) {
    p.c[l] = corners[l] - p.centroid;
  }
  return p;
}

/// Correspondence σ (p corner σ[l] → q corner l) and side. Cyclic ones first, so that a tie keeps
/// the front face outward.
inline constexpr std::array<std::array<int, 3>, 6> kCorrespondences{
    {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};

/// The best 2D match of a centred point triple p onto q: which correspondence, flip and angle.
struct PlanarMatch {
  double squared_distance = 0.0;
  int correspondence = 0;   ///< index into kCorrespondences
  bool flipped = false;     ///< p mirrored (y → −y) in 2D, i.e. turned over in 3D
  double cos_theta = 1.0, sin_theta = 0.0;
};

/// Least Σ_l |Rθ p_σ(l) − q_l|² over θ for each allowed (σ, flip); ties keep the earlier candidate.
/// With allow_mirror all 6 correspondences on both sides (= the 3D optimum over proper rotations);
/// without it the 3 cyclic correspondences, unflipped.
inline PlanarMatch match_planar(const std::array<Eigen::Vector2d, 3>& p, const std::array<Eigen::Vector2d, 3>& q,
                                bool allow_mirror) {
  PlanarMatch best;
  double best_score = -1.0;  // sqrt(A² + B²): larger is closer
  double best_a = 1.0, best_b = 0.0;
  const int correspondences = allow_mirror ? 6 : 3;
  for (int flip = 0; flip < (allow_mirror ? 2 : 1); ++flip) {
    const double s = flip ? -1.0 : 1.0;
    for (int k = 0; k < correspondences; ++k) {
      const auto& sigma = kCorrespondences[k];
      double a = 0.0, b = 0.0;
      for (int l = 0; l < 3; ++l) {
        const double px = p[sigma[l]].x(), py = s * p[sigma[l]].y();
        a += px * q[l].x() + py * q[l].y();
        b += px * q[l].y() - py * q[l].x();
      }
      const double score = std::sqrt(a * a + b * b);
      if (score > best_score) {
        best_score = score;
        best.correspondence = k;
        best.flipped = flip != 0;
        best_a = a;
        best_b = b;
      }
    }
  }
  if (best_score > 0.0) {
    best.cos_theta = best_a / best_score;
    best.sin_theta = best_b / best_score;
  }
  // |p|² + |q|² − 2·score cancels badly near zero; the winner's residual summed directly does not.
  const auto& sigma = kCorrespondences[best.correspondence];
  const double s = best.flipped ? -1.0 : 1.0;
  best.squared_distance = 0.0;
  for (int l = 0; l < 3; ++l) {
    const double px = p[sigma[l]].x(), py = s * p[sigma[l]].y();
    const double rx = best.cos_theta * px - best.sin_theta * py - q[l].x();
    const double ry = best.sin_theta * px + best.cos_theta * py - q[l].y();
    best.squared_distance += rx * rx + ry * ry;
  }
  return best;
}

/// The 3D motion of a planar match of canonical `shape` onto triangle `target`.
inline TriangleFit fit_from_match(const PlanarMatch& match, const PlanarCanonical& shape,
                                  const PlanarTriangle& target) {
  TriangleFit fit;
  fit.squared_distance = match.squared_distance;
  fit.correspondence = kCorrespondences[match.correspondence];
  fit.is_turned_over = match.flipped;
  Eigen::Matrix3d in_plane = Eigen::Matrix3d::Identity();
  in_plane(0, 0) = match.cos_theta;
  in_plane(0, 1) = -match.sin_theta;
  in_plane(1, 0) = match.sin_theta;
  in_plane(1, 1) = match.cos_theta;
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  if (match.flipped) {
    flip(1, 1) = -1.0;
    flip(2, 2) = -1.0;
  }
  fit.rotation = target.frame * in_plane * flip;
  const Eigen::Vector3d canonical_centroid(shape.centroid.x(), shape.centroid.y(), 0.0);
  fit.translation = target.centroid - fit.rotation * canonical_centroid;
  return fit;
}

}  // namespace tessella::internal
