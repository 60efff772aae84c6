// The scale series of issue 7: a form-found membrane (examples/membrane.h, not midpoint splits) at
// about 1k, 2k, 10k, 100k and 1M triangles, timed per stage — read, validate, cluster (16 and 64
// classes), one rationalize iteration split by stage, a full rationalize to ε = 0.05 %, fabricate
// with every export — with wall time, CPU time and peak resident memory. Beside each iteration, the
// limit: one sparse Cholesky factorisation + solve of the same 3V × 3V system, in the same process.
// Also skew fairing (membrane 1k and 30k, closed torus 30k) and the 1 → 2 thread scaling of cluster
// assignment + canonical fits at 100k. Writes bench/results/scale.json and scale.md.
//
//   scale_table [--sizes 1000,2000,10000,100000,1000000] [--max-size N] [--threads N]
//               [--iterations N] [--full-max-size N] [--full-budget S] [--cluster-budget S]
//               [--child-timeout S] [--scaling-size N] [--no-skew] [--no-scaling] [--out DIR]
//               [--update] [--rationalize-only]   (--update: keep the sizes not rerun; with
//               --rationalize-only, only the stages up to rationalize + the reference are rerun
//               and merged into the last run's entry for each size)
//   scale_table --profile N [--iterations K]   (under valgrind --tool=callgrind --instr-atstart=no:
//                                               collects iterations 2…K of a fixed-mode run only)
//
// Each size runs in a fresh child process (`--one SIZE`, the program re-executes itself) so that
// peak memory belongs to that size alone; within a child, the kernel's high-water mark is reset
// before each stage (/proc/self/clear_refs 5) and read after it (VmHWM), so each stage's peak is
// its own. CPU time is getrusage user + system over all threads of the process.
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <valgrind/callgrind.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>  // cross() is defined here, not in Core
#include <Eigen/Sparse>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "package/write_package.h"
#include "fabricate/cutting_plan.h"
#include "core/topology.h"
#include "core/validate_mesh.h"
#include "examples/membrane.h"
#include "fabricate/build_package.h"
#include "formats/read_mesh.h"
#include "formats/write_assembly_glb.h"
#include "formats/write_assembly_ifc.h"
#include "formats/write_cutting_plans.h"
#include "formats/write_drawings.h"
#include "formats/write_mesh.h"
#include "package/write_package_tables.h"
#include "formats/write_report_html.h"
#include "formats/write_schedule_xlsx.h"
#include "optimize/cluster_triangles.h"
#include "optimize/fair_skew.h"
#include "optimize/rationalize.h"

using namespace tessella;
using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// "VmHWM" or "VmRSS" of /proc/self/status, kB; −1 when unavailable.
long status_kb(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line))
    if (line.rfind(prefix, 0) == 0) return std::atol(line.c_str() + prefix.size());
  return -1;
}

// Resets the high-water mark to the current RSS (Linux ≥ 4.0); false where not permitted.
bool reset_peak() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

bool g_peak_resets = true;

// Runs `body` and records wall time, CPU time and the peak RSS reached during it.
// Freed heap is handed back first (malloc_trim) so that a stage's peak is its own working set plus
// what is live, not what earlier stages left in glibc's free lists.
json measure(const std::string& name, const std::function<void(json&)>& body) {
  malloc_trim(0);
  g_peak_resets = reset_peak() && g_peak_resets;
  const long rss_before = status_kb("VmRSS");
  json stage;
  stage["stage"] = name;
  const double cpu0 = cpu_seconds();
  const auto start = Clock::now();
  json extra = json::object();
  body(extra);
  stage["wall_s"] = seconds_since(start);
  stage["cpu_s"] = cpu_seconds() - cpu0;
  stage["peak_rss_mb"] = status_kb("VmHWM") / 1024.0;
  stage["rss_before_mb"] = rss_before / 1024.0;
  for (auto& [key, value] : extra.items()) stage[key] = value;
  std::fprintf(stderr, "  %-22s %9.3f s wall %9.3f s cpu %9.1f MB peak\n", name.c_str(), stage["wall_s"].get<double>(),
               stage["cpu_s"].get<double>(), stage["peak_rss_mb"].get<double>());
  return stage;
}

double load_average() {
  double load[3] = {0, 0, 0};
  return getloadavg(load, 3) > 0 ? load[0] : -1.0;
}

int core_count() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set);
  return static_cast<int>(std::thread::hardware_concurrency());
}

std::string cpu_model() {
  std::ifstream info("/proc/cpuinfo");
  std::string line;
  while (std::getline(info, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// ---------------------------------------------------------------------------------------------
// The reference: the coupled 3V × 3V system of the global solve (docs/design.md §3.2) built here,
// independently of optimize/internal/poisson_system — uniform gradient weights (⅓ per face edge,
// the rationalize default) ⊗ I₃, plus (α/9) n nᵀ over the corner pairs of every face, β (I − d dᵀ)
// at boundary vertices and μ I — in the unit-diagonal frame, lower triangle only, factorised by
// CHOLMOD supernodal LLᵀ. Symbolic analysis once (rationalize also analyses once); the reference
// cost is one numeric factorisation + one solve.

struct ReferenceSystem {
  Eigen::SparseMatrix<double> A;  // lower triangle, 3 × 3 blocks, x y z interleaved
  Eigen::VectorXd x0;             // the vertex positions, for a right-hand side with a known solution
};

ReferenceSystem build_reference_system(const Mesh& mesh, const Topology& topology, double alpha, double beta,
                                       double mu) {
  const int vertex_count = static_cast<int>(mesh.V.rows());
  const double diagonal = bounding_box_diagonal(mesh);
  const Eigen::RowVector3d center = 0.5 * (mesh.V.colwise().maxCoeff() + mesh.V.colwise().minCoeff());
  const Eigen::MatrixX3d V = (mesh.V.rowwise() - center) / diagonal;

  // Lower neighbours of each vertex (v ≥ w), sorted, the vertex itself first.
  std::vector<std::vector<int>> lower(vertex_count);
  for (int v = 0; v < vertex_count; ++v) lower[v].push_back(v);
  for (int e = 0; e < topology.edge_count(); ++e) lower[topology.edges(e, 0)].push_back(topology.edges(e, 1));
  for (auto& list : lower) std::sort(list.begin() + 1, list.end());

  // Column 3w + c: rows 3w + c … 3w + 2 of the diagonal block, then 3 rows for each v > w.
  ReferenceSystem system;
  const Eigen::Index n = 3 * static_cast<Eigen::Index>(vertex_count);
  std::vector<Eigen::Index> column_start(n + 1, 0);
  for (int w = 0; w < vertex_count; ++w)
    for (int c = 0; c < 3; ++c)
      column_start[3 * w + c + 1] = column_start[3 * w + c] + (3 - c) + 3 * (lower[w].size() - 1);
  system.A.resize(n, n);
  system.A.resizeNonZeros(column_start[n]);
  for (int w = 0; w < vertex_count; ++w)
    for (int c = 0; c < 3; ++c) {
      Eigen::Index at = column_start[3 * w + c];
      for (int r = c; r < 3; ++r) system.A.innerIndexPtr()[at++] = 3 * w + r;
      for (size_t k = 1; k < lower[w].size(); ++k)
        for (int r = 0; r < 3; ++r) system.A.innerIndexPtr()[at++] = 3 * lower[w][k] + r;
    }
  for (Eigen::Index j = 0; j <= n; ++j) system.A.outerIndexPtr()[j] = static_cast<int>(column_start[j]);
  std::fill(system.A.valuePtr(), system.A.valuePtr() + system.A.nonZeros(), 0.0);

  // Adds the 3 × 3 block of the full matrix at (row vertex v, column vertex w); its mirror at
  // (w, v) is implied by symmetry, so each unordered pair is added once.
  auto add_block = [&](int v, int w, Eigen::Matrix3d block) {
    if (v < w) {
      std::swap(v, w);
      block.transposeInPlace();
    }
    const auto& list = lower[w];
    const int rank = v == w ? 0 : static_cast<int>(std::lower_bound(list.begin() + 1, list.end(), v) - list.begin());
    for (int c = 0; c < 3; ++c) {
      double* values = system.A.valuePtr() + column_start[3 * w + c];
      if (v == w)
        for (int r = c; r < 3; ++r) values[r - c] += block(r, c);
      else
        for (int r = 0; r < 3; ++r) values[(3 - c) + 3 * (rank - 1) + r] += block(r, c);
    }
  };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      const double w = 1.0 / 3.0;
      add_block(a, a, w * I);
      add_block(b, b, w * I);
      add_block(a, b, -w * I);
    }
    const Eigen::Vector3d p0 = V.row(mesh.F(f, 0)).transpose(), p1 = V.row(mesh.F(f, 1)).transpose(),
                          p2 = V.row(mesh.F(f, 2)).transpose();
    const Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0).normalized();
    const Eigen::Matrix3d block = (alpha / 9.0) * normal * normal.transpose();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (mesh.F(f, r) > mesh.F(f, c) || r == c) add_block(mesh.F(f, r), mesh.F(f, c), block);
  }
  for (const auto& loop : topology.boundary_loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      const int v = loop[i];
      const Eigen::Vector3d d =
          (V.row(loop[(i + 1) % loop.size()]) - V.row(loop[(i + loop.size() - 1) % loop.size()])).transpose().normalized();
      add_block(v, v, beta * (I - d * d.transpose()));
    }
  for (int v = 0; v < vertex_count; ++v) add_block(v, v, mu * I);
  system.x0.resize(n);
  for (int v = 0; v < vertex_count; ++v) system.x0.segment<3>(3 * v) = V.row(v).transpose();
  return system;
}

