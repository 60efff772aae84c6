#include "cli/sweep_command.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/rationalize_command.h"
#include "cli/run_child.h"
#include "cli/signal_cleanup.h"
#include "core/errors.h"
#include "optimize/thread_limit.h"
#include "package/setting_ranges.h"
#include "package/sweep_record.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// "variant-03 (--tolerance 3mm, --surface-tolerance 50mm): met, 31 types (12 unique), …".
std::string outcome_line(const SweepGrid& grid, const SweepVariant& v, const VariantOutcome& o, bool resumed) {
  std::string values;
  for (size_t a = 0; a < grid.axes.size(); ++a) values += (a ? ", " : "") + grid.axes[a].flag + " " + v.values[a];
  std::string line = "sweep: " + v.name + " (" + values + "): " + o.status;
  if (o.has_figures) {
    char figures[200];
    std::snprintf(figures, sizeof figures, ", %d types (%d unique panels), max joint %.3g mm, surface dev %.4g mm, %.1f s",
                  o.types, o.unique_panels, o.max_joint_dev_mm, o.surface_dev_max_mm, o.seconds);
    line += figures;
    if (o.stock_sheets) line += ", " + std::to_string(*o.stock_sheets) + " stock sheets";
  }
  if (!o.message.empty()) line += " — " + o.message;
  return line + (resumed ? " (kept from the last sweep)" : "");
}

// One variant in its own process: the outcome it prints, or a failure saying how it ended; none
// when the sweep is being stopped (the variant is not run, not failed). A worker that ends without
// its outcome after its run folder was put in place (a stop signal between the two) has finished:
// the folder is read back, as a resumed sweep would.
std::optional<VariantOutcome> run_in_worker(const SweepResult& sweep, int index, const SweepCommandOptions& o,
                                            int threads) {
  std::vector<std::string> arguments = {"sweep-variant", "--spec", sweep_spec_json(sweep.grid.spec), "--index",
                                        std::to_string(index), "--threads", std::to_string(threads), "-o", o.output};
  if (o.common.force) arguments.push_back("--force");
  const ChildOutput child = run_this_executable(arguments);
  const SweepVariant& v = sweep.grid.variants[index];
  try {
    if (child.signal == 0 && child.exit_code == 0) return variant_outcome_from_json(child.out);
  } catch (const InvalidInput&) {
  }
  if (std::optional<VariantOutcome> finished = finished_sweep_variant(sweep.grid, index, o.output, sweep.input_sha256))
    return finished;
  if (child.signal != 0 && stop_signal_taken()) return std::nullopt;
  if (child.signal != 0)
    return failed_variant(v, "its worker process ended by signal " + std::to_string(child.signal) + " (" +
                                 strsignal(child.signal) + ")");
  return failed_variant(v, "its worker process exited with code " + std::to_string(child.exit_code));
}

struct SweepProgress {
  std::mutex mutex;  ///< guards next, the outcomes and the record
  size_t next = 0;   ///< into the pending variants
};

void run_pending(SweepResult& result, const SweepCommandOptions& o, const std::vector<int>& pending) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : cores, static_cast<int>(pending.size())));
  const int threads = o.common.threads > 0 ? o.common.threads : std::max(1, cores / jobs);
  SweepProgress progress;
  const auto work = [&] {
    while (true) {
      int index = -1;
      {
        const std::lock_guard<std::mutex> lock(progress.mutex);
        if (progress.next == pending.size() || stop_signal_taken()) return;
        index = pending[progress.next++];
      }
      const StopDeferral hold;  // a variant that finishes as the sweep stops is still recorded
      const std::optional<VariantOutcome> outcome = run_in_worker(result, index, o, threads);
      if (!outcome) return;  // stopped: not run
      const std::lock_guard<std::mutex> lock(progress.mutex);
      result.outcomes[index] = outcome;
      write_sweep_record(o.output, result.grid, result.outcomes, result.input_sha256);
      report(o.common, outcome_line(result.grid, result.grid.variants[index], *outcome, false));
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(work);
  for (std::thread& worker : workers) worker.join();
  if (stop_signal_taken()) wait_for_the_stop();  // the signal thread ends the sweep by the signal
}

}  // namespace

