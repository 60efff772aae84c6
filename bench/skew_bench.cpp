// Skew fairing (issue 4): speed benchmarks and the README results table.
//   skew_bench                       Google Benchmark runs (240-vertex patch, 30k-triangle closed
//   models) skew_bench --table [--bunny P]   the markdown table of bench/results/skew.md
//   (bench/skew-table)
// The table reproduces the seed's Chapter IV figures: final skew energy as a share of the initial
// on the algebraic patches (built-in examples, and the seed's own sampling: uniform random points
// with no clearance), the paraboloid with its four corners pinned, and closed models.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/topology.h"
#include "examples/examples.h"
#include "formats/read_mesh.h"
#include "optimize/fair_skew.h"
#include "optimize/internal/fair_reference.h"

using namespace tessella;

namespace {

// The scanned closed models kept in the repository (tests/data/SOURCES.md), relative to its root,
// where bench/skew-table runs.
constexpr const char* default_bunny = "tests/data/io/bunny_7k.off";
constexpr const char* default_kitten = "tests/data/models/kitten_genus1.ply";

// The seed's §H sampling (examples: algebraic_patch_draw); the built-in examples are this draw.
constexpr unsigned example_seed = 20110901;

// A closed torus (radii 5 and 2) of 2 · nu · nv triangles, its grid jittered by up to 0.3 of a cell
// in parameter space, so that neighbouring triangles differ as in a scanned model.
Mesh jittered_torus(int nu, int nv, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-0.3, 0.3);
  Mesh mesh;
  mesh.V.resize(nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * (i + unit(random)) / nu, v = 2 * M_PI * (j + unit(random)) / nv;
      mesh.V.row(i * nv + j) << (5.0 + 2.0 * std::cos(v)) * std::cos(u),
          (5.0 + 2.0 * std::cos(v)) * std::sin(u), 2.0 * std::sin(v);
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

// One step of Loop subdivision of a closed mesh (4× the triangles, Warren's weights).
Mesh loop_subdivide(const Mesh& mesh) {
  const Topology topology = build_topology(mesh);
  const int vertex_count = static_cast<int>(mesh.V.rows());
  Mesh result;
  result.V.resize(vertex_count + topology.edge_count(), 3);
  std::vector<Eigen::RowVector3d> neighbour_sum(vertex_count, Eigen::RowVector3d::Zero());
  for (int e = 0; e < topology.edge_count(); ++e) {
    const int a = topology.edges(e, 0), b = topology.edges(e, 1);
    neighbour_sum[a] += mesh.V.row(b);
    neighbour_sum[b] += mesh.V.row(a);
    Eigen::RowVector3d opposite = Eigen::RowVector3d::Zero();
    for (int side = 0; side < 2; ++side) {
      const int f = topology.edge_faces(e, side);
      for (int k = 0; k < 3; ++k)
        if (topology.face_edges(f, k) == e) opposite += mesh.V.row(mesh.F(f, (k + 2) % 3));
    }
    result.V.row(vertex_count + e) = 0.375 * (mesh.V.row(a) + mesh.V.row(b)) + 0.125 * opposite;
  }
  for (int v = 0; v < vertex_count; ++v) {
    const int n = topology.valence(v);
    const double beta = n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n);
    result.V.row(v) = (1.0 - n * beta) * mesh.V.row(v) + beta * neighbour_sum[v];
  }
  result.F.resize(4 * mesh.F.rows(), 3);
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    const int ab = vertex_count + topology.face_edges(f, 0),
              bc = vertex_count + topology.face_edges(f, 1),
              ca = vertex_count + topology.face_edges(f, 2);
    result.F.row(4 * f + 0) << a, ab, ca;
    result.F.row(4 * f + 1) << ab, b, bc;
    result.F.row(4 * f + 2) << ca, bc, c;
    result.F.row(4 * f + 3) << ab, bc, ca;
  }
  return result;
}

std::string bunny_path = default_bunny;
std::string only_rows;  // `--only TEXT`: table rows whose shape contains TEXT
std::vector<std::pair<std::string, double>> overrides;  // `--set key=value` on every row's options