json cholesky_reference(const Mesh& mesh, const Topology& topology, int repeats) {
  json out;
  std::unique_ptr<ReferenceSystem> system;
  out["assembly"] = measure("reference assembly", [&](json&) {
    system = std::make_unique<ReferenceSystem>(build_reference_system(mesh, topology, 0.001, 0.01, 1e-9));
  });
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  out["analysis"] = measure("reference analysis", [&](json& extra) {
    cholesky.analyzePattern(system->A);
    extra["nnz_L"] = cholesky.cholmod().lnz;
    extra["gflop"] = cholesky.cholmod().fl * 1e-9;
  });
  const Eigen::VectorXd b = system->A.selfadjointView<Eigen::Lower>() * system->x0;
  std::vector<double> factor_seconds, solve_seconds;
  double residual = 0.0;
  for (int i = 0; i < repeats; ++i) {
    json f = measure("reference factorise", [&](json&) { cholesky.factorize(system->A); });
    if (cholesky.info() != Eigen::Success) throw std::runtime_error("reference factorisation failed");
    Eigen::VectorXd x;
    json s = measure("reference solve", [&](json&) { x = cholesky.solve(b); });
    residual = (system->A.selfadjointView<Eigen::Lower>() * x - b).norm() / b.norm();
    factor_seconds.push_back(f["wall_s"]);
    solve_seconds.push_back(s["wall_s"]);
    if (i == 0) {
      out["factorise"] = f;
      out["solve"] = s;
    }
  }
  out["unknowns"] = system->A.rows();
  out["nnz_A_lower"] = system->A.nonZeros();
  out["factorise_s"] = median(factor_seconds);
  out["solve_s"] = median(solve_seconds);
  out["reference_s"] = median(factor_seconds) + median(solve_seconds);
  out["relative_residual"] = residual;
  out["repeats"] = repeats;
  return out;
}

// ---------------------------------------------------------------------------------------------

struct ChildOptions {
  int threads = 0;
  int iterations = 0;              // fixed-mode iterations (0: 11, 5 or 3 by size); the first is not counted
  int full_max_size = 10000;       // full rationalize only up to this many triangles
  double full_budget_s = 120.0;    // …and capped at about this many seconds
  double cluster_budget_s = 300.0; // grow_to 64 is skipped when estimated above this
  double cluster16_estimate_s = 0; // > 0: the parent's estimate for grow_to 16 is over budget: skip
  int split_exports_max = 100000;  // up to this size, each exporter is also timed on its own
  bool rationalize_only = false;   // stop after the rationalize stages (and the Cholesky reference)
};

// "rationalize to 0.05%": incremental from one class with the CLI's defaults, at most `cap` iterations.
json measure_full_rationalize(const Mesh& mesh, const Topology& topology, int cap) {
  return measure("rationalize to 0.05%", [&](json& extra) {
    RationalizeOptions o;
    o.tolerance = {0.0005, true};
    o.max_iterations = cap;
    const RationalizeResult r = rationalize(mesh, topology, o);
    extra["met"] = r.met_tolerance;
    extra["iterations"] = r.iterations;
    extra["iteration_cap"] = cap;
    extra["capped"] = !r.met_tolerance && r.iterations >= cap;
    extra["classes"] = r.class_types;
    extra["max_joint_dev_percent"] = 100.0 * r.max_joint_dev / r.diagonal;
    extra["seconds_total"] = r.seconds_total;
  });
}

// `--full N`: the membrane of about N triangles rationalized to ε = 0.05 % in a process of its own;
// the iteration cap assumes ~3.5 µs per triangle and iteration (the 1M-triangle figure, with margin).
json run_full_rationalize(int approx_triangles, const ChildOptions& options) {
  const Mesh mesh = make_membrane(approx_triangles);
  const ValidatedMesh validated = validate_mesh(mesh);
  const double per_iteration = 3.5e-6 * static_cast<double>(mesh.F.rows());
  const int cap = static_cast<int>(std::clamp(options.full_budget_s / per_iteration, 10.0, 2000.0));
  json stage = measure_full_rationalize(mesh, validated.topology, cap);
  stage["note"] = "own process";
  return stage;
}

