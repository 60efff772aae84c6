#include "optimize/internal/poisson_system.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <cholmod.h>
#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace tessella::internal {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Fixed-size chunks, so that every parallel loop below computes each output from the same inputs
// in the same order whatever the thread count (sums are per output, never across chunks).
constexpr int kGrain = 2048;

template <typename Body>
void for_each_index(int count, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, count, kGrain), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i < r.end(); ++i) body(i);
  });
}

// One CHOLMOD supernodal LLᵀ factor with its own cholmod_common and solve workspace, so that two
// factors can be solved with at the same time on two threads.
class Factor {
 public:
  Factor() {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.final_asis = 1;
  }
  ~Factor() {
    if (x_) cholmod_free_dense(&x_, &common_);
    if (y_) cholmod_free_dense(&y_, &common_);
    if (e_) cholmod_free_dense(&e_, &common_);
    if (factor_) cholmod_free_factor(&factor_, &common_);
    if (symbolic_) cholmod_free_factor(&symbolic_, &common_);
    cholmod_finish(&common_);
  }
  Factor(const Factor&) = delete;
  Factor& operator=(const Factor&) = delete;

  bool analysed() const { return symbolic_ != nullptr; }
  void analyse(cholmod_sparse* matrix) {
    symbolic_ = cholmod_analyze(matrix, &common_);
    if (!symbolic_) throw std::runtime_error("the global solve's Cholesky analysis failed");

  }
  // Takes a copy of another factor's symbolic analysis (the two matrices share their pattern).
  void copy_analysis(const Factor& other) {
    symbolic_ = cholmod_copy_factor(other.symbolic_, &common_);
    if (!symbolic_) throw std::runtime_error("the global solve's Cholesky analysis failed");
  }
  // Drops the numeric factor (keeps the analysis).
  void release() {
    if (factor_) cholmod_free_factor(&factor_, &common_);
  }
  // Supernodal numeric factorisation (BLAS-3, fast), then, for factors up to kSimplicialEntries
  // values, converted to the simplicial form for the solves: with 1 or 3 right-hand sides
  // CHOLMOD's unrolled simplicial kernels beat the supernodal ones, whose small dense blocks go
  // through BLAS calls (callgrind, 30k triangles: 38 % fewer instructions). The simplicial form
  // takes 12 bytes per entry against ~9, and the conversion briefly holds both: at 1M triangles
  // (2.6e7 entries) that would set the run's memory peak, so large factors stay supernodal.
  static constexpr size_t kSimplicialEntries = 10'000'000;
  void factorise(cholmod_sparse* matrix) {
    release();
    factor_ = cholmod_copy_factor(symbolic_, &common_);
    if (!factor_ || !cholmod_factorize(matrix, factor_, &common_) || common_.status != CHOLMOD_OK)
      throw std::runtime_error("the global solve's Cholesky factorisation failed");
    if (factor_->xsize <= kSimplicialEntries &&
        !cholmod_change_factor(CHOLMOD_REAL, true, false, true, true, factor_, &common_))
      throw std::runtime_error("the global solve's Cholesky factor conversion failed");
  }
  // Solves in place: `values` holds `columns` right-hand sides of length n, column-major.
  void solve(double* values, int n, int columns) {
    cholmod_dense b;
    b.nrow = n;
    b.ncol = columns;
    b.nzmax = static_cast<size_t>(n) * columns;
    b.d = n;
    b.x = values;
    b.z = nullptr;
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, factor_, &b, nullptr, &x_, nullptr, &y_, &e_, &common_))
      throw std::runtime_error("the global solve's triangular solve failed");
    std::copy_n(static_cast<const double*>(x_->x), b.nzmax, values);
  }

 private:
  cholmod_common common_;
  cholmod_factor* symbolic_ = nullptr;  // supernodal analysis, kept for refactorisations
  cholmod_factor* factor_ = nullptr;
  cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;  // reused workspace
};

}  // namespace

