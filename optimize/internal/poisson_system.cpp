#include "optimize/internal/poisson_system.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace tessella::internal {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct PoissonSystem::Impl {
  Eigen::MatrixX3i F;
  int vertex_count = 0;
  Eigen::SparseMatrix<double> A;                  // 3V × 3V, full 3 × 3 blocks over vertex adjacency
  std::vector<std::vector<int>> neighbours;       // sorted, including the vertex itself
  std::vector<std::array<int, 9>> face_block_rank;  // rank of F(f,r) in neighbours[F(f,c)], index 3r + c
  std::vector<int> diagonal_rank;
  // The preconditioner: the isotropic part of A (trace / 3 of every 3 × 3 block), a V × V matrix
  // with the same layout as A's blocks. M ⊗ I₃ differs from A only by the small anisotropic α and β
  // terms, so conjugate gradients preconditioned by its Cholesky factor converge in a few steps,
  // at a 27th of the flops of factorising the coupled 3V × 3V matrix.
  Eigen::SparseMatrix<double> M;
  Eigen::VectorXd factored_values;  // M's values when last factorised: with uniform weights M only
                                    // changes with α and β, so most iterations reuse the factor
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  bool analysed = false;
  int last_cg_iterations = 0;

  // Pointer to the 3 values of block (row vertex = neighbours[w][rank], column vertex w), column c.
  double* block_column(int w, int rank, int c) {
    const int column = 3 * w + c;
    return A.valuePtr() + A.outerIndexPtr()[column] + 3 * rank;
  }

  void add_block(int w, int rank, const Eigen::Matrix3d& block) {
    for (int c = 0; c < 3; ++c) {
      double* values = block_column(w, rank, c);
      values[0] += block(0, c);
      values[1] += block(1, c);
      values[2] += block(2, c);
    }
  }
  void add_scaled_identity(int w, int rank, double s) {
    for (int c = 0; c < 3; ++c) block_column(w, rank, c)[c] += s;
  }
  // M accumulates the isotropic part of every term directly from the weights (not from A's
  // traces, whose |n|² ≠ 1 by rounding would change it every iteration and defeat the reuse).
  void add_isotropic(int w, int rank, double s) { M.valuePtr()[M.outerIndexPtr()[w] + rank] += s; }
};

PoissonSystem::PoissonSystem(const Eigen::MatrixX3i& F, int vertex_count) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.F = F;
  m.vertex_count = vertex_count;
  m.neighbours.assign(vertex_count, {});
  for (int v = 0; v < vertex_count; ++v) m.neighbours[v].push_back(v);
  for (int f = 0; f < F.rows(); ++f)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.neighbours[F(f, c)].push_back(F(f, r));
  for (auto& list : m.neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto rank_of = [&](int w, int v) {
    const auto& list = m.neighbours[w];
    return static_cast<int>(std::lower_bound(list.begin(), list.end(), v) - list.begin());
  };
  m.face_block_rank.resize(F.rows());
  for (int f = 0; f < F.rows(); ++f)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.face_block_rank[f][3 * r + c] = rank_of(F(f, c), F(f, r));
  m.diagonal_rank.resize(vertex_count);
  for (int v = 0; v < vertex_count; ++v) m.diagonal_rank[v] = rank_of(v, v);

  // Column 3w+c holds rows 3v..3v+2 for every neighbour v of w, in order: the block layout above.
  std::vector<Eigen::Triplet<double>> pattern;
  size_t entries = 0;
  for (const auto& list : m.neighbours) entries += 9 * list.size();
  pattern.reserve(entries);
  for (int w = 0; w < vertex_count; ++w)
    for (int v : m.neighbours[w])
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) pattern.emplace_back(3 * v + r, 3 * w + c, 1.0);
  m.A.resize(3 * vertex_count, 3 * vertex_count);
  m.A.setFromTriplets(pattern.begin(), pattern.end());
  m.A.makeCompressed();

  std::vector<Eigen::Triplet<double>> scalar_pattern;
  for (int w = 0; w < vertex_count; ++w)
    for (int v : m.neighbours[w]) scalar_pattern.emplace_back(v, w, 1.0);
  m.M.resize(vertex_count, vertex_count);
  m.M.setFromTriplets(scalar_pattern.begin(), scalar_pattern.end());
  m.M.makeCompressed();
}

PoissonSystem::~PoissonSystem() = default;