json run_one_size(int approx_triangles, const ChildOptions& options) {
  json out;
  out["requested_triangles"] = approx_triangles;
  json stages = json::array();
  Mesh mesh;
  stages.push_back(measure("generate", [&](json&) { mesh = make_membrane(approx_triangles); }));
  out["triangles"] = mesh.F.rows();
  out["vertices"] = mesh.V.rows();
  std::fprintf(stderr, "size %d: %lld triangles, %lld vertices\n", approx_triangles,
               static_cast<long long>(mesh.F.rows()), static_cast<long long>(mesh.V.rows()));
  const fs::path temp = fs::temp_directory_path() / ("tessella-scale-" + std::to_string(getpid()));
  fs::remove_all(temp);
  fs::create_directories(temp);
  const std::string obj = (temp / "membrane.obj").string();
  stages.push_back(measure("write obj", [&](json& extra) {
    write_obj(obj, mesh);
    extra["bytes"] = fs::file_size(obj);
  }));
  Mesh read;
  stages.push_back(measure("read", [&](json& extra) {
    read = read_mesh(obj);
    extra["exact_round_trip"] = read.V == mesh.V && read.F == mesh.F;
  }));
  fs::remove(obj);
  ValidatedMesh validated;
  stages.push_back(measure("validate", [&](json&) { validated = validate_mesh(read); }));
  const Topology& topology = validated.topology;

  double cluster16_s = options.cluster16_estimate_s;
  for (int types : {16, 64}) {
    const std::string name = "cluster " + std::to_string(types);
    // k-means to convergence for each class count: the cost grows about as types².
    const double estimate = types == 16 ? options.cluster16_estimate_s : cluster16_s * 16.0;
    if (estimate > options.cluster_budget_s) {
      stages.push_back({{"stage", name}, {"skipped", true}, {"estimated_wall_s", estimate}});
      std::fprintf(stderr, "  %-22s skipped (estimated %.0f s)\n", name.c_str(), estimate);
      continue;
    }
    json stage = measure(name, [&](json& extra) {
      CongruenceClasses classes(true);
      classes.set_surface(read);
      const std::vector<double> by_types = classes.grow_to(types, 50);
      extra["classes"] = classes.type_count();
      extra["total_distance"] = by_types.empty() ? 0.0 : by_types.back();
    });
    if (types == 16) cluster16_s = stage["wall_s"];
    stages.push_back(stage);
  }

  // Fixed mode, 16 classes, a few iterations: per-stage timings from IterationStats.
  RationalizeResult fixed;
  json iteration;
  std::vector<double> cpu_at_iteration_end;  // process CPU seconds when each iteration finished
  stages.push_back(measure("rationalize fixed", [&](json& extra) {
    RationalizeOptions o;
    o.tolerance = {1e-9, true};
    o.mode = RationalizeMode::fixed;
    o.types = 16;
    o.max_types = 16;
    o.max_iterations = options.iterations > 0 ? options.iterations
                       : mesh.F.rows() <= 20000 ? 11 : mesh.F.rows() <= 200000 ? 5 : 3;
    o.on_iteration = [&](const IterationStats&) { cpu_at_iteration_end.push_back(cpu_seconds()); };
    fixed = rationalize(read, topology, o);
    extra["iterations"] = fixed.iterations;
    extra["note"] = "setup (oracle, Poisson pattern, grow_to 16) + all iterations";
  }));
  {
    IterationTimings sum;
    double seconds = 0.0, first = 0.0, fastest = 1e300;
    int n = 0, cg_steps = 0;
    for (const IterationStats& s : fixed.history) {
      if (s.iteration == 1) {
        first = s.seconds;
        continue;
      }
      ++n;
      seconds += s.seconds;
      fastest = std::min(fastest, s.seconds);
      sum.assignment += s.timings.assignment;
      sum.canonical_fit += s.timings.canonical_fit;
      sum.placement += s.timings.placement;
      sum.closest_points += s.timings.closest_points;
      sum.assembly += s.timings.assembly;
      sum.factorisation += s.timings.factorisation;
      sum.solve += s.timings.solve;
      cg_steps += s.solver_iterations;
    }
    const double k = n > 0 ? 1.0 / n : 0.0;
    double all = 0.0;
    for (const IterationStats& s : fixed.history) all += s.seconds;
    iteration["setup_s"] = stages.back()["wall_s"].get<double>() - all;  // oracle, Poisson pattern, grow_to 16
    iteration["measured_iterations"] = n;
    iteration["first_iteration_s"] = first;
    iteration["seconds"] = seconds * k;
    iteration["min_seconds"] = n > 0 ? fastest : 0.0;
    // CPU of iterations 2…: between the ends of the first and the last (all threads, whole process).
    iteration["cpu_seconds"] = n > 0 && cpu_at_iteration_end.size() >= 2
                                   ? (cpu_at_iteration_end.back() - cpu_at_iteration_end.front()) * k
                                   : 0.0;
    iteration["assignment"] = sum.assignment * k;
    iteration["canonical_fit"] = sum.canonical_fit * k;
    iteration["placement"] = sum.placement * k;
    iteration["closest_points"] = sum.closest_points * k;
    iteration["assembly"] = sum.assembly * k;
    iteration["factorisation"] = sum.factorisation * k;
    iteration["solve"] = sum.solve * k;
    iteration["cg_steps"] = cg_steps * k;
    iteration["max_joint_dev_percent"] = 100.0 * fixed.max_joint_dev / fixed.diagonal;
  }

  // Larger sizes get this stage from a child of their own (`--full`, see run_full_rationalize), so
  // that its memory does not stack on the fixed run's, which the fabricate stages still use.
  if (mesh.F.rows() <= options.full_max_size) {
    const double per_iteration = std::max(iteration["seconds"].get<double>(), 1e-4);
    const int cap = static_cast<int>(std::clamp(options.full_budget_s / per_iteration, 10.0, 2000.0));
    stages.push_back(measure_full_rationalize(read, topology, cap));
  }

  // Fabricate the fixed run's best iterate (16 types) with every table and export.
  if (!options.rationalize_only) {
    Package package;
    const fs::path folder = temp / "package";
    fs::create_directories(folder);
    json build = measure("build package", [&](json& extra) {
      package = build_package(fixed.panels, {.tolerance = {0.0005, true},
                                             .diagonal = fixed.diagonal,
                                             .surface_dev_max = fixed.surface_dev_max,
                                             .surface_dev_mean = fixed.surface_dev_mean,
                                             .job = JobInfo{}});
      extra["panels"] = package.panels.size();
      extra["types"] = package.types.size();
      extra["joints"] = package.joints.size();
      // At 1M triangles the membrane's panels are a few cm across: keep the default 12 mm joint
      // where it fits, else half the smallest type's incircle diameter, so that every type can be cut.
      double incircle_mm = 1e300;
      for (const PanelType& t : package.types)
        incircle_mm = std::min(incircle_mm, 2000.0 * 2.0 * t.area / (t.edge_lengths[0] + t.edge_lengths[1] + t.edge_lengths[2]));
      package.job.joint_width_mm = std::min(12.0, 0.5 * incircle_mm);
      extra["joint_width_mm"] = package.job.joint_width_mm;
    });
    std::string error;
    json tables = measure("write tables", [&](json&) { write_package_tables(folder.string(), package); });
    json exports = measure("write exports", [&](json& extra) {
      try {
        const auto area = drawing_area_mm(SheetSize::a1);
        write_package_exports(
            folder, package, package_layouts(package, {}, {.area_width_mm = area[0], .area_height_mm = area[1]}), {});
      } catch (const std::exception& e) {
        error = e.what();
        extra["error"] = error;
      }
    });
    std::uintmax_t bytes = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      if (entry.is_regular_file()) bytes += entry.file_size();
    json total{{"stage", "fabricate"},
               {"wall_s", build["wall_s"].get<double>() + tables["wall_s"].get<double>() + exports["wall_s"].get<double>()},
               {"cpu_s", build["cpu_s"].get<double>() + tables["cpu_s"].get<double>() + exports["cpu_s"].get<double>()},
               {"peak_rss_mb", std::max({build["peak_rss_mb"].get<double>(), tables["peak_rss_mb"].get<double>(),
                                         exports["peak_rss_mb"].get<double>()})},
               {"package_bytes", bytes},
               {"panels", build["panels"]},
               {"joint_width_mm", build["joint_width_mm"]}};
    if (!error.empty()) total["error"] = error;
    stages.push_back(build);
    stages.push_back(tables);
    stages.push_back(exports);
    stages.push_back(total);
    fs::remove_all(folder);
    if (mesh.F.rows() <= options.split_exports_max) {
      // The body of write_package_exports, one writer at a time (not part of the fabricate total).
      const fs::path split = temp / "split";
      fs::create_directories(split);
      CuttingPlan plan;
      json parts = json::array();
      // A writer that throws (e.g. a sheet over Excel's row limit) is recorded and the next one runs.
      auto writer = [&](const std::string& name, const std::function<void()>& write) {
        return measure(name, [&](json& extra) {
          try {
            write();
          } catch (const std::exception& e) {
            extra["error"] = e.what();
          }
        });
      };
      parts.push_back(measure("  cutting plan", [&](json& extra) {
        plan = cutting_plan(package);
        extra["sheets"] = plan.sheets.size();
        extra["yield_pct"] = plan.yield_pct;
        extra["area_bound_sheets"] = plan.area_bound_sheets;
      }));
      parts.push_back(writer("  drawings", [&] { write_drawings(package, split / "drawings", {}); }));
      parts.push_back(writer("  cutting dxf/svg", [&] { write_cutting_plans(package, plan, split / "cutting", {}); }));
      parts.push_back(writer("  assembly.glb", [&] { write_assembly_glb((split / "assembly.glb").string(), package, {}); }));
      parts.push_back(writer("  assembly.ifc", [&] {
        write_assembly_ifc((split / "assembly.ifc").string(), package, plan, {});
      }));
      parts.push_back(writer("  schedule.xlsx", [&] {
        write_schedule_xlsx((split / "schedule.xlsx").string(), package, plan);
      }));
      parts.push_back(writer("  report.html", [&] { write_report_html((split / "report.html").string(), package); }));
      out["export_split"] = parts;
    }
  }
  fs::remove_all(temp);

  // The pipeline's peak: every stage above (the reference below is a benchmark artefact).
  double pipeline_peak = 0.0;
  for (const json& s : stages)
    if (s.contains("peak_rss_mb")) pipeline_peak = std::max(pipeline_peak, s["peak_rss_mb"].get<double>());
  out["pipeline_peak_rss_mb"] = pipeline_peak;
  out["pipeline_peak_kb_per_triangle"] = pipeline_peak * 1024.0 / static_cast<double>(mesh.F.rows());

  fixed = {};
  const json reference = cholesky_reference(read, topology, mesh.F.rows() >= 500000 ? 1 : 3);
  iteration["reference_s"] = reference["reference_s"];
  iteration["ratio_to_reference"] = iteration["seconds"].get<double>() / reference["reference_s"].get<double>();
  out["stages"] = stages;
  out["iteration"] = iteration;
  out["reference"] = reference;
  out["peak_resets"] = g_peak_resets;
  return out;
}