// The operator A is never assembled: A p = (L ⊗ I₃) p + α/9 Σ_f n_f (n_f · Σ_k p_{f_k}) at each
// corner of f + β (I − d dᵀ) p at boundary vertices + μ p, with L the scalar Laplacian of the edge
// weights (one V × V matrix instead of a 3V × 3V one with 9 times the entries).
//
// Two preconditioners from scalar V × V matrices (CHOLMOD), factored when α, β or the weights change:
// - isotropic: z = (M ⊗ I₃)⁻¹ r with M = L + α/27 (corner pairs) + 2β/3 + μ, the trace / 3 of
//   every 3 × 3 block of A. Exact for L; gives α/3 to every direction where A gives α to the
//   normal one and none to the tangential ones, so it needs more steps the finer the mesh, as the
//   Laplacian's low modes fall below α (21 steps at 100k triangles, ~40 at 1M).
// - split: the normal part of r (along the current vertex normals ν) and its tangential part get
//   their own matrices, M_n = L + α/9 (corner pairs) + β + μ and M_t = L + β/2 + μ:
//     z = Π (M_t⁻¹ ⊗ I₃) Π r + ν M_n⁻¹ νᵀ r,   Π = I − ν νᵀ per vertex  (symmetric positive definite).
//   Right for α on a smooth fine mesh (7–9 steps from 100k to 1M triangles), but it does not
//   commute with L where normals turn fast between neighbours, and without a boundary M_t is
//   only held by μ (coarse or closed meshes: hundreds of steps).
// When the matrices change, the isotropic one is tried first and, unless it converged at once,
// the split one too; the one that costs fewer triangular solves (3 per isotropic step, 4 per
// split step) is kept until the next change. Step counts, hence the choice, are deterministic.
// At most two factors exist at a time (memory: each is ~12 bytes per entry of L).
struct PoissonSystem::Impl {
  Eigen::MatrixX3i F;
  int vertex_count = 0;
  // The V × V pattern (vertex adjacency including the vertex itself), column-compressed, sorted.
  std::vector<int> outer, inner;
  std::vector<std::array<int, 9>> face_entry;  // entry index of (row F(f,r), column F(f,c)), at 3r + c
  std::vector<int> diagonal_entry;
  std::vector<int> face_outer, face_list;  // faces around each vertex, ascending
  std::vector<double> laplacian;  // L's values on the pattern
  std::vector<int> face_pairs;     // per entry: faces holding both its vertices (the α terms' count)
  // slot 0 holds M (isotropic mode) or M_n (split mode), slot 1 M_t (split mode only); both were
  // factored from these terms (M, M_t, M_n are rebuilt from them only to factorise).
  Factor factor[2];
  std::vector<double> factored_laplacian, factored_boundary_beta, factored_hold_normal, factored_hold_full;
  double factored_alpha = -1.0, factored_mu = -1.0;
  bool factored_weights_varied = false;  // the factors came from a solve whose edge weights vary
  bool use_split = false;

  enum class Kind { isotropic, tangential, normal };
  // Per vertex: the holds' γ (normal) and κ (full) weights, 0 where none.
  std::vector<double> hold_normal, hold_full;

  // M, M_t or M_n: L + (α/27, 0 or α/9) per face pair + μ + (2/3, 1/2 or 1) β at boundary vertices
  // + (1/3, 0 or 1) γ + κ at held vertices.
  std::vector<double> matrix(Kind kind, double alpha, double mu, const std::vector<double>& boundary_beta) const {
    std::vector<double> values(laplacian.size());
    const double pair = kind == Kind::isotropic ? alpha / 27.0 : kind == Kind::normal ? alpha / 9.0 : 0.0;
    const double beta_share = kind == Kind::isotropic ? 2.0 / 3.0 : kind == Kind::normal ? 1.0 : 0.5;
    for_each_index(vertex_count, [&](int v) {
      for (int i = outer[v]; i < outer[v + 1]; ++i) {
        double a = 0.0;
        if (pair > 0)
          for (int k = 0; k < face_pairs[i]; ++k) a += pair;
        values[i] = a + laplacian[i];
      }
      // tr(β (I − d dᵀ)) / 3 for M, tr(β Π (I − d dᵀ) Π) / 2 for M_t, νᵀ β (I − d dᵀ) ν ≈ β for M_n.
      values[diagonal_entry[v]] += mu + beta_share * boundary_beta[v];
      const double hold_share = kind == Kind::isotropic ? 1.0 / 3.0 : kind == Kind::normal ? 1.0 : 0.0;
      values[diagonal_entry[v]] += hold_share * hold_normal[v] + hold_full[v];
    });
    return values;
  }
  // Numeric factorisation of M, M_t or M_n into `slot`.
  void factorise(int slot, Kind kind, double alpha, double mu, const std::vector<double>& boundary_beta) {
    std::vector<double> values = matrix(kind, alpha, mu, boundary_beta);
    cholmod_sparse s = view(values);
    factor[slot].factorise(&s);
    ++factorisations;
  }
  int factorisations = 0;  // numeric factorisations since construction
  int last_cg_iterations = 0;
  int solves_since_factor = 0;
  static constexpr int kStaleSolves = 8;
  // While the edge weights vary, the factors of earlier weights stay while a solve takes at most
  // this many CG steps (the membrane's polish: ~7 steps on lagging factors against a factorisation
  // every solve; the hyperbolic shell's: 130 steps, so it refactors).
  static constexpr int kLaggingSteps = 10;

