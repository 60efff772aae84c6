#include "optimize/internal/fair_terms.h"

#include <cmath>
#include <Eigen/Geometry>

namespace tessella::internal {

bool fair_edge_residuals(const FairTerms& terms, int k, const std::array<Eigen::Vector3d, 4>& x,
                         double* residuals, SkewEdgeJacobian* jacobian) {
  const Eigen::Vector3d &u = x[0], &v = x[1], &p = x[2], &q = x[3];
  if (terms.mapping == SkewMapping::parallelogram) {
    parallelogram_edge_residuals(u, v, p, q, terms.parallelogram_length, residuals);
    for (int i = parallelogram_residual_count; i < skew_edge_residual_count; ++i) residuals[i] = 0.0;
    if (jacobian) {
      jacobian->setZero();
      for (int block = 0; block < 4; ++block)
        jacobian->block<3, 3>(0, 3 * block).diagonal().setConstant(
            (block < 2 ? -1.0 : 1.0) / terms.parallelogram_length);
    }
    return true;
  }
  const FairEdgeTerm& term = terms.edges[k];
  if ((v - u).cross(p - u).dot(term.normal_p) <= 0.0 ||
      (v - u).cross(q - u).dot(term.normal_q) <= 0.0)
    return false;
  return skew_edge_residuals(terms.uses_rotation[k] != 0, u, v, p, q, residuals, jacobian);
}

bool fair_face_residual(const FairTerms& terms, int k, const std::array<Eigen::Vector3d, 3>& x,
                        double& residual, Eigen::Matrix<double, 1, 9>* gradient) {
  return face_turn_residual(x[0], x[1], x[2], terms.faces[k].normal, residual, gradient,
                            terms.face_turn_weight);
}

void fair_anchor_residuals(const FairTerms& terms, int v, const Eigen::Vector3d& x,
                           double* residuals, FairAnchorJacobian* jacobian) {
  const FairAnchor& anchor = terms.anchors[v];
  Eigen::Map<Eigen::Matrix<double, fair_anchor_residual_count, 1>> r(residuals);
  r.setZero();
  if (jacobian) jacobian->setZero();
  const Eigen::Vector3d offset = anchor.offset_projector * (x - anchor.foot);
  if (terms.alpha > 0.0) {
    const double sqrt_alpha = std::sqrt(terms.alpha);
    r.segment<3>(0) = sqrt_alpha * offset;
    if (jacobian) jacobian->block<3, 3>(0, 0) = sqrt_alpha * anchor.offset_projector;
  }
  const double distance = offset.norm();
  if (terms.band_weight > 0.0 && distance > terms.band_hold) {
    // d|P(x − p)|/dx = (P(x − p))ᵀ / |P(x − p)| for a symmetric idempotent P.
    const double sqrt_weight = std::sqrt(terms.band_weight);
    r(3) = sqrt_weight * (distance - terms.band_hold);
    if (jacobian) jacobian->row(3) = sqrt_weight * offset.transpose() / distance;
  }
  if (anchor.has_boundary_term && terms.beta > 0.0) {
    const Eigen::Vector3d& d = anchor.boundary_direction;
    const Eigen::Matrix3d projection =
        std::sqrt(terms.beta) * (Eigen::Matrix3d::Identity() - d * d.transpose());
    r.segment<3>(4) = projection * (x - anchor.boundary_origin);
    if (jacobian) jacobian->block<3, 3>(4, 0) = projection;
  }
}

std::vector<std::vector<int>> fair_stencils(const FairTerms& terms) {
  std::vector<std::vector<int>> stencils;
  for (const FairEdgeTerm& term : terms.edges)
    stencils.push_back({term.vertex.begin(), term.vertex.end()});
  for (const FairFaceTerm& term : terms.faces)
    stencils.push_back({term.vertex.begin(), term.vertex.end()});
  return stencils;
}

FairAssembly::FairAssembly(const FairTerms& terms, int vertex_count)
    : terms_(terms), hessian_(vertex_count, fair_stencils(terms)) {
  for (const FairEdgeTerm& term : terms.edges) {
    std::array<int, 16>& blocks = edge_blocks_.emplace_back();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) blocks[4 * i + j] = hessian_.find(term.vertex[i], term.vertex[j]);
  }
  for (const FairFaceTerm& term : terms.faces) {
    std::array<int, 9>& blocks = face_blocks_.emplace_back();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) blocks[3 * i + j] = hessian_.find(term.vertex[i], term.vertex[j]);
  }
  for (int v : terms.anchored) anchor_blocks_.push_back(hessian_.find(v, v));
}

bool FairAssembly::evaluate(const VertexMatrix& X, double& cost, BlockHessian* H,
                            VertexMatrix* gradient) const {
  double sum = 0.0;  // Σ r²
  for (int k = 0; k < static_cast<int>(terms_.edges.size()); ++k) {
    const std::array<int, 4>& vertex = terms_.edges[k].vertex;
    const std::array<Eigen::Vector3d, 4> x = {X.row(vertex[0]).transpose(), X.row(vertex[1]).transpose(),
                                              X.row(vertex[2]).transpose(), X.row(vertex[3]).transpose()};
    Eigen::Matrix<double, skew_edge_residual_count, 1> r;
    SkewEdgeJacobian J;
    if (!fair_edge_residuals(terms_, k, x, r.data(), H ? &J : nullptr)) return false;
    sum += r.squaredNorm();
    if (!H) continue;
    const Eigen::Matrix<double, 12, 1> g = J.transpose() * r;
    const Eigen::Matrix<double, 12, 12> JtJ = J.transpose().lazyProduct(J);
    for (int i = 0; i < 4; ++i) {
      gradient->row(vertex[i]) += g.segment<3>(3 * i).transpose();
      for (int j = 0; j < 4; ++j) H->block(edge_blocks_[k][4 * i + j]) += JtJ.block<3, 3>(3 * i, 3 * j);
    }
  }
  for (int k = 0; k < static_cast<int>(terms_.faces.size()); ++k) {
    const std::array<int, 3>& vertex = terms_.faces[k].vertex;
    const std::array<Eigen::Vector3d, 3> x = {X.row(vertex[0]).transpose(), X.row(vertex[1]).transpose(),
                                              X.row(vertex[2]).transpose()};
    double r = 0.0;
    Eigen::Matrix<double, 1, 9> row;
    if (!fair_face_residual(terms_, k, x, r, H ? &row : nullptr)) return false;
    sum += r * r;
    if (!H) continue;
    for (int i = 0; i < 3; ++i) {
      gradient->row(vertex[i]) += r * row.segment<3>(3 * i);
      for (int j = 0; j < 3; ++j)
        H->block(face_blocks_[k][3 * i + j]) += row.segment<3>(3 * i).transpose() * row.segment<3>(3 * j);
    }
  }
  for (int i = 0; i < static_cast<int>(terms_.anchored.size()); ++i) {
    const int v = terms_.anchored[i];
    Eigen::Matrix<double, fair_anchor_residual_count, 1> r;
    FairAnchorJacobian J;
    fair_anchor_residuals(terms_, v, X.row(v).transpose(), r.data(), H ? &J : nullptr);
    sum += r.squaredNorm();
    if (!H) continue;
    gradient->row(v) += (J.transpose() * r).transpose();
    H->block(anchor_blocks_[i]) += J.transpose() * J;
  }
  cost = 0.5 * sum;
  return std::isfinite(cost);
}

}  // namespace tessella::internal