// A closed torus (radii 5 and 2) of 2 · nu · nv triangles, its grid jittered by up to 0.3 of a cell
// (the closed 30k model of bench/skew_bench.cpp, rebuilt here with the same seed).
Mesh jittered_torus(int nu, int nv, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-0.3, 0.3);
  Mesh mesh;
  mesh.V.resize(nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * (i + unit(random)) / nu, v = 2 * M_PI * (j + unit(random)) / nv;
      mesh.V.row(i * nv + j) << (5.0 + 2.0 * std::cos(v)) * std::cos(u), (5.0 + 2.0 * std::cos(v)) * std::sin(u),
          2.0 * std::sin(v);
    }
  mesh.F.resize(2 * nu * nv, 3);
  for (int i = 0, f = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + (j + 1) % nv,
                d = i * nv + (j + 1) % nv;
      mesh.F.row(f++) << a, b, c;
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

json run_skew() {
  json rows = json::array();
  const std::vector<std::pair<std::string, std::function<Mesh()>>> models = {
      {"membrane 1k", [] { return make_membrane(1000); }},
      {"membrane 30k", [] { return make_membrane(30000); }},
      {"closed torus 30k", [] { return jittered_torus(150, 100, 3); }},
  };
  for (const auto& [name, make] : models) {
    const Mesh mesh = make();
    const Topology topology = build_topology(mesh);
    std::fprintf(stderr, "skew %s: %lld triangles\n", name.c_str(), static_cast<long long>(mesh.F.rows()));
    json row = measure("fair_skew " + name, [&](json& extra) {
      const FairSkewResult r = fair_skew(mesh, topology, {});
      extra["iterations"] = r.iterations;
      extra["solves"] = r.solves;
      extra["energy_ratio"] = r.ratio;
      extra["max_surface_dev_percent"] = 100.0 * r.max_surface_deviation / r.diagonal;
    });
    row["model"] = name;
    row["triangles"] = mesh.F.rows();
    row["closed"] = topology.boundary_loops.empty();
    rows.push_back(row);
  }
  return rows;
}

// Cluster assignment + canonical fits (the rationalize iteration's first two stages) at 1 and 2
// threads, same process, same state, rounds alternating between the two settings so that load from
// other processes falls on both alike; medians after one warm-up round each. CPU / wall says how
// many cores the process actually obtained: on a shared machine it bounds the speed-up.
json run_scaling(int approx_triangles, int rounds) {
  // With the kernel's autogroup scheduling, CPU is shared between sessions, not processes: on this
  // shared machine a process gets about one core however many threads it runs. For these few
  // seconds this process gets a session of its own at nice −10 (needs CAP_SYS_NICE; recorded), so
  // that what is measured is the code's scaling, not the other sessions' load.
  const bool own_session = setsid() >= 0;
  bool boosted = false;
  {
    std::ofstream autogroup("/proc/self/autogroup");
    autogroup << "-10";
    autogroup.flush();
    boosted = own_session && static_cast<bool>(autogroup) && setpriority(PRIO_PROCESS, 0, -10) == 0;
  }
  const Mesh mesh = make_membrane(approx_triangles);
  CongruenceClasses classes(true);
  classes.set_surface(mesh);
  classes.grow_to(16, 50);
  json out;
  out["triangles"] = mesh.F.rows();
  out["classes"] = classes.type_count();
  out["rounds"] = rounds;
  out["boosted"] = boosted;
  out["load_before"] = load_average();
  std::map<int, std::vector<double>> assign_s, refit_s, both_s, cpu_s;
  for (int round = 0; round <= rounds; ++round)
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      const double cpu0 = cpu_seconds();
      auto t = Clock::now();
      classes.set_surface(mesh);
      classes.assign();
      const double a = seconds_since(t);
      t = Clock::now();
      classes.refit(4);
      const double f = seconds_since(t);
      if (round == 0) continue;  // warm-up
      assign_s[threads].push_back(a);
      refit_s[threads].push_back(f);
      both_s[threads].push_back(a + f);
      cpu_s[threads].push_back(cpu_seconds() - cpu0);
    }
  for (int threads : {1, 2}) {
    json row;
    row["threads"] = threads;
    row["assignment_s"] = median(assign_s[threads]);
    row["canonical_fit_s"] = median(refit_s[threads]);
    row["total_s"] = median(both_s[threads]);
    row["min_total_s"] = *std::min_element(both_s[threads].begin(), both_s[threads].end());
    row["cpu_s"] = median(cpu_s[threads]);
    row["cores_obtained"] = median(cpu_s[threads]) / median(both_s[threads]);
    out["threads_" + std::to_string(threads)] = row;
    std::fprintf(stderr, "scaling %d thread(s): assignment %.4f s, fits %.4f s, %.2f cores obtained\n", threads,
                 median(assign_s[threads]), median(refit_s[threads]), row["cores_obtained"].get<double>());
  }
  out["load_after"] = load_average();
  out["speedup"] = median(both_s[1]) / median(both_s[2]);
  out["speedup_min"] = out["threads_1"]["min_total_s"].get<double>() / out["threads_2"]["min_total_s"].get<double>();
  out["speedup_assignment"] = median(assign_s[1]) / median(assign_s[2]);
  out["speedup_canonical_fit"] = median(refit_s[1]) / median(refit_s[2]);
  return out;
}