  cholmod_sparse view(std::vector<double>& values) {
    cholmod_sparse s{};
    s.nrow = s.ncol = vertex_count;
    s.nzmax = values.size();
    s.p = outer.data();
    s.i = inner.data();
    s.x = values.data();
    s.stype = -1;  // symmetric, lower triangle used
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }
};

PoissonSystem::PoissonSystem(const Eigen::MatrixX3i& F, int vertex_count) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.F = F;
  m.vertex_count = vertex_count;
  const int face_count = static_cast<int>(F.rows());

  // Faces around each vertex (counting sort: ascending face order).
  m.face_outer.assign(vertex_count + 1, 0);
  for (int f = 0; f < face_count; ++f)
    for (int k = 0; k < 3; ++k) ++m.face_outer[F(f, k) + 1];
  for (int v = 0; v < vertex_count; ++v) m.face_outer[v + 1] += m.face_outer[v];
  m.face_list.resize(m.face_outer[vertex_count]);
  {
    std::vector<int> fill(m.face_outer.begin(), m.face_outer.end() - 1);
    for (int f = 0; f < face_count; ++f)
      for (int k = 0; k < 3; ++k) m.face_list[fill[F(f, k)]++] = f;
  }

  // Adjacency: the vertex itself and the corners of its faces, sorted and deduplicated in place.
  m.outer.assign(vertex_count + 1, 0);
  std::vector<int> candidates;
  candidates.reserve(64);
  for (int w = 0; w < vertex_count; ++w) {
    candidates.assign(1, w);
    for (int i = m.face_outer[w]; i < m.face_outer[w + 1]; ++i)
      for (int k = 0; k < 3; ++k) candidates.push_back(F(m.face_list[i], k));
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    m.inner.insert(m.inner.end(), candidates.begin(), candidates.end());
    m.outer[w + 1] = static_cast<int>(m.inner.size());
  }
  m.inner.shrink_to_fit();
  auto entry_of = [&](int row, int column) {
    const auto begin = m.inner.begin() + m.outer[column], end = m.inner.begin() + m.outer[column + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - m.inner.begin());
  };
  m.face_entry.resize(face_count);
  for (int f = 0; f < face_count; ++f)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.face_entry[f][3 * r + c] = entry_of(F(f, r), F(f, c));
  m.diagonal_entry.resize(vertex_count);
  for (int v = 0; v < vertex_count; ++v) m.diagonal_entry[v] = entry_of(v, v);
  m.laplacian.assign(m.inner.size(), 0.0);
  m.face_pairs.assign(m.inner.size(), 0);
  for (int f = 0; f < face_count; ++f)
    for (int entry : m.face_entry[f]) ++m.face_pairs[entry];
}

PoissonSystem::~PoissonSystem() = default;

int PoissonSystem::solver_iterations() const { return impl_->last_cg_iterations; }
int PoissonSystem::factorisations() const { return impl_->factorisations; }

namespace {

using Field = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // x y z interleaved

// The right-hand side, the Laplacian's values (into `laplacian`), each vertex's boundary β and the
// holds' weights: the parts of A and b that the terms set, vertex by vertex (parallel, fixed order).
struct Assembly {
  Field b;
  std::vector<double> boundary_beta;
  bool has_boundary = false;
  bool has_holds = false;
};

double boundary_beta_of(const PoissonSystem::Terms& t, size_t i) {
  return t.boundary_weights ? (*t.boundary_weights)[i] : t.beta;  // its own where given, else the common one
}

}  // namespace