SweepResult run_sweep(const SweepCommandOptions& o) {
  SweepSpec spec = o.spec;
  spec.load = {o.common.units, o.common.triangulate, o.common.weld, o.common.seam_gap_mm, o.common.max_faces};
  SweepResult result{sweep_grid(spec), {}, 0, ""};
  check_sweep_output(result.grid, o.output, o.common.force);
  // A bad input is refused before any run; its warnings are said once.
  result.input_sha256 = load_input(spec.input, o.common).sha256;
  std::error_code error;
  fs::create_directories(o.output, error);
  if (error) throw IoError(o.output + ": cannot create the sweep folder (" + error.message() + ")");
  result.outcomes.resize(result.grid.variants.size());
  std::vector<int> pending;
  for (const SweepVariant& v : result.grid.variants) {
    result.outcomes[v.index] = finished_sweep_variant(result.grid, v.index, o.output, result.input_sha256);
    if (!result.outcomes[v.index]) {
      pending.push_back(v.index);
      continue;
    }
    ++result.resumed;
    report(o.common, outcome_line(result.grid, v, *result.outcomes[v.index], true));
  }
  write_sweep_record(o.output, result.grid, result.outcomes, result.input_sha256);
  if (!pending.empty()) run_pending(result, o, pending);
  return result;
}

int sweep_exit_code(const SweepResult& result) {
  for (const std::optional<VariantOutcome>& o : result.outcomes)
    if (!o || o->status != "met") return 1;
  return 0;
}

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep", "rationalize a grid of variants (list-valued options) side by side: SWEEP/variant-NN, sweep.json, sweep.html");
  command->add_option("INPUT", o->spec.input, "mesh file: .obj, .off, .ply, .stl, .gltf or .glb")->required();
  command->add_option("-o,--output", o->output, "sweep folder to write (a rerun keeps whole variants)")->required();
  RationalizeSettings& base = o->spec.base;
  command->add_option("--tolerance", o->spec.tolerance, "ε values, e.g. 2mm,3mm,4mm (default: 3mm)");
  command->add_option("--surface-tolerance", o->spec.surface_tolerance, "surface tolerances, e.g. 20mm,50mm,none (default: 50mm)");
  command->add_option("--remesh", o->spec.remesh, "layouts: architect (the input's own) and remesh edges, e.g. architect,1.5m,1.8m");
  command->add_option("--types", o->spec.types, "with --mode fixed: class counts, e.g. 8,16,32");
  command->add_option("--joint", o->spec.joint, "joint widths, e.g. 10mm,12mm: each variant's parts nested for its glass order");
  command->add_option("--mode", base.mode, "incremental or fixed (every variant)")->check(CLI::IsMember({"incremental", "fixed"}));
  add_count_option(*command, "--max-types", base.max_types, "never more classes than this (default: a quarter of the panels, at least 64)",
                   rationalize_range::max_types.min, rationalize_range::max_types.max);
  add_count_option(*command, "--max-iterations", base.max_iterations, "iteration cap of every variant",
                   rationalize_range::max_iterations.min, rationalize_range::max_iterations.max)
      ->capture_default_str();
  add_number_option(*command, "--custom-share", base.custom_share, "share of panels that may stay unique (0–1)",
                    rationalize_range::custom_share);
  command->add_flag("--no-mirror", base.no_mirror, "panels keep their front face outward");
  command->add_flag("!--no-compare", base.compare_layouts, "with --remesh: skip rationalizing the architect's layout beside each");
  add_count_option(*command, "--jobs", o->jobs, "variants run at a time, each in its own process (0: one per core); the cores are shared out among them unless --threads says", 0, 1024)
      ->capture_default_str();
  add_common_options(*command, o->common);
  command->callback([o] {
    const SweepResult result = run_sweep(*o);
    command_exit_code() = sweep_exit_code(result);
    if (o->common.json) std::cout << std::ifstream(fs::path(o->output) / kSweepRecordName).rdbuf();
    if (!o->common.quiet) {
      const std::vector<bool> front = pareto_front(result.outcomes);
      std::cerr << "sweep: " << result.outcomes.size() << " variants (" << result.resumed << " kept), "
                << std::count(front.begin(), front.end(), true) << " on the trade-off front -> "
                << (fs::path(o->output) / kSweepReportName).string() << '\n';
    }
  });
}

// The worker of one variant: what `tessella sweep` starts in a process of its own.
void add_sweep_variant_command(CLI::App& app) {
  auto spec = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto index = std::make_shared<int>(0), threads = std::make_shared<int>(0);
  auto force = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("sweep-variant", "");  // hidden: run by tessella sweep
  command->group("");
  command->add_option("--spec", *spec)->required();
  command->add_option("--index", *index)->required();
  command->add_option("--threads", *threads);
  command->add_option("-o", *output)->required();
  command->add_flag("--force", *force);
  command->callback([spec, output, index, threads, force] {
    const SweepGrid grid = sweep_grid(sweep_spec_from_json(*spec));
    if (*index < 0 || *index >= static_cast<int>(grid.variants.size()))
      throw InvalidInput("sweep-variant: --index " + std::to_string(*index) + " is not a variant of the grid");
    ThreadLimit limit(*threads);
    std::cout << variant_outcome_json(run_sweep_variant(grid, *index, *output, {}, *force)) << '\n';
  });
}

}  // namespace tessella