// Under callgrind with --instr-atstart=no: collect iterations 2…K only.
int run_profile(int approx_triangles, int iterations) {
  const Mesh mesh = make_membrane(approx_triangles);
  const Topology topology = build_topology(mesh);
  RationalizeOptions o;
  o.tolerance = {1e-9, true};
  o.mode = RationalizeMode::fixed;
  o.types = 16;
  o.max_types = 16;
  o.max_iterations = iterations;
  o.on_iteration = [iterations](const IterationStats& s) {
    const IterationTimings& t = s.timings;
    std::fprintf(stderr,
                 "iteration %d: %.3f s (assignment %.3f, fit %.3f, placement %.3f, closest %.3f, assembly %.3f, "
                 "factor %.3f, solve %.3f, %d CG steps), max joint %.6g\n",
                 s.iteration, s.seconds, t.assignment, t.canonical_fit, t.placement, t.closest_points, t.assembly,
                 t.factorisation, t.solve, s.solver_iterations, s.max_joint_dev);
    if (s.iteration == 1) CALLGRIND_START_INSTRUMENTATION;
    if (s.iteration == iterations) CALLGRIND_STOP_INSTRUMENTATION;
  };
  rationalize(mesh, topology, o);
  return 0;
}

// ---------------------------------------------------------------------------------------------
// The parent: one child per size and for skew and scaling, results gathered into JSON + Markdown.

std::string self_path() { return fs::read_symlink("/proc/self/exe").string(); }

struct ChildRun {
  std::optional<json> result;
  double wall_s = 0.0;
  long max_rss_kb = 0;  // the child's ru_maxrss (wait4)
  std::string failure;
};

ChildRun run_child(const std::vector<std::string>& arguments, double timeout_s) {
  ChildRun run;
  const fs::path result_file = fs::temp_directory_path() / ("tessella-scale-result-" + std::to_string(getpid()) + ".json");
  fs::remove(result_file);
  std::vector<std::string> args = {self_path()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  args.push_back("--result");
  args.push_back(result_file.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string shown;
  for (size_t i = 1; i < args.size(); ++i) shown += " " + args[i];
  std::fprintf(stderr, "\n== scale_table%s\n", shown.c_str());
  std::fflush(stderr);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    run.failure = "fork failed";
    return run;
  }
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (seconds_since(start) > timeout_s) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      run.failure = "timed out after " + std::to_string(static_cast<int>(timeout_s)) + " s";
      break;
    }
    usleep(100000);
  }
  run.wall_s = seconds_since(start);
  run.max_rss_kb = usage.ru_maxrss;
  if (run.failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    run.failure = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                      : "exit code " + std::to_string(WEXITSTATUS(status));
  if (run.failure.empty()) {
    std::ifstream in(result_file);
    run.result = json::parse(in);
  }
  fs::remove(result_file);
  return run;
}

const json* find_stage(const json& size, const std::string& name) {
  for (const json& s : size["stages"])
    if (s["stage"] == name) return &s;
  return nullptr;
}

std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string thousands(long long n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(i, ",");
  return s;
}

json evaluate_targets(const json& report) {
  json targets = json::array();
  auto size_nearest = [&](int n) -> const json* {
    const json* best = nullptr;
    for (const json& s : report["sizes"])
      if (s.contains("triangles")) {
        const double t = s["triangles"].get<double>();
        if (std::abs(t - n) <= 0.15 * n && (!best || std::abs(t - n) < std::abs((*best)["triangles"].get<double>() - n)))
          best = &s;
      }
    return best;
  };
  auto add = [&](const std::string& name, const std::string& target, std::optional<double> value, double limit,
                 bool below, const std::string& unit) {
    json t{{"target", name}, {"limit", target}};
    if (value) {
      t["measured"] = *value;
      t["unit"] = unit;
      t["met"] = below ? *value < limit : *value >= limit;
    } else {
      t["measured"] = nullptr;
      t["met"] = nullptr;
    }
    targets.push_back(t);
  };
  auto iteration_s = [&](int n) -> std::optional<double> {
    if (const json* s = size_nearest(n)) return (*s)["iteration"]["seconds"].get<double>();
    return std::nullopt;
  };
  add("one rationalize iteration, 2k triangles", "< 10 ms", iteration_s(2000), 0.010, true, "s");
  add("one rationalize iteration, 100k triangles", "< 0.5 s", iteration_s(100000), 0.5, true, "s");
  add("one rationalize iteration, 1M triangles", "< 5 s", iteration_s(1000000), 5.0, true, "s");
  std::optional<double> ratio;
  if (const json* s = size_nearest(100000)) ratio = (*s)["iteration"]["ratio_to_reference"].get<double>();
  add("iteration cost / Cholesky reference, 100k", "≤ 2×", ratio, 2.0 + 1e-12, true, "×");
  std::optional<double> full;
  if (const json* s = size_nearest(2000))
    if (const json* st = find_stage(*s, "rationalize to 0.05%"))
      full = (*st)["met"].get<bool>() ? (*st)["wall_s"].get<double>() : 1e9;
  add("2k-triangle rationalize to ε = 0.05 % (met)", "< 1 s", full, 1.0, true, "s");
  std::optional<double> speedup;
  if (report.contains("scaling") && report["scaling"].contains("speedup"))
    speedup = report["scaling"]["speedup"].get<double>();
  add("cluster assignment + canonical fits, 1 → 2 threads, 100k", "≥ 1.7×", speedup, 1.7, false, "×");
  std::optional<double> skew;
  if (report.contains("skew"))
    for (const json& r : report["skew"])
      if (r["closed"].get<bool>() && r.contains("wall_s")) skew = r["wall_s"].get<double>();
  add("skew fairing, 30k-triangle closed model", "< 5 s", skew, 5.0, true, "s");
  auto fabricate_s = [&](int n) -> std::optional<double> {
    if (const json* s = size_nearest(n))
      if (const json* st = find_stage(*s, "fabricate"))
        return st->contains("error") ? 1e9 : (*st)["wall_s"].get<double>();
    return std::nullopt;
  };
  add("fabricate with all exports, 100k panels", "< 5 s", fabricate_s(100000), 5.0, true, "s");
  add("fabricate with all exports, 1M panels", "< 60 s", fabricate_s(1000000), 60.0, true, "s");
  std::optional<double> kb;
  if (const json* s = size_nearest(1000000)) kb = (*s)["pipeline_peak_kb_per_triangle"].get<double>();
  add("peak memory per triangle, 1M", "< 2 KB", kb, 2.0, true, "KB");
  targets.push_back({{"target", "byte-identical outputs with --threads 1 and 2"},
                     {"limit", "identical"},
                     {"measured", "tests/cli/threads_determinism_test.cpp"},
                     {"met", nullptr}});
  return targets;
}