void apply_overrides(FairSkewOptions& options) {
  for (const auto& [key, value] : overrides) {
    if (key == "alpha")
      options.alpha = value;
    else if (key == "beta")
      options.beta = value;
    else if (key == "max_iterations")
      options.max_iterations = static_cast<int>(value);
    else if (key == "max_solves")
      options.max_solves = static_cast<int>(value);
    else if (key == "solve_tolerance")
      options.solve_tolerance = value;
    else if (key == "function_tolerance")
      options.function_tolerance = value;
    else if (key == "face_turn_weight")
      options.face_turn_weight = value;
    else if (key == "max_cg_iterations")
      options.max_cg_iterations = static_cast<int>(value);
    else if (key == "surface_tolerance")
      options.surface_tolerance = -value;  // negative: share of the diagonal, resolved per mesh
    else if (key == "cholesky_vertex_limit")
      options.cholesky_vertex_limit = static_cast<int>(value);
    else
      std::fprintf(stderr, "skew_bench: unknown option %s\n", key.c_str());
  }
}

bool has_bunny() { return std::filesystem::is_regular_file(bunny_path); }
std::string kitten_path = default_kitten;  // a scanned closed genus-1 model of 25k triangles
bool has_kitten() { return std::filesystem::is_regular_file(kitten_path); }

const Mesh& cached(const std::string& name, const std::function<Mesh()>& make) {
  static std::map<std::string, Mesh> meshes;
  auto found = meshes.find(name);
  if (found == meshes.end()) found = meshes.emplace(name, make()).first;
  return found->second;
}

// The heights of the built-in patches (examples/algebraic_patches.cpp).
double bump(double u, double v) { return 3.0 * std::exp(-4.0 * (u * u + v * v)); }
double saddle(double u, double v) { return 2.0 + 2.0 * (u * u - v * v); }
double wavy(double u, double v) { return 1.0 + std::sin(M_PI * u) * std::cos(M_PI * v); }
double paraboloid(double u, double v) { return 2.5 * (u * u + v * v); }

struct Row {
  std::string shape;
  std::function<Mesh()> make;
  FairSkewOptions options;
  std::string pins = "—";
  std::string floor;  ///< the seed's figure, as a share of the initial energy
  bool reference = false;  ///< solved by Ceres (internal::fair_skew_reference)
};

std::vector<Row> table_rows() {
  std::vector<Row> rows;
  for (const char* name : {"bump", "saddle", "wavy"})
    rows.push_back({name, [name] { return make_example(name); }, {}, "—", "< 1 %"});
  rows.push_back({"paraboloid",
                  [] { return make_example("paraboloid"); },
                  {.pin_corners = true},
                  "4 corners",
                  "≤ 2.5 %"});
  for (SkewMapping mapping :
       {SkewMapping::reflection, SkewMapping::rotation, SkewMapping::parallelogram})
    rows.push_back({"bump", [] { return make_example("bump"); }, {.mapping = mapping}, "—", "—"});
  rows.push_back(
      {"bump", [] { return make_example("bump"); }, {.on_surface = true}, "on surface", "—"});
  rows.push_back({"bump", [] { return make_example("bump"); }, {}, "—", "< 1 %", true});
  rows.push_back({"torus", [] { return make_example("torus"); }, {}, "—", "≤ 18 %"});
  rows.push_back({"torus",
                  [] { return make_example("torus"); },
                  {.on_surface = true},
                  "on surface",
                  "≤ 18 %"});
  rows.push_back({"genus3", [] { return make_example("genus3"); }, {}, "—", "≤ 18 %"});
  rows.push_back(
      {"jittered torus 30k", [] { return jittered_torus(150, 100, 3); }, {}, "—", "≤ 18 %"});
  rows.push_back({"jittered torus 30k",
                  [] { return jittered_torus(150, 100, 3); },
                  {.on_surface = true},
                  "on surface",
                  "≤ 18 %"});
  if (has_kitten()) {
    rows.push_back({"kitten (25k)", [] { return read_mesh(kitten_path); }, {}, "—", "≤ 18 %"});
    rows.push_back({"kitten (25k)",
                    [] { return read_mesh(kitten_path); },
                    {.on_surface = true},
                    "on surface",
                    "≤ 18 %"});
  }
  if (has_bunny()) {
    rows.push_back({"bunny_7k", [] { return read_mesh(bunny_path); }, {}, "—", "≤ 18 %"});
    rows.push_back({"bunny_7k",
                    [] { return read_mesh(bunny_path); },
                    {.on_surface = true},
                    "on surface",
                    "≤ 18 %"});
    rows.push_back({"bunny_7k Loop ×1 (28k)",
                    [] { return loop_subdivide(read_mesh(bunny_path)); },
                    {},
                    "—",
                    "≤ 18 %"});
    rows.push_back({"bunny_7k Loop ×1 (28k)",
                    [] { return loop_subdivide(read_mesh(bunny_path)); },
                    {.on_surface = true},
                    "on surface",
                    "≤ 18 %"});
  }
  return rows;
}