// Fills m.laplacian, m.hold_normal and m.hold_full; returns b and the boundary weights.
static Assembly assemble(PoissonSystem::Terms const& t, const Eigen::MatrixX3i& F, int n,
                         const std::vector<int>& face_outer, const std::vector<int>& face_list,
                         const std::vector<std::array<int, 9>>& face_entry, std::vector<double>& laplacian,
                         std::vector<double>& hold_normal, std::vector<double>& hold_full) {
  Assembly a;
  const Eigen::MatrixXd& targets = *t.targets;
  a.has_boundary = (t.beta > 0 || t.boundary_weights) && t.boundary_vertices && !t.boundary_vertices->empty();
  a.b.resize(n, 3);
  std::fill(laplacian.begin(), laplacian.end(), 0.0);
  for_each_index(n, [&](int v) {
    Eigen::Vector3d bv = t.mu * t.anchor->row(v).transpose();
    for (int i = face_outer[v]; i < face_outer[v + 1]; ++i) {
      const int f = face_list[i];
      const auto& entry = face_entry[f];
      const int kv = F(f, 0) == v ? 0 : F(f, 1) == v ? 1 : 2;
      // Column v gathers the edges of f at v: edge kv → kv+1 and edge kv+2 → kv.
      for (int e : {kv, (kv + 2) % 3}) {
        const int e1 = (e + 1) % 3;
        const double w = t.edge_weights ? (*t.edge_weights)(f, e) : 1.0 / 3.0;
        const int other = e == kv ? e1 : e;
        laplacian[entry[3 * kv + kv]] += w;
        laplacian[entry[3 * other + kv]] -= w;
        const Eigen::Vector3d target =
            targets.block<1, 3>(f, 3 * e).transpose() - targets.block<1, 3>(f, 3 * e1).transpose();
        bv += (e == kv ? w : -w) * target;
      }
      if (t.alpha > 0) {
        const Eigen::Vector3d normal = t.face_normals->row(f).transpose();
        bv += (t.alpha / 3.0) * normal.dot(t.face_feet->row(f).transpose()) * normal;
      }
    }
    a.b.row(v) = bv.transpose();
  });
  a.boundary_beta.assign(n, 0.0);
  if (a.has_boundary) {
    for (size_t i = 0; i < t.boundary_vertices->size(); ++i) {
      const int v = (*t.boundary_vertices)[i];
      const Eigen::Vector3d d = t.boundary_directions->row(i).transpose();
      const Eigen::Vector3d y = t.boundary_points->row(i).transpose();
      a.b.row(v) += (boundary_beta_of(t, i) * (y - d * d.dot(y))).transpose();
      a.boundary_beta[v] += boundary_beta_of(t, i);
    }
  }
  hold_normal.assign(n, 0.0);
  hold_full.assign(n, 0.0);
  a.has_holds = t.holds && !t.holds->empty();
  if (a.has_holds)
    for (const PoissonSystem::Terms::Hold& h : *t.holds) {
      a.b.row(h.vertex) += (h.normal_weight * h.normal.dot(h.point) * h.normal + h.full_weight * h.point).transpose();
      hold_normal[h.vertex] = h.normal_weight;
      hold_full[h.vertex] = h.full_weight;
    }
  return a;
}

// Vertex normals of the current surface (area-weighted), for the preconditioner's split.
static Field vertex_normals(const Eigen::MatrixX3d& P0, const Eigen::MatrixX3i& F, int n,
                            const std::vector<int>& face_outer, const std::vector<int>& face_list) {
  Field nu(n, 3);
  for_each_index(n, [&](int v) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = face_outer[v]; i < face_outer[v + 1]; ++i) {
      const int f = face_list[i];
      const Eigen::Vector3d a = P0.row(F(f, 0)), bb = P0.row(F(f, 1)), c = P0.row(F(f, 2));
      sum += (bb - a).cross(c - a);
    }
    const double length = sum.norm();
    nu.row(v) = length > 0 ? (sum / length).transpose() : Eigen::RowVector3d(0, 0, 1);
  });
  return nu;
}

// The operator A of the current terms, matrix-free, and the two preconditioners on m's factors.
class PoissonSystem::Operator {
 public:
  Operator(Impl& m, const Terms& t, const Assembly& a, const Field& nu)
      : m_(m), t_(t), a_(a), nu_(nu), n_(m.vertex_count), face_count_(static_cast<int>(m.F.rows())),
        face_sum_(t.alpha > 0 ? face_count_ : 0), tangential_rhs_(n_, 3), normal_rhs_(n_) {}