Eigen::MatrixX3d PoissonSystem::solve(const Terms& t) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  std::fill(m.A.valuePtr(), m.A.valuePtr() + m.A.nonZeros(), 0.0);
  std::fill(m.M.valuePtr(), m.M.valuePtr() + m.M.nonZeros(), 0.0);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * m.vertex_count);
  const Eigen::MatrixXd& targets = *t.targets;

  for (int f = 0; f < m.F.rows(); ++f) {
    const auto& rank = m.face_block_rank[f];
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      const int a = m.F(f, k), bb = m.F(f, k1);
      const double w = (*t.edge_weights)(f, k);
      const Eigen::Vector3d target = targets.block<1, 3>(f, 3 * k).transpose() - targets.block<1, 3>(f, 3 * k1).transpose();
      m.add_scaled_identity(a, rank[3 * k + k], w);
      m.add_scaled_identity(bb, rank[3 * k1 + k1], w);
      m.add_scaled_identity(bb, rank[3 * k + k1], -w);   // block (row a, column b)
      m.add_scaled_identity(a, rank[3 * k1 + k], -w);    // block (row b, column a)
      m.add_isotropic(a, rank[3 * k + k], w);
      m.add_isotropic(bb, rank[3 * k1 + k1], w);
      m.add_isotropic(bb, rank[3 * k + k1], -w);
      m.add_isotropic(a, rank[3 * k1 + k], -w);
      b.segment<3>(3 * a) += w * target;
      b.segment<3>(3 * bb) -= w * target;
    }
    if (t.alpha > 0) {
      const Eigen::Vector3d n = t.face_normals->row(f).transpose();
      const Eigen::Matrix3d block = (t.alpha / 9.0) * n * n.transpose();
      const Eigen::Vector3d rhs = (t.alpha / 3.0) * n.dot(t.face_feet->row(f).transpose()) * n;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          m.add_block(m.F(f, c), rank[3 * r + c], block);
          m.add_isotropic(m.F(f, c), rank[3 * r + c], t.alpha / 27.0);  // tr(α/9 n nᵀ) / 3
        }
        b.segment<3>(3 * m.F(f, r)) += rhs;
      }
    }
  }
  if (t.beta > 0 && t.boundary_vertices) {
    for (size_t i = 0; i < t.boundary_vertices->size(); ++i) {
      const int v = (*t.boundary_vertices)[i];
      const Eigen::Vector3d d = t.boundary_directions->row(i).transpose();
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
      m.add_block(v, m.diagonal_rank[v], t.beta * P);
      m.add_isotropic(v, m.diagonal_rank[v], t.beta * 2.0 / 3.0);  // tr(β (I − d dᵀ)) / 3
      b.segment<3>(3 * v) += t.beta * P * t.boundary_points->row(i).transpose();
    }
  }
  for (int v = 0; v < m.vertex_count; ++v) {
    m.add_scaled_identity(v, m.diagonal_rank[v], t.mu);
    m.add_isotropic(v, m.diagonal_rank[v], t.mu);
    b.segment<3>(3 * v) += t.mu * t.anchor->row(v).transpose();
  }
  assembly_seconds_ = seconds_since(start);

  const auto factor_start = std::chrono::steady_clock::now();
  if (!m.analysed) {
    m.cholesky.analyzePattern(m.M);
    m.analysed = true;
  }
  const Eigen::Map<const Eigen::VectorXd> values(m.M.valuePtr(), m.M.nonZeros());
  if (m.factored_values.size() != values.size() || m.factored_values != values) {
    m.cholesky.factorize(m.M);
    if (m.cholesky.info() != Eigen::Success) throw std::runtime_error("the global solve's Cholesky factorisation failed");
    m.factored_values = values;
  }
  factor_seconds_ = seconds_since(factor_start);

  const auto solve_start = std::chrono::steady_clock::now();
  auto precondition = [&](const Eigen::VectorXd& r) {
    const Eigen::MatrixXd R = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(r.data(), m.vertex_count, 3);
    const Eigen::MatrixXd Z = m.cholesky.solve(R);
    Eigen::VectorXd z(3 * m.vertex_count);
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(z.data(), m.vertex_count, 3) = Z;
    return z;
  };
  // Preconditioned conjugate gradients from the current positions.
  Eigen::VectorXd x(3 * m.vertex_count);
  for (int v = 0; v < m.vertex_count; ++v) x.segment<3>(3 * v) = t.anchor->row(v).transpose();
  Eigen::VectorXd r = b - m.A * x;
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  const double b_norm = std::max(b.norm(), 1e-300);
  m.last_cg_iterations = 0;
  for (int k = 0; k < 500 && r.norm() > 1e-8 * b_norm; ++k) {
    const Eigen::VectorXd Ap = m.A * p;
    const double step = rz / p.dot(Ap);
    x += step * p;
    r -= step * Ap;
    z = precondition(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
    m.last_cg_iterations = k + 1;
  }
  solve_seconds_ = seconds_since(solve_start);
  Eigen::MatrixX3d V(m.vertex_count, 3);
  for (int v = 0; v < m.vertex_count; ++v) V.row(v) = x.segment<3>(3 * v).transpose();
  return V;
}

}  // namespace tessella::internal