std::string markdown(const json& report) {
  std::ostringstream md;
  const json& m = report["machine"];
  md << "# Scale series (`bench/scale_table`)\n\n";
  md << "Form-found membrane (examples/membrane.h) per size, each size in a fresh process. Machine: "
     << m["cpu"].get<std::string>() << ", **" << m["cores"].get<int>() << " cores**, `--threads "
     << report["threads"].get<int>() << "` (" << (report["threads"].get<int>() == 0 ? "all cores" : "limited")
     << "), load average " << fmt("%.2f", m["load_before"].get<double>()) << " before and "
     << fmt("%.2f", m["load_after"].get<double>())
     << " after the run (other builds were sharing the machine when the load is above the core count); revision "
     << report["revision"].get<std::string>() << ". "
        "Wall and CPU time in seconds (CPU = user + system over all threads), peak = resident-set high-water "
        "mark during the stage alone.\n\n";

  md << "## Stages\n\n| triangles | stage | wall s | CPU s | peak RSS MB | notes |\n|---|---|---|---|---|---|\n";
  for (const json& s : report["sizes"]) {
    if (!s.contains("stages")) {
      md << "| " << thousands(s["requested_triangles"].get<long long>()) << " | — | — | — | — | "
         << s.value("failure", std::string("failed")) << " |\n";
      continue;
    }
    for (const json& st : s["stages"]) {
      std::string notes;
      if (st.value("skipped", false)) {
        md << "| " << thousands(s["triangles"].get<long long>()) << " | " << st["stage"].get<std::string>()
           << " | — | — | — | skipped: estimated " << fmt("%.0f", st["estimated_wall_s"].get<double>()) << " s |\n";
        continue;
      }
      if (st.contains("classes")) notes += std::to_string(st["classes"].get<int>()) + " classes";
      if (st.contains("met"))
        notes += std::string(st["met"].get<bool>() ? ", met" : ", not met") + " in " +
                 std::to_string(st["iterations"].get<int>()) + " iterations" +
                 (st["capped"].get<bool>() ? " (capped by the time budget)" : "") + ", max joint " +
                 fmt("%.4f", st["max_joint_dev_percent"].get<double>()) + " %";
      else if (st.contains("iterations"))
        notes += std::to_string(st["iterations"].get<int>()) + " iterations, includes setup";
      if (st.contains("exact_round_trip")) notes += st["exact_round_trip"].get<bool>() ? "exact round trip" : "NOT exact";
      if (st.contains("bytes")) notes += fmt("%.1f MB file", st["bytes"].get<double>() / 1048576.0);
      if (st.contains("package_bytes"))
        notes += std::to_string(st["panels"].get<int>()) + " panels, " +
                 fmt("%.1f MB written", st["package_bytes"].get<double>() / 1048576.0) +
                 fmt(", joint %.1f mm", st.value("joint_width_mm", 12.0));
      if (st.value("note", std::string()) == "own process") notes += " (own process)";
      if (st.contains("error")) notes += " FAILED: " + st["error"].get<std::string>();
      md << "| " << thousands(s["triangles"].get<long long>()) << " | " << st["stage"].get<std::string>() << " | "
         << fmt("%.3f", st["wall_s"].get<double>()) << " | " << fmt("%.3f", st["cpu_s"].get<double>()) << " | "
         << fmt("%.0f", st["peak_rss_mb"].get<double>()) << " | " << notes << " |\n";
    }
    md << "| " << thousands(s["triangles"].get<long long>()) << " | **pipeline peak** | | | **"
       << fmt("%.0f", s["pipeline_peak_rss_mb"].get<double>()) << "** | "
       << fmt("%.2f KB/triangle", s["pipeline_peak_kb_per_triangle"].get<double>()) << "; process "
       << fmt("%.0f s", s["process_wall_s"].get<double>()) << ", load average " << fmt("%.1f", s.value("load_before", -1.0))
       << " → " << fmt("%.1f", s.value("load_after", -1.0)) << " |\n";
  }

  md << "\n## One rationalize iteration vs one Cholesky factorisation + solve of the 3V × 3V system\n\n"
        "Fixed mode, 16 classes, mean (and fastest) of the iterations after the first (which includes setup), seconds; setup = oracle, Poisson pattern and grow_to 16. "
        "Reference: the coupled 3V × 3V matrix of the global solve (uniform Laplacian ⊗ I₃ + α/9 n nᵀ per "
        "face corner pair + β boundary + μ I) built in the bench, CHOLMOD supernodal LLᵀ, symbolic "
        "analysis excluded, median of repeats.\n\n"
        "| triangles | setup s | s/iteration | fastest | CPU s/iteration | assignment | canonical fit | placement | closest points | assembly | "
        "factorisation | solve | CG steps | reference fact. | reference solve | **ratio** | ref nnz(L) | ref GFlop | load average |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const json& s : report["sizes"]) {
    if (!s.contains("iteration")) continue;
    const json& it = s["iteration"];
    const json& ref = s["reference"];
    md << "| " << thousands(s["triangles"].get<long long>()) << " | " << fmt("%.2f", it["setup_s"].get<double>())
       << " | **" << fmt("%.4f", it["seconds"].get<double>()) << "** | " << fmt("%.4f", it["min_seconds"].get<double>())
       << " | " << (it.value("cpu_seconds", 0.0) > 0 ? fmt("%.4f", it["cpu_seconds"].get<double>()) : std::string("—")) << " |";
    for (const char* key : {"assignment", "canonical_fit", "placement", "closest_points", "assembly", "factorisation",
                            "solve"})
      md << " " << fmt("%.4f", it[key].get<double>()) << " |";
    md << " " << (it.contains("cg_steps") ? fmt("%.1f", it["cg_steps"].get<double>()) : std::string("—")) << " |";
    md << " " << fmt("%.4f", ref["factorise_s"].get<double>()) << " | " << fmt("%.4f", ref["solve_s"].get<double>())
       << " | **" << fmt("%.2f", it["ratio_to_reference"].get<double>()) << "×** | "
       << fmt("%.3g", ref["analysis"]["nnz_L"].get<double>()) << " | "
       << fmt("%.3g", ref["analysis"]["gflop"].get<double>()) << " | ";
    const json& load = s.contains("rationalize_rerun") ? s["rationalize_rerun"] : s;
    md << fmt("%.1f", load.value("load_before", -1.0)) << " → " << fmt("%.1f", load.value("load_after", -1.0)) << " |\n";
  }

  bool any_split = false;
  for (const json& s : report["sizes"]) any_split = any_split || s.contains("export_split");
  if (any_split) {
    md << "\n## Exports one writer at a time (the body of write_package_exports, outside the fabricate total)\n\n"
          "| triangles | writer | wall s | CPU s | peak RSS MB | notes |\n|---|---|---|---|---|---|\n";
    for (const json& s : report["sizes"])
      if (s.contains("export_split"))
        for (const json& st : s["export_split"])
          md << "| " << thousands(s["triangles"].get<long long>()) << " | " << st["stage"].get<std::string>().substr(2)
             << " | " << fmt("%.3f", st["wall_s"].get<double>()) << " | " << fmt("%.3f", st["cpu_s"].get<double>())
             << " | " << fmt("%.0f", st["peak_rss_mb"].get<double>()) << " | "
             << (st.contains("error") ? "FAILED: " + st["error"].get<std::string>() : std::string()) << " |\n";
  }
  if (report.contains("skew")) {
    md << "\n## Skew fairing (fair_skew, default options)\n\n| model | triangles | closed | wall s | CPU s | peak RSS MB | "
          "LM iterations | E_s after / before | load average |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const json& r : report["skew"])
      md << "| " << r["model"].get<std::string>() << " | " << thousands(r["triangles"].get<long long>()) << " | "
         << (r["closed"].get<bool>() ? "yes" : "no") << " | " << fmt("%.2f", r["wall_s"].get<double>()) << " | "
         << fmt("%.2f", r["cpu_s"].get<double>()) << " | " << fmt("%.0f", r["peak_rss_mb"].get<double>()) << " | "
         << r["iterations"].get<int>() << " | " << fmt("%.1f %%", 100.0 * r["energy_ratio"].get<double>()) << " | "
         << fmt("%.1f", r.value("load_before", -1.0)) << " → " << fmt("%.1f", r.value("load_after", -1.0)) << " |\n";
  }
  if (report.contains("scaling") && report["scaling"].contains("speedup")) {
    const json& sc = report["scaling"];
    md << "\n## Thread scaling: cluster assignment + canonical fits, "
       << thousands(sc["triangles"].get<long long>()) << " triangles, " << sc["classes"].get<int>()
       << " classes (median of " << sc["rounds"].get<int>()
       << " alternating rounds, " << (sc.value("boosted", false) ? "own session at nice −10" : "normal priority")
       << ", load average " << fmt("%.1f", sc["load_before"].get<double>()) << " → "
       << fmt("%.1f", sc["load_after"].get<double>())
       << ")\n\n| threads | assignment s | canonical fit s | total s | min total s | CPU s | cores obtained (CPU/wall) |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const char* key : {"threads_1", "threads_2"}) {
      const json& r = sc[key];
      md << "| " << r["threads"].get<int>() << " | " << fmt("%.4f", r["assignment_s"].get<double>()) << " | "
         << fmt("%.4f", r["canonical_fit_s"].get<double>()) << " | " << fmt("%.4f", r["total_s"].get<double>()) << " | "
         << fmt("%.4f", r["min_total_s"].get<double>()) << " | " << fmt("%.4f", r["cpu_s"].get<double>()) << " | "
         << fmt("%.2f", r["cores_obtained"].get<double>()) << " |\n";
    }
    md << "| speed-up | " << fmt("%.2f×", sc["speedup_assignment"].get<double>()) << " | "
       << fmt("%.2f×", sc["speedup_canonical_fit"].get<double>()) << " | **" << fmt("%.2f×", sc["speedup"].get<double>())
       << "** | " << fmt("%.2f×", sc["speedup_min"].get<double>()) << " | | |\n";
  }

  md << "\n## Issue 7 targets\n\n| target | limit | measured | met |\n|---|---|---|---|\n";
  for (const json& t : report["targets"]) {
    std::string measured = "not measured";
    if (t["measured"].is_number()) {
      const double v = t["measured"].get<double>();
      measured = v >= 1e8 ? "ε not met / failed" : fmt(v < 0.1 ? "%.4f" : "%.2f", v) + " " + t["unit"].get<std::string>();
    } else if (t["measured"].is_string()) {
      measured = "see " + t["measured"].get<std::string>();
    }
    md << "| " << t["target"].get<std::string>() << " | " << t["limit"].get<std::string>() << " | " << measured << " | "
       << (t["met"].is_boolean() ? (t["met"].get<bool>() ? "yes" : "**no**") : "—") << " |\n";
  }
  return md.str();
}

