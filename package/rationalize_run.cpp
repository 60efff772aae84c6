#include "package/rationalize_run.h"

#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "optimize/fair_skew.h"
#include "package/remesh_settings.h"
#include "package/remeshed_run.h"

namespace tessella {
namespace {

void tell(const RunProgress& progress, const std::string& line) {
  if (progress.report) progress.report(line);
}

std::string sweep_line(const SweepRecord& r, LengthUnit units) {
  const double mm = metres_per_unit(units) * 1000.0;
  char line[256];
  char bound[48] = "none";
  if (r.surface_tolerance > 0) std::snprintf(bound, sizeof bound, "%.4g mm", r.surface_tolerance * mm);
  std::snprintf(line, sizeof line, "sweep: surface tolerance %-14s %4d types  max joint %.3g mm  surface dev max %.4g mm  %s  %d iterations  %.1f s%s",
                bound, r.types, r.max_joint_dev * mm, r.surface_dev_max * mm, r.met_tolerance ? "met" : "NOT met",
                r.iterations, r.seconds, r.kept ? "  (kept)" : "");
  return line;
}

// The remeshed layout, with a warning when its faces sag between their corners past the bound.
RemeshedStart remeshed_start(const LoadedInput& input, const RationalizeSettings& settings, const std::string& label,
                             const Tolerance& tolerance, const Tolerance& surface_bound, long max_faces,
                             const RunProgress& progress) {
  RemeshedStart remeshed = remesh_for_run(input, settings, input.units, tolerance, max_faces);
  remeshed.note = remeshed_layout_note(remeshed.edge_length, input.units, label);
  tell(progress, remeshed.note + " (" + std::to_string(remeshed.layout.F.rows()) + " panels; the architect's " +
                     std::to_string(input.mesh.F.rows()) + ")");
  const double bound = surface_bound.absolute(bounding_box_diagonal(input.mesh));
  const double sag = remeshed.remesh.quality.surface_dev_max;
  if (bound > 0.0 && sag > bound) {
    char line[320];
    std::snprintf(line, sizeof line,
                  ": the remeshed panels' faces lie up to %.4g from the design between their corners, more than the "
                  "surface tolerance %.4g (which bounds nodes and panel corners); a smaller --remesh edge follows the design closer",
                  sag, bound);
    tell(progress, "warning: " + input.path + line);
  }
  return remeshed;
}

SweepRecord sweep_record(const RationalizeResult& run, bool kept) {
  return {.surface_tolerance = run.surface_tolerance_absolute,
          .types = static_cast<int>(run.panels.types.size()),
          .met_tolerance = run.met_tolerance,
          .max_joint_dev = run.max_joint_dev,
          .surface_dev_max = run.surface_dev_max,
          .iterations = run.iterations,
          .seconds = run.seconds_total,
          .kept = kept};
}

// One run per surface tolerance of the list; the first is the one the folder keeps. `design`
// (optional): the surface a new layout is held to, the input's.
RationalizeResult rationalize_each_bound(const Mesh& start, const Topology& topology, RationalizeOptions options,
                                         const HeldDesign* design, const std::vector<Tolerance>& bounds, LengthUnit units,
                                         std::vector<SweepRecord>& sweep, const RunProgress& progress) {
  RationalizeResult kept;
  for (size_t i = 0; i < bounds.size(); ++i) {
    options.surface_tolerance = bounds[i];
    RationalizeResult run = design ? rationalize(start, topology, options, *design) : rationalize(start, topology, options);
    if (bounds.size() > 1) {
      sweep.push_back(sweep_record(run, i == 0));
      tell(progress, sweep_line(sweep.back(), units));
    }
    if (i == 0) kept = std::move(run);
  }
  return kept;
}

}  // namespace

RationalizedRun rationalize_input(const LoadedInput& input, const RationalizeSettings& settings,
                                  const std::string& label_given, long max_faces, const RunProgress& progress) {
  check_rationalize_settings(settings);
  const std::string label = label_given.empty() ? input.path : label_given;
  const Tolerance tolerance = parse_tolerance_option("--tolerance", settings.tolerance, input.units);
  const std::vector<Tolerance> bounds = parse_surface_tolerances(settings.surface_tolerance, input.units);
  if (!settings.remesh.empty() && settings.fair)
    throw InvalidInput("--remesh and --fair: a remeshed layout is regular already; give one of them");
  std::optional<RemeshedStart> remeshed;
  if (!settings.remesh.empty())
    remeshed = remeshed_start(input, settings, label, tolerance, bounds.front(), max_faces, progress);
  const Mesh& layout = remeshed ? remeshed->layout : input.mesh;
  RationalizedRun run{.topology = remeshed ? remeshed->topology : input.topology};
  RationalizeOptions options = rationalize_options(settings, tolerance, static_cast<int>(layout.F.rows()), label);
  options.on_iteration = progress.on_iteration;
  options.stop_requested = progress.stop_requested;
  Mesh start = layout;
  if (settings.fair) {
    start = fair_skew(input.mesh, input.topology, {.on_surface = true}).surface;
    tell(progress, "fair: skew-faired the input before rationalizing");
  }
  std::vector<SweepRecord> sweep;
  const HeldDesign design{input.mesh, input.topology};  // a remeshed layout is held to the design
  run.result = rationalize_each_bound(start, run.topology, options, remeshed ? &design : nullptr, bounds, input.units,
                                      sweep, progress);
  for (const std::string& warning : run.result.warnings) tell(progress, "warning: " + input.path + ": " + warning);
  std::optional<LayoutRecord> layout_kept;
  if (remeshed) {
    const RationalizeOptions architect_options =
        rationalize_options(settings, tolerance, static_cast<int>(input.mesh.F.rows()), label);
    layout_kept = finish_remeshed_run(input, *remeshed, architect_options, bounds.front(),
                                      settings.compare_layouts, run.result, progress.report);
  }
  run.record = rationalize_run_info(make_run_info(input, rationalize_options_json(settings, unit_name(input.units)), tolerance),
                                    run.result, bounds.front(), std::move(sweep));
  run.record.layout = std::move(layout_kept);
  run.record.input_path = label;
  return run;
}

}  // namespace tessella
