// Prints the README's rationalize results table: one row per built-in example and tolerance,
// compared with the seed's Table II. Usage: rationalize_table [NAME:TOLERANCE%:MAX_TYPES ...]
// (default: the rows of the README; each incremental row is also run without merging classes, the
// "growth alone" column). Also `--fig26 NAME TYPES` compares incremental and fixed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/topology.h"
#include "examples/examples.h"
#include "examples/membrane.h"
#include "optimize/rationalize.h"

using namespace tessella;

namespace {

struct Row {
  std::string shape;
  double tolerance_percent;
  int max_types;
  std::string mode = "incremental";
  int types = 1;
  double custom_share = 0.0;
  double surface_percent = 0.0;  ///< surface tolerance, % of the diagonal; 0: none (the surface is free)
};

void print_header() {
  std::printf("| shape | triangles | ε (%% diag) | surface tol (%% diag) | mode | classes | growth alone | custom | mean corner dev (%%) | RMS corner dev (%%) | max joint dev (%%) | surface dev max (%%) | met | iterations | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void run_row(const Row& row) {
  const Mesh mesh = make_example(row.shape);
  const Topology topology = build_topology(mesh);
  RationalizeOptions options;
  options.tolerance = {row.tolerance_percent / 100.0, true};
  options.max_types = row.max_types;
  options.types = row.types;
  options.custom_share = row.custom_share;
  options.surface_tolerance = {row.surface_percent / 100.0, true};
  options.mode = row.mode == "fixed" ? RationalizeMode::fixed : RationalizeMode::incremental;
  // bench/results/rationalize.md was recorded at the library's former iteration cap (genus3 held
  // to 0.1 % ends there); the library's default is now the front ends' 10000.
  options.max_iterations = 2000;
  if (const char* weights = std::getenv("TESSELLA_WEIGHTS"))
    options.gradient_weights = std::string(weights) == "cotangent" ? GradientWeights::cotangent : GradientWeights::uniform;
  if (const char* a = std::getenv("TESSELLA_ALPHA")) options.alpha = std::atof(a);
  if (const char* b = std::getenv("TESSELLA_BETA")) options.beta = std::atof(b);
  if (const char* s = std::getenv("TESSELLA_STALL")) options.stall_iterations = std::atoi(s);
  if (const char* f = std::getenv("TESSELLA_FAIRNESS")) options.fairness = std::atof(f);
  if (std::getenv("TESSELLA_TRACE"))
    options.on_iteration = [](const IterationStats& s) {
      std::fprintf(stderr, "it %d types %d max %.6g mean %.6g E %.6g %.4fs\n", s.iteration, s.types, s.max_joint_dev,
                   s.mean_joint_dev, s.energy, s.seconds);
    };
  const RationalizeResult r = rationalize(mesh, topology, options);
  // The same run without merging classes once ε is met: what growth alone needs.
  std::string grown = "—";
  if (options.mode == RationalizeMode::incremental) {
    options.merge_types = false;
    options.on_iteration = nullptr;
    const RationalizeResult g = rationalize(mesh, topology, options);
    grown = std::to_string(g.class_types) + (g.met_tolerance ? "" : " (not met)");
  }
  const double pct = 100.0 / r.diagonal;
  char surface[32] = "none";
  if (row.surface_percent > 0) std::snprintf(surface, sizeof surface, "%.3f", row.surface_percent);
  std::printf("| %s | %d | %.3f | %s | %s | %d | %s | %d | %.4f | %.4f | %.4f | %.4f | %s | %d | %.2f |\n", row.shape.c_str(),
              static_cast<int>(mesh.F.rows()), row.tolerance_percent, surface, row.mode.c_str(), r.class_types, grown.c_str(), r.custom_panels,
              r.corner_dev.mean * pct, r.corner_dev.rms * pct, r.max_joint_dev * pct, r.surface_dev_max * pct,
              r.met_tolerance ? "yes" : "no", r.iterations, r.seconds_total);
  std::fflush(stdout);
}

}  // namespace

// `--iteration-cost N`: mean per-iteration timings of 10 iterations on a form-found membrane of
// about N triangles (fixed mode, 16 classes), split by stage.
int iteration_cost(int triangles) {
  const Mesh mesh = make_membrane(triangles);
  const Topology topology = build_topology(mesh);
  std::vector<IterationStats> history;
  RationalizeOptions options;
  options.tolerance = {1e-9, true};
  options.mode = RationalizeMode::fixed;
  options.types = 16;
  options.max_types = 16;
  options.max_iterations = 11;
  const auto start = std::chrono::steady_clock::now();
  const RationalizeResult r = rationalize(mesh, topology, options);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  IterationTimings mean;
  double seconds = 0;
  int n = 0;
  for (const IterationStats& s : r.history) {
    if (s.iteration == 1) continue;  // the first iteration includes the symbolic analysis
    ++n;
    seconds += s.seconds;
    mean.assignment += s.timings.assignment;
    mean.canonical_fit += s.timings.canonical_fit;
    mean.placement += s.timings.placement;
    mean.closest_points += s.timings.closest_points;
    mean.assembly += s.timings.assembly;
    mean.factorisation += s.timings.factorisation;
    mean.solve += s.timings.solve;
  }
  std::printf("| %d | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n", static_cast<int>(mesh.F.rows()),
              seconds / n, mean.assignment / n, mean.canonical_fit / n, mean.placement / n, mean.closest_points / n,
              mean.assembly / n, mean.factorisation / n, mean.solve / n, total);
  return 0;
}

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--iteration-cost") {
    std::printf("| triangles | s/iteration | assignment | canonical fit | placement | closest points | assembly | factorisation | solve | total s (11 it. + setup) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 2; i < argc; ++i) iteration_cost(std::atoi(argv[i]));
    return 0;
  }
  std::vector<Row> rows;
  for (int i = 1; i < argc; ++i) {
    std::string spec = argv[i];
    Row row;
    const auto a = spec.find(':'), b = spec.find(':', a + 1);
    row.shape = spec.substr(0, a);
    row.tolerance_percent = std::atof(spec.substr(a + 1, b - a - 1).c_str());
    row.max_types = std::atoi(spec.substr(b + 1).c_str());
    const auto c = spec.find(':', b + 1);
    if (c != std::string::npos) {
      row.mode = spec.substr(c + 1, 5) == "fixed" ? "fixed" : "incremental";
      row.types = row.mode == "fixed" ? row.max_types : 1;
      const auto d = spec.find(':', c + 1);  // NAME:ε%:MAX:MODE:SURFACE%
      if (d != std::string::npos) row.surface_percent = std::atof(spec.substr(d + 1).c_str());
    }
    rows.push_back(row);
  }
  if (rows.empty())
    rows = {{"dome", 0.1, 6},       {"dome", 0.1, 64},     {"dome", 0.05, 64},   {"membrane", 0.1, 64},
            {"membrane", 0.05, 64}, {"genus3", 0.2, 64},   {"genus3", 0.1, 64},  {"torus", 0.1, 64},
            {"hypar", 0.05, 64},    {"membrane", 0.05, 10, "fixed", 10},
            // The same shapes with the surface held to 0.1 % of the diagonal (32 mm on the membrane).
            {"dome", 0.05, 200, "incremental", 1, 0.0, 0.1}, {"membrane", 0.05, 200, "incremental", 1, 0.0, 0.1},
            {"genus3", 0.1, 200, "incremental", 1, 0.0, 0.1}, {"torus", 0.1, 200, "incremental", 1, 0.0, 0.1},
            {"hypar", 0.05, 200, "incremental", 1, 0.0, 0.1}};
  print_header();
  for (const Row& row : rows) run_row(row);
}