std::vector<int> parse_sizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) sizes.push_back(std::atoi(item.c_str()));
  return sizes;
}

void write_json_file(const std::string& path, const json& value) {
  std::ofstream out(path);
  out << value.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto value_of = [&](const std::string& flag, const std::string& fallback) {
    for (size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) return args[i + 1];
    return fallback;
  };
  auto has = [&](const std::string& flag) { return std::find(args.begin(), args.end(), flag) != args.end(); };

  ChildOptions child;
  child.threads = std::atoi(value_of("--threads", "0").c_str());
  child.iterations = std::atoi(value_of("--iterations", "0").c_str());
  child.full_max_size = std::atoi(value_of("--full-max-size", "11000").c_str());
  child.full_budget_s = std::atof(value_of("--full-budget", "120").c_str());
  child.cluster_budget_s = std::atof(value_of("--cluster-budget", "300").c_str());
  child.cluster16_estimate_s = std::atof(value_of("--cluster16-estimate", "0").c_str());
  child.split_exports_max = std::atoi(value_of("--split-exports-max", "100000").c_str());
  child.rationalize_only = has("--rationalize-only");
  std::unique_ptr<tbb::global_control> limit;
  if (child.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, child.threads);

  try {
    if (has("--profile")) return run_profile(std::atoi(value_of("--profile", "100000").c_str()), child.iterations);
    const std::string result_file = value_of("--result", "");
    if (has("--one")) {
      // If memory runs out, let the kernel pick this process, not someone's compiler.
      std::ofstream("/proc/self/oom_score_adj") << "1000";
      json out = run_one_size(std::atoi(value_of("--one", "1000").c_str()), child);
      out["threads"] = child.threads;
      out["max_concurrency"] = tbb::this_task_arena::max_concurrency();
      write_json_file(result_file, out);
      return 0;
    }
    if (has("--full")) {
      write_json_file(result_file, run_full_rationalize(std::atoi(value_of("--full", "100000").c_str()), child));
      return 0;
    }
    if (has("--skew")) {
      write_json_file(result_file, run_skew());
      return 0;
    }
    if (has("--scaling")) {
      write_json_file(result_file, run_scaling(std::atoi(value_of("--scaling", "100000").c_str()), 15));
      return 0;
    }

    // The parent.
    std::vector<int> sizes = parse_sizes(value_of("--sizes", "1000,2000,10000,100000,1000000"));
    const int max_size = std::atoi(value_of("--max-size", "0").c_str());
    if (max_size > 0) sizes.erase(std::remove_if(sizes.begin(), sizes.end(), [&](int n) { return n > max_size; }), sizes.end());
    const double timeout_s = std::atof(value_of("--child-timeout", "1800").c_str());
    const fs::path out_dir = value_of("--out", "bench/results");
    fs::create_directories(out_dir);

    json report;
    report["machine"] = {{"cpu", cpu_model()}, {"cores", core_count()}, {"load_before", load_average()}};
    report["threads"] = child.threads;
    report["revision"] = value_of("--revision", "unknown");
    std::fprintf(stderr, "scale_table: %d cores, --threads %d, load average %.2f\n", core_count(), child.threads,
                 load_average());
    std::vector<std::string> common = {"--threads",       std::to_string(child.threads),
                                             "--iterations",    std::to_string(child.iterations),
                                             "--full-max-size", std::to_string(child.full_max_size),
                                             "--full-budget",   std::to_string(child.full_budget_s),
                                             "--cluster-budget", std::to_string(child.cluster_budget_s),
                                             "--split-exports-max", std::to_string(child.split_exports_max)};
    if (child.rationalize_only) common.push_back("--rationalize-only");
    report["sizes"] = json::array();
    json previous_sizes = json::array();  // --update --rationalize-only: merged into, stage by stage
    // --update: keep the sizes, skew and scaling results of the last run that this one does not redo.
    if (has("--update") && fs::exists(out_dir / "scale.json")) {
      std::ifstream in(out_dir / "scale.json");
      const json previous = json::parse(in);
      for (const json& s : previous["sizes"])
        if (std::find(sizes.begin(), sizes.end(), s["requested_triangles"].get<int>()) == sizes.end())
          report["sizes"].push_back(s);
        else
          previous_sizes.push_back(s);
      if (has("--no-skew") && previous.contains("skew")) report["skew"] = previous["skew"];
      if (has("--no-scaling") && previous.contains("scaling")) report["scaling"] = previous["scaling"];
      report["revision"] = previous.value("revision", std::string("unknown")) + " / " + report["revision"].get<std::string>();
    }
    auto save = [&] {
      report["machine"]["load_after"] = load_average();
      report["targets"] = evaluate_targets(report);
      write_json_file((out_dir / "scale.json").string(), report);  // partial results survive a later failure
      std::ofstream((out_dir / "scale.md").string()) << markdown(report);
    };
    auto run_size = [&](int n) {
      std::vector<std::string> a = {"--one", std::to_string(n)};
      a.insert(a.end(), common.begin(), common.end());
      // grow_to 16 is linear in the faces per k-means round: extrapolate from the last size measured.
      double estimate = 0.0;
      for (const json& done : report["sizes"])
        if (done.contains("stages"))
          if (const json* c = find_stage(done, "cluster 16"); c && c->contains("wall_s"))
            estimate = (*c)["wall_s"].get<double>() * n / done["requested_triangles"].get<double>();
      a.push_back("--cluster16-estimate");
      a.push_back(std::to_string(estimate));
      const double load_before = load_average();
      ChildRun run = run_child(a, timeout_s);
      json size = run.result ? *run.result : json{{"requested_triangles", n}, {"failure", run.failure}};
      // Above --full-max-size the full rationalize runs in its own child; its row goes in after
      // the fixed run's (the pipeline peak of the size stays that of the --one child).
      if (run.result && !child.rationalize_only && size["triangles"].get<int>() > child.full_max_size) {
        ChildRun full = run_child({"--full", std::to_string(n), "--threads", std::to_string(child.threads),
                                   "--full-budget", std::to_string(child.full_budget_s)},
                                  timeout_s);
        json stage = full.result ? *full.result : json{{"stage", "rationalize to 0.05%"}, {"wall_s", full.wall_s}, {"cpu_s", 0.0},
                                                              {"peak_rss_mb", full.max_rss_kb / 1024.0}, {"error", full.failure}};
        stage["process_max_rss_mb"] = full.max_rss_kb / 1024.0;
        json& list = size["stages"];
        auto at = std::find_if(list.begin(), list.end(), [](const json& st) { return st["stage"] == "rationalize fixed"; });
        list.insert(at == list.end() ? list.end() : at + 1, stage);
      }
      size["load_before"] = load_before;
      size["load_after"] = load_average();
      size["process_wall_s"] = run.wall_s;
      size["process_max_rss_mb"] = run.max_rss_kb / 1024.0;
      // --rationalize-only --update: the new stages replace their namesakes in the last run's
      // entry for this size; the fabricate stages stay from that run (their load is noted).
      for (const json& old : previous_sizes)
        if (child.rationalize_only && run.result && old["requested_triangles"].get<int>() == n) {
          json merged = old;
          for (const json& stage : size["stages"]) {
            bool replaced = false;
            for (json& o : merged["stages"])
              if (o["stage"] == stage["stage"]) o = stage, replaced = true;
            if (!replaced) merged["stages"].push_back(stage);
          }
          for (const char* key : {"iteration", "reference"}) merged[key] = size[key];
          merged["rationalize_rerun"] = {{"load_before", load_before}, {"load_after", size["load_after"]},
                                         {"revision", report["revision"]}, {"process_max_rss_mb", size["process_max_rss_mb"]}};
          double peak = 0.0;
          for (const json& st : merged["stages"])
            if (st.contains("peak_rss_mb")) peak = std::max(peak, st["peak_rss_mb"].get<double>());
          merged["pipeline_peak_rss_mb"] = peak;
          merged["pipeline_peak_kb_per_triangle"] = peak * 1024.0 / merged["triangles"].get<double>();
          size = merged;
        }
      report["sizes"].push_back(size);
      std::sort(report["sizes"].begin(), report["sizes"].end(), [](const json& a, const json& b) {
        return a["requested_triangles"].get<int>() < b["requested_triangles"].get<int>();
      });
      save();
    };
    // Sizes up to 200k first, then skew and scaling, then the large sizes (which take longest).
    for (int n : sizes)
      if (n <= 200000) run_size(n);
    if (!has("--no-skew")) {
      const double load_before = load_average();
      ChildRun run = run_child({"--skew", "--threads", std::to_string(child.threads)}, timeout_s);
      report["skew"] = run.result ? *run.result : json::array();
      for (json& row : report["skew"]) {
        row["load_before"] = load_before;
        row["load_after"] = load_average();
      }
      if (!run.result) report["skew_failure"] = run.failure;
      save();
    }
    if (!has("--no-scaling")) {
      ChildRun run = run_child({"--scaling", value_of("--scaling-size", "100000")}, timeout_s);
      report["scaling"] = run.result ? *run.result : json{{"failure", run.failure}};
      save();
    }
    for (int n : sizes)
      if (n > 200000) run_size(n);
    save();
    const std::string md = markdown(report);
    std::fwrite(md.data(), 1, md.size(), stdout);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "scale_table: %s\n", error.what());
    return 3;
  }
}