const char* solver_name(FairLinearSolver solver) {
  switch (solver) {
    case FairLinearSolver::sparse_cholesky:
      return "Cholesky";
    case FairLinearSolver::conjugate_gradients:
      return "CG";
    case FairLinearSolver::automatic:
      break;
  }
  return "?";
}

const char* mapping_name(SkewMapping mapping) {
  switch (mapping) {
    case SkewMapping::min:
      return "min";
    case SkewMapping::reflection:
      return "reflection";
    case SkewMapping::rotation:
      return "rotation";
    case SkewMapping::parallelogram:
      return "parallelogram";
  }
  return "?";
}

// `--spread`: the ratio on the seed's sampling for random seeds 1..10 of each patch.
int print_spread() {
  const std::vector<std::pair<std::string, double (*)(double, double)>> shapes = {
      {"bump", bump}, {"saddle", saddle}, {"wavy", wavy}, {"paraboloid", paraboloid}};
  std::printf(
      "| shape | pins | ratio (%%), generator seeds 1..10 | median (%%) | built-in (%%) "
      "|\n|---|---|---|---|---|\n");
  for (const auto& [name, height] : shapes) {
    std::vector<double> ratios;
    std::string cells;
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const Mesh mesh = algebraic_patch_draw(name, seed);
      if (seed == 1) {
        const Mesh example = make_example(name);
        const Mesh same = algebraic_patch_draw(name, example_seed);
        if (!(example.F == same.F && example.V == same.V)) {
          std::fprintf(stderr, "skew_bench: algebraic_patch_draw does not reproduce example %s\n",
                       name.c_str());
          return 3;
        }
      }
      FairSkewOptions options{.pin_corners = name == "paraboloid"};
      apply_overrides(options);
      const FairSkewResult r = fair_skew(mesh, build_topology(mesh), options);
      ratios.push_back(100.0 * r.ratio);
      char cell[32];
      std::snprintf(cell, sizeof cell, "%s%.2f", seed == 1 ? "" : ", ", 100.0 * r.ratio);
      cells += cell;
    }
    std::sort(ratios.begin(), ratios.end());
    const Mesh example = make_example(name);
    FairSkewOptions options{.pin_corners = name == "paraboloid"};
    apply_overrides(options);
    const double example_ratio = fair_skew(example, build_topology(example), options).ratio;
    std::printf("| %s | %s | %s | %.2f | %.2f |\n", name.c_str(),
                name == "paraboloid" ? "4 corners" : "—", cells.c_str(),
                0.5 * (ratios[4] + ratios[5]), 100.0 * example_ratio);
    std::fflush(stdout);
  }
  return 0;
}

