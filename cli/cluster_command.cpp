#include "cli/cluster_command.h"

#include <cstdio>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "package/cluster_run.h"
#include "package/write_run_output.h"
#include "core/errors.h"

namespace tessella {

ClusterSummary run_cluster(const ClusterCommandOptions& o) {
  check_output_folder(o.output, o.common.force);
  parse_tolerance_option("--tolerance", o.tolerance, parse_length_unit(o.common.units));  // before the input is read
  ThreadLimit threads(o.common.threads);
  const LoadedInput input = load_input(o.input, o.common);
  const ClusteredRun run = cluster_input(input, o.types, !o.no_mirror, o.tolerance);
  write_run_output(o.output, run.panels, run.record, o.common.force);
  return {.types = static_cast<int>(run.panels.types.size()),
          .summed_distance = run.summed_distance,
          .corner_mean = run.corners.mean,
          .corner_rms = run.corners.rms,
          .corner_max = run.corners.max,
          .max_joint_dev = run.joints.max,
          .diagonal = run.diagonal,
          .seconds = run.seconds};
}

void add_cluster_command(CLI::App& app) {
  auto o = std::make_shared<ClusterCommandOptions>();
  CLI::App* command = app.add_subcommand("cluster", "congruence classes of the faces, surface unchanged");
  add_source_and_output(*command, "INPUT", o->input, "input mesh", o->output, "run folder to write");
  add_count_option(*command, "--types", o->types, "number of classes", 1, std::numeric_limits<int>::max())->required();
  command->add_flag("--no-mirror", o->no_mirror, "panels keep their front face outward (no turning over)");
  command->add_option("--tolerance", o->tolerance, "ε recorded for the audit (3mm or 0.05%; a unit is required)")->capture_default_str();
  add_common_options(*command, o->common);
  command->callback([o] {
    const ClusterSummary s = run_cluster(*o);
    const double pct = 100.0 / s.diagonal;
    if (o->common.json) {
      nlohmann::ordered_json j = {{"command", "cluster"},       {"output", o->output},
                                  {"types", s.types},           {"summed_distance", s.summed_distance},
                                  {"corner_dev_mean", s.corner_mean}, {"corner_dev_rms", s.corner_rms},
                                  {"corner_dev_max", s.corner_max},   {"max_joint_dev", s.max_joint_dev},
                                  {"diagonal", s.diagonal},     {"seconds", s.seconds}};
      std::cout << j.dump() << '\n';
    }
    if (!o->common.quiet) {
      char line[512];
      std::snprintf(line, sizeof line,
                    "cluster: %d types, summed distance %.6g, corner deviation mean %.4g / RMS %.4g / max %.4g (%.4f%% / "
                    "%.4f%% / %.4f%% of diagonal), max joint deviation %.4g (%.4f%%), %.2f s -> %s",
                    s.types, s.summed_distance, s.corner_mean, s.corner_rms, s.corner_max, s.corner_mean * pct,
                    s.corner_rms * pct, s.corner_max * pct, s.max_joint_dev, s.max_joint_dev * pct, s.seconds,
                    o->output.c_str());
      std::cerr << line << '\n';
    }
  });
}

}  // namespace tessella