  // y = A x; each output row from its own inputs in a fixed order.
  void apply(const Field& x, Field& y) {
    const double alpha9 = t_.alpha / 9.0;
    if (t_.alpha > 0)
      for_each_index(face_count_, [&](int f) {
        const Eigen::RowVector3d s = x.row(m_.F(f, 0)) + x.row(m_.F(f, 1)) + x.row(m_.F(f, 2));
        face_sum_[f] = alpha9 * t_.face_normals->row(f).dot(s);
      });
    for_each_index(n_, [&](int v) {
      Eigen::RowVector3d sum = t_.mu * x.row(v);
      for (int i = m_.outer[v]; i < m_.outer[v + 1]; ++i) sum += m_.laplacian[i] * x.row(m_.inner[i]);
      if (t_.alpha > 0)
        for (int i = m_.face_outer[v]; i < m_.face_outer[v + 1]; ++i)
          sum += face_sum_[m_.face_list[i]] * t_.face_normals->row(m_.face_list[i]);
      y.row(v) = sum;
    });
    if (a_.has_boundary)
      for (size_t i = 0; i < t_.boundary_vertices->size(); ++i) {
        const int v = (*t_.boundary_vertices)[i];
        const Eigen::RowVector3d d = t_.boundary_directions->row(i);
        y.row(v) += boundary_beta_of(t_, i) * (x.row(v) - d.dot(x.row(v)) * d);
      }
    if (a_.has_holds)
      for (const Terms::Hold& h : *t_.holds) {
        const Eigen::RowVector3d normal = h.normal.transpose();
        y.row(h.vertex) += h.normal_weight * normal.dot(x.row(h.vertex)) * normal + h.full_weight * x.row(h.vertex);
      }
  }

  void precondition(bool split, const Field& r, Field& z) {
    if (!split) {
      tangential_rhs_ = r;
      m_.factor[0].solve(tangential_rhs_.data(), n_, 3);
      z = tangential_rhs_;
      return;
    }
    for_each_index(n_, [&](int v) {
      const double s = nu_.row(v).dot(r.row(v));
      normal_rhs_(v) = s;
      tangential_rhs_.row(v) = r.row(v) - s * nu_.row(v);
    });
    tbb::parallel_invoke([&] { m_.factor[1].solve(tangential_rhs_.data(), n_, 3); },
                         [&] { m_.factor[0].solve(normal_rhs_.data(), n_, 1); });
    for_each_index(n_, [&](int v) {
      const Eigen::RowVector3d tangent = tangential_rhs_.row(v);
      z.row(v) = tangent - nu_.row(v).dot(tangent) * nu_.row(v) + normal_rhs_(v) * nu_.row(v);
    });
  }

  // Preconditioned conjugate gradients from x (moved to the solution); returns the step count.
  int conjugate_gradients(bool split, Field& x) {
    auto dot = [](const Field& a, const Field& c) {
      return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size()).dot(Eigen::Map<const Eigen::VectorXd>(c.data(), c.size()));
    };
    const double b_norm = std::max(a_.b.norm(), 1e-300);
    Field r(n_, 3), z(n_, 3), p(n_, 3), q(n_, 3);
    apply(x, q);
    r = a_.b - q;
    precondition(split, r, z);
    p = z;
    double rz = dot(r, z);
    int steps = 0;
    for (; steps < 500 && r.norm() > 1e-8 * b_norm; ++steps) {
      apply(p, q);
      const double step = rz / dot(p, q);
      x += step * p;
      r -= step * q;
      precondition(split, r, z);
      const double rz_next = dot(r, z);
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    return steps;
  }

 private:
  Impl& m_;
  const Terms& t_;
  const Assembly& a_;
  const Field& nu_;
  int n_, face_count_;
  std::vector<double> face_sum_;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor> tangential_rhs_;
  Eigen::VectorXd normal_rhs_;
};