// `--draws N`: the issue-19 target measure. N draws per field (generator seeds 1..N) of the seed's
// sampling over bump, saddle and wavy with the default options: per field the median and worst
// ratio, the largest vertex deviation from the input over the draws (% of the diagonal) and the
// mean time per draw.
int print_draws(int draws) {
  const std::vector<std::pair<std::string, double (*)(double, double)>> shapes = {
      {"bump", bump}, {"saddle", saddle}, {"wavy", wavy}};
  std::printf(
      "| field | draws | median ratio (%%) | worst ratio (%%) | best ratio (%%) | worst draw (seed) | "
      "max surface dev (%% diag) | mean surface dev (%% diag) | tolerance met | mean iterations | "
      "mean seconds |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, height] : shapes) {
    std::vector<double> ratios;
    double max_dev = 0.0, mean_dev = 0.0, seconds = 0.0, iterations = 0.0, worst = -1.0;
    int worst_seed = 0, met = 0;
    for (int seed = 1; seed <= draws; ++seed) {
      const Mesh mesh = algebraic_patch_draw(name, static_cast<unsigned>(seed));
      FairSkewOptions options{.surface_tolerance = -0.02};  // `tessella fair`'s default, 2 %
      apply_overrides(options);
      if (options.surface_tolerance < 0) options.surface_tolerance *= -bounding_box_diagonal(mesh);
      const FairSkewResult r = fair_skew(mesh, build_topology(mesh), options);
      ratios.push_back(100.0 * r.ratio);
      if (100.0 * r.ratio > worst) worst = 100.0 * r.ratio, worst_seed = seed;
      max_dev = std::max(max_dev, 100.0 * r.max_surface_deviation / r.diagonal);
      mean_dev += 100.0 * r.mean_surface_deviation / r.diagonal / draws;
      seconds += r.seconds / draws;
      iterations += static_cast<double>(r.iterations) / draws;
      met += r.met_surface_tolerance ? 1 : 0;
      if (std::getenv("SKEW_BENCH_VERBOSE"))
        std::fprintf(stderr, "%s seed %d: ratio %.3f %% before %.4g after %.4g dev %.3f %% it %d\n",
                     name.c_str(), seed, 100.0 * r.ratio, r.energy_before, r.energy_after,
                     100.0 * r.max_surface_deviation / r.diagonal, r.iterations);
    }
    std::sort(ratios.begin(), ratios.end());
    const size_t n = ratios.size();
    const double median = n % 2 ? ratios[n / 2] : 0.5 * (ratios[n / 2 - 1] + ratios[n / 2]);
    std::printf("| %s | %d | %.3f | %.3f | %.3f | %d | %.3f | %.4f | %d/%d | %.1f | %.3f |\n",
                name.c_str(), draws, median, ratios.back(), ratios.front(), worst_seed, max_dev,
                mean_dev, met, draws, iterations, seconds);
    std::fflush(stdout);
  }
  return 0;
}

// `--where`: where the final skew energy of the built-in patches lies — on edges touching the
// boundary, and on interior edges by whether an endpoint has a valence other than 6.
int print_where() {
  std::printf("| shape | boundary-touching edges (%% of energy) | interior, an endpoint valence ≠ 6 "
              "(%%) | interior, both valence 6 (%%) |\n|---|---|---|---|\n");
  for (const char* name : {"bump", "saddle", "wavy", "paraboloid"}) {
    const Mesh mesh = make_example(name);
    const Topology topology = build_topology(mesh);
    FairSkewOptions options{.pin_corners = std::string(name) == "paraboloid"};
    apply_overrides(options);
    const FairSkewResult r = fair_skew(mesh, topology, options);
    const SkewEnergyResult e = skew_energy(r.surface, topology);
    double shares[3] = {0, 0, 0};
    for (int k = 0; k < topology.edge_count(); ++k) {
      const int a = topology.edges(k, 0), b = topology.edges(k, 1);
      const int kind = topology.is_boundary_vertex(a) || topology.is_boundary_vertex(b) ? 0
                       : topology.valence(a) != 6 || topology.valence(b) != 6          ? 1
                                                                                        : 2;
      shares[kind] += e.edge_error(k);
    }
    std::printf("| %s | %.1f | %.1f | %.1f |\n", name, 100 * shares[0] / e.total,
                100 * shares[1] / e.total, 100 * shares[2] / e.total);
  }
  return 0;
}

