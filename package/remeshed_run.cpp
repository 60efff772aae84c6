#include "package/remeshed_run.h"

#include <cstdio>

#include "core/errors.h"
#include "fabricate/repeat_share.h"
#include "optimize/layout_quality.h"

namespace tessella {

RemeshedStart remesh_for_run(const LoadedInput& input, const RationalizeSettings& settings, LengthUnit units,
                             const Tolerance& tolerance, long max_faces) {
  const RemeshSettings remesh{.edge = settings.remesh, .direction_deg = settings.remesh_direction, .crease_angle = settings.crease_angle};
  RemeshedStart start;
  try {
    const RemeshOptions options = remesh_options(remesh, input.mesh, input.topology, units,
                                                 tolerance.absolute(bounding_box_diagonal(input.mesh)), max_faces);
    start.remesh = remesh_surface(input.mesh, input.topology, options);
    start.edge_length = options.edge_length;
  } catch (const InvalidInput& e) {
    throw InvalidInput(input.path + ": " + e.what());
  }
  start.layout = start.remesh.mesh;
  start.topology = build_topology(start.layout);
  start.input_quality = layout_quality(input.mesh, input.topology, input.mesh, input.topology);
  start.note = remeshed_layout_note(start.edge_length, units, input.path);
  return start;
}

LayoutOutcome layout_outcome(const LayoutQuality& quality, const RationalizeResult& run, double surface_dev_to_design,
                             double extra_seconds) {
  LayoutOutcome o;
  o.quality = quality;
  o.types = static_cast<int>(run.panels.types.size());
  o.repeat = repeat_share(run.panels.type_of_face, o.types);
  o.met_tolerance = run.met_tolerance;
  o.max_joint_dev = run.max_joint_dev;
  o.surface_dev_max = surface_dev_to_design;
  o.iterations = run.iterations;
  o.seconds = run.seconds_total + extra_seconds;
  return o;
}

LayoutRecord layout_record(const RemeshedStart& start, const LayoutOutcome& remeshed, const LayoutOutcome* architect) {
  return {.note = start.note,
          .edge_length = start.edge_length,
          .flattening = start.remesh.flattening,
          .symmetry_order = start.remesh.symmetry_order,
          .mirror_symmetric = start.remesh.mirror_symmetric,
          .bays = start.remesh.bays,
          .direction_deg = start.remesh.direction_deg,
          .offset = start.remesh.offset,
          .estimated_classes = start.remesh.estimated_classes,
          .flattening_area_ratio = {start.remesh.area_ratio_p05, start.remesh.area_ratio_p95},
          .remesh_seconds = start.remesh.seconds,
          .remeshed = remeshed,
          .architect = architect ? std::optional(*architect) : std::nullopt};
}

LayoutRecord finish_remeshed_run(const LoadedInput& input, const RemeshedStart& start, RationalizeOptions architect_options,
                                 const Tolerance& surface_bound, bool compare, RationalizeResult& result,
                                 const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  result.layout_note = start.note;
  // The loop measured the surface against the design, scaling a relative bound by the layout's
  // diagonal: the verdict is restated against the design's, the user's bound.
  const double bound = surface_bound.absolute(bounding_box_diagonal(input.mesh));
  if (bound > 0.0 && result.surface_dev_max > bound) result.met_surface_tolerance = result.met_tolerance = false;
  result.surface_tolerance_absolute = bound;
  const LayoutOutcome outcome = layout_outcome(start.remesh.quality, result, result.surface_dev_max, start.remesh.seconds);
  if (!compare) return layout_record(start, outcome, nullptr);
  say("rationalizing the architect's layout at the same tolerances, for the side by side");
  architect_options.surface_tolerance = surface_bound;
  const RationalizeResult architect = rationalize(input.mesh, input.topology, architect_options);
  const LayoutOutcome architect_outcome = layout_outcome(start.input_quality, architect, architect.surface_dev_max, 0.0);
  char line[160];
  std::snprintf(line, sizeof line, "architect's layout: %d classes, ε %s, surface tolerance %s, %d iterations, %.2f s",
                static_cast<int>(architect.panels.types.size()), architect.met_joint_tolerance ? "met" : "NOT met",
                architect.met_surface_tolerance ? "met" : "NOT met", architect.iterations, architect.seconds_total);
  say(line);
  return layout_record(start, outcome, &architect_outcome);
}

}  // namespace tessella