// The factors only precondition: PCG solves the current operator exactly whatever they were
// factored from. When only the holds and boundary weights moved (the surface band's active set,
// which changes a little every iteration) the old factors stay for up to kStaleSolves solves. So
// they do while the edge weights vary from solve to solve (`weights_vary`, Lawson's polish), as
// long as the last solve took at most kLaggingSteps CG steps on them; the first solve with steady
// weights again refactors. Returns whether the factors were kept (false: the isotropic one was
// refactored).
bool PoissonSystem::refactor_if_changed(double alpha, double mu, const std::vector<double>& boundary_beta,
                                        bool weights_vary) {
  Impl& m = *impl_;
  using Kind = Impl::Kind;
  if (!m.factor[0].analysed()) {
    std::vector<double> values = m.matrix(Kind::isotropic, alpha, mu, boundary_beta);
    cholmod_sparse s = m.view(values);
    m.factor[0].analyse(&s);
    m.factor[1].copy_analysis(m.factor[0]);
  }
  const bool same_laplacian = m.factored_laplacian == m.laplacian;
  // Varying weights keep factors of earlier ones only while those still precondition well.
  const bool lagging_weights = weights_vary && m.factored_weights_varied && m.last_cg_iterations <= Impl::kLaggingSteps;
  const bool same_structure = m.factored_alpha == alpha && m.factored_mu == mu && (same_laplacian || lagging_weights);
  const bool same_holds = m.factored_boundary_beta == boundary_beta && m.factored_hold_normal == m.hold_normal &&
                          m.factored_hold_full == m.hold_full && same_laplacian;
  const bool current = same_structure && (same_holds || m.solves_since_factor < Impl::kStaleSolves);
  ++m.solves_since_factor;
  if (current) return true;
  m.factor[1].release();
  m.factorise(0, Kind::isotropic, alpha, mu, boundary_beta);
  m.factored_laplacian = m.laplacian;
  m.factored_boundary_beta = boundary_beta;
  m.factored_hold_normal = m.hold_normal;
  m.factored_hold_full = m.hold_full;
  m.solves_since_factor = 0;
  m.factored_alpha = alpha;
  m.factored_mu = mu;
  m.factored_weights_varied = weights_vary;
  return false;
}

Eigen::MatrixX3d PoissonSystem::solve(const Terms& t) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const int n = m.vertex_count;
  const Assembly assembly =
      assemble(t, m.F, n, m.face_outer, m.face_list, m.face_entry, m.laplacian, m.hold_normal, m.hold_full);
  const Eigen::MatrixX3d& P0 = *t.anchor;
  const Field nu = vertex_normals(P0, m.F, n, m.face_outer, m.face_list);
  assembly_seconds_ = seconds_since(start);

  const auto factor_start = std::chrono::steady_clock::now();
  const double alpha = t.alpha > 0 ? t.alpha : 0.0;
  const bool current = refactor_if_changed(alpha, t.mu, assembly.boundary_beta, t.edge_weights_vary);
  factor_seconds_ = seconds_since(factor_start);

  const auto solve_start = std::chrono::steady_clock::now();
  Operator op(m, t, assembly, nu);
  Field x = P0;
  double trial_factor_seconds = 0.0;
  if (current) {
    m.last_cg_iterations = op.conjugate_gradients(m.use_split, x);
  } else {
    // New factors: the isotropic preconditioner first and, unless it converged at once, the split
    // one too; the cheaper one (3 triangular solves per isotropic step, 4 per split step) stays.
    const int isotropic_steps = op.conjugate_gradients(false, x);
    m.use_split = false;
    m.last_cg_iterations = isotropic_steps;
    if (isotropic_steps > 4 && !t.edge_weights_vary) {  // the split preconditioner could win only with fewer than 3 steps
      const auto trial_start = std::chrono::steady_clock::now();
      // One after the other: each factorisation briefly holds its supernodal and its simplicial
      // form (~20 bytes per entry of L), and two at once would set the run's memory peak.
      m.factorise(0, Impl::Kind::normal, alpha, t.mu, assembly.boundary_beta);
      m.factorise(1, Impl::Kind::tangential, alpha, t.mu, assembly.boundary_beta);
      trial_factor_seconds += seconds_since(trial_start);
      Field x_split = P0;
      const int split_steps = op.conjugate_gradients(true, x_split);
      if (4 * split_steps < 3 * isotropic_steps) {
        m.use_split = true;
        m.last_cg_iterations = split_steps;
        x = std::move(x_split);
      } else {  // back to the isotropic factor for the next solves
        const auto back_start = std::chrono::steady_clock::now();
        m.factor[1].release();
        m.factorise(0, Impl::Kind::isotropic, alpha, t.mu, assembly.boundary_beta);
        trial_factor_seconds += seconds_since(back_start);
      }
    }
  }
  solve_seconds_ = seconds_since(solve_start) - trial_factor_seconds;
  factor_seconds_ += trial_factor_seconds;
  return x;
}

}  // namespace tessella::internal