// `--sweep`: CG iterations per step against time and ratio on the two 30k-triangle closed models.
int print_sweep() {
  std::printf(
      "| shape | CG iterations | LM iterations | ratio (%%) | seconds | CPU s "
      "|\n|---|---|---|---|---|---|\n");
  for (const Row& row : table_rows()) {
    if (row.shape.find("30k") == std::string::npos && row.shape.find("28k") == std::string::npos)
      continue;
    if (row.options.on_surface) continue;
    const Mesh mesh = row.make();
    const Topology topology = build_topology(mesh);
    for (int cg : {4, 6, 10, 20}) {
      FairSkewOptions options = row.options;
      options.max_cg_iterations = cg;
      const std::clock_t cpu_start = std::clock();
      const FairSkewResult r = fair_skew(mesh, topology, options);
      std::printf("| %s | %d | %d | %.2f | %.2f | %.2f |\n", row.shape.c_str(), cg, r.iterations,
                  100.0 * r.ratio, r.seconds,
                  static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
      std::fflush(stdout);
    }
  }
  return 0;
}

int print_table() {
  std::printf(
      "| shape | vertices | triangles | mapping | pins | energy before | energy after | ratio (%%) "
      "| seed | "
      "max surface dev (%% diag) | mean surface dev (%% diag) | iterations | solver | seconds | "
      "CPU s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : table_rows()) {
    if (row.shape.find(only_rows) == std::string::npos) continue;
    const Mesh mesh = row.make();
    const Topology topology = build_topology(mesh);
    FairSkewOptions options = row.options;
    apply_overrides(options);
    if (options.surface_tolerance < 0) options.surface_tolerance *= -bounding_box_diagonal(mesh);
    const std::clock_t cpu_start = std::clock();
    const FairSkewResult r = row.reference ? internal::fair_skew_reference(mesh, topology, options)
                                           : fair_skew(mesh, topology, options);
    const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    std::printf(
        "| %s | %d | %d | %s | %s | %.4g | %.4g | %.2f | %s | %.3f | %.4f | %d | %s | %.2f | %.2f "
        "|\n",
        row.shape.c_str(), static_cast<int>(mesh.V.rows()), static_cast<int>(mesh.F.rows()),
        mapping_name(row.options.mapping), row.pins.c_str(), r.energy_before, r.energy_after,
        100.0 * r.ratio, row.floor.c_str(), 100.0 * r.max_surface_deviation / r.diagonal,
        100.0 * r.mean_surface_deviation / r.diagonal, r.iterations,
        row.reference ? "Ceres Cholesky" : solver_name(r.linear_solver),
        r.seconds, cpu_seconds);
    std::fflush(stdout);
  }
  return 0;
}

void fair_benchmark(benchmark::State& state, const Mesh& mesh, const FairSkewOptions& options) {
  const Topology topology = build_topology(mesh);
  FairSkewResult result;
  for (auto _ : state) {
    result = fair_skew(mesh, topology, options);
    benchmark::DoNotOptimize(result.surface.V.data());
  }
  state.counters["vertices"] = static_cast<double>(mesh.V.rows());
  state.counters["triangles"] = static_cast<double>(mesh.F.rows());
  state.counters["ratio_percent"] = 100.0 * result.ratio;
  state.counters["iterations"] = result.iterations;
}

void patch_240(benchmark::State& state) {
  fair_benchmark(state, cached("bump", [] { return make_example("bump"); }), {});
}
void patch_240_on_surface(benchmark::State& state) {
  fair_benchmark(state, cached("bump", [] { return make_example("bump"); }), {.on_surface = true});
}
void torus_30k(benchmark::State& state) {
  fair_benchmark(state, cached("torus30k", [] { return jittered_torus(150, 100, 3); }), {});
}
void bunny_28k(benchmark::State& state) {
  if (!has_bunny()) {
    state.SkipWithError("bunny_7k.off not found");
    for (auto _ : state) {
    }
    return;
  }
  fair_benchmark(state, cached("bunny28k", [] { return loop_subdivide(read_mesh(bunny_path)); }),
                 {});
}

BENCHMARK(patch_240)->Unit(benchmark::kMillisecond);
BENCHMARK(patch_240_on_surface)->Unit(benchmark::kMillisecond);
BENCHMARK(torus_30k)->Unit(benchmark::kMillisecond)->Iterations(1);
void kitten_25k(benchmark::State& state) {
  if (!has_kitten()) {
    state.SkipWithError("kitten_genus1.ply not found");
    for (auto _ : state) {
    }
    return;
  }
  fair_benchmark(state, cached("kitten", [] { return read_mesh(kitten_path); }), {});
}

BENCHMARK(kitten_25k)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(bunny_28k)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  bool table = false, spread = false;
  int draws = 0;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--table")
      table = true;
    else if (arg == "--sweep")
      return print_sweep();
    else if (arg == "--spread")
      spread = true;
    else if (arg == "--draws" && i + 1 < argc)
      draws = std::stoi(argv[++i]);
    else if (arg == "--where")
      return print_where();
    else if (arg == "--bunny" && i + 1 < argc)
      bunny_path = argv[++i];
    else if (arg == "--kitten" && i + 1 < argc)
      kitten_path = argv[++i];
    else if (arg == "--only" && i + 1 < argc)
      only_rows = argv[++i];
    else if (arg == "--set" && i + 1 < argc) {
      const std::string assignment = argv[++i];
      const size_t equals = assignment.find('=');
      if (equals == std::string::npos) return 2;
      overrides.emplace_back(assignment.substr(0, equals),
                             std::stod(assignment.substr(equals + 1)));
    } else
      rest.push_back(argv[i]);
  }
  if (draws > 0) return print_draws(draws);
  if (spread) return print_spread();
  if (table) return print_table();
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
