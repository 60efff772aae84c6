#include "cli/cluster_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "package/write_run_output.h"
#include "core/errors.h"
#include "core/weld_vertices.h"
#include "optimize/place_panels.h"

namespace tessella {

ClusterSummary run_cluster(const ClusterCommandOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  check_output_folder(o.output);
  const LengthUnit units = parse_length_unit(o.common.units);
  const Tolerance tolerance = parse_tolerance_option("--tolerance", o.tolerance, units);
  ThreadLimit threads(o.common.threads);
  const LoadedInput input = load_input(o.input, o.common);
  if (o.types < 1 || o.types > input.mesh.F.rows())
    throw InvalidInput(o.input + ": --types " + std::to_string(o.types) + " must be between 1 and the face count " +
                       std::to_string(input.mesh.F.rows()));

  const ClusterResult clusters =
      cluster_triangles(input.mesh, {.types = o.types, .allow_mirror = !o.no_mirror, .max_kmeans_iterations = 50});
  const Panelization panels = place_panels(input.mesh, clusters);
  const JointDeviations joints = joint_deviations(panels, input.topology);
  const CornerDeviations corners = corner_deviations(panels);

  ClusterSummary summary;
  summary.types = static_cast<int>(clusters.types.size());
  summary.summed_distance = clusters.total_distance;
  summary.corner_mean = corners.mean;
  summary.corner_rms = corners.rms;
  summary.corner_max = corners.max;
  summary.max_joint_dev = joints.max;
  summary.diagonal = used_bounding_box_diagonal(input.mesh);

  nlohmann::ordered_json options_json = {{"command", "cluster"}, {"types", o.types}, {"allow_mirror", !o.no_mirror},
                                         {"tolerance", o.tolerance}, {"units", o.common.units}};
  RunRecord info = make_run_info(input, options_json.dump(), tolerance);
  info.met_tolerance = joints.max <= tolerance.absolute(summary.diagonal);
  info.iterations = 0;
  info.history.push_back({0, summary.types, joints.max, joints.mean, summary.summed_distance, 0.0});
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.seconds_total = summary.seconds;
  info.max_joint_dev = joints.max;  // history entry 0 (result_iteration 0) is the clustering itself
  info.mean_joint_dev = joints.mean;
  write_run_output(o.output, panels, info);
  return summary;
}

void add_cluster_command(CLI::App& app) {
  auto o = std::make_shared<ClusterCommandOptions>();
  CLI::App* command = app.add_subcommand("cluster", "congruence classes of the faces, surface unchanged");
  command->add_option("INPUT", o->input, "input mesh")->required();
  add_count_option(*command, "--types", o->types, "number of classes", 1, std::numeric_limits<int>::max())->required();
  command->add_flag("--no-mirror", o->no_mirror, "panels keep their front face outward (no turning over)");
  command->add_option("--tolerance", o->tolerance, "ε recorded for the audit (3mm or 0.05%; a unit is required)")->capture_default_str();
  command->add_option("-o,--output", o->output, "run folder to write")->required();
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
