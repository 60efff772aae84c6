#include "package/cluster_run.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/weld_vertices.h"
#include "optimize/cluster_triangles.h"

namespace tessella {

ClusteredRun cluster_input(const LoadedInput& input, int types, bool allow_mirror, const std::string& tolerance_text,
                           const std::string& label_given) {
  const auto start = std::chrono::steady_clock::now();
  const std::string label = label_given.empty() ? input.path : label_given;
  const Tolerance tolerance = parse_tolerance_option("--tolerance", tolerance_text, input.units);
  if (types < 1 || types > input.mesh.F.rows())
    throw InvalidInput(label + ": --types " + std::to_string(types) + " must be between 1 and the face count " +
                       std::to_string(input.mesh.F.rows()));
  ClusteredRun run;
  const ClusterResult clusters =
      cluster_triangles(input.mesh, {.types = types, .allow_mirror = allow_mirror, .max_kmeans_iterations = 50});
  run.panels = place_panels(input.mesh, clusters);
  run.summed_distance = clusters.total_distance;
  run.joints = joint_deviations(run.panels, input.topology);
  run.corners = corner_deviations(run.panels);
  run.diagonal = used_bounding_box_diagonal(input.mesh);

  const nlohmann::ordered_json options = {{"command", "cluster"}, {"types", types}, {"allow_mirror", allow_mirror},
                                          {"tolerance", tolerance_text}, {"units", unit_name(input.units)}};
  RunRecord& r = run.record;
  r = make_run_info(input, options.dump(), tolerance);
  r.input_path = label;
  r.met_tolerance = run.joints.max <= tolerance.absolute(run.diagonal);
  r.met_joint_tolerance = r.met_tolerance;  // no surface moved: the joints are the verdict
  r.history.push_back({0, static_cast<int>(run.panels.types.size()), run.joints.max, run.joints.mean,
                       run.summed_distance, 0.0});
  r.max_joint_dev = run.joints.max;  // history entry 0 (result_iteration 0) is the clustering itself
  r.mean_joint_dev = run.joints.mean;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.seconds_total = run.seconds;
  return run;
}

}  // namespace tessella
