#include "formats/remeshed_run.h"

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "fabricate/repeat_share.h"
#include "optimize/layout_quality.h"

namespace tessella {
namespace {

using Json = nlohmann::ordered_json;

Json quality_json(const LayoutQuality& q) {
  return {{"faces", q.faces},
          {"vertices", q.vertices},
          {"strip_faces", q.strip_faces},
          {"min_angle_inside_deg", q.min_angle_inside_deg},
          {"min_angle_strip_deg", q.min_angle_strip_deg},
          {"max_angle_deg", q.max_angle_deg},
          {"edge_min", q.edge_min},
          {"edge_mean", q.edge_mean},
          {"edge_max", q.edge_max},
          {"area_min", q.area_min},
          {"area_max", q.area_max},
          {"layout_surface_dev_max", q.surface_dev_max},
          {"boundary_dev_max", q.boundary_dev_max}};
}

Json outcome_json(const LayoutOutcome& o) {
  Json j = quality_json(o.quality);
  j["types"] = o.types;
  j["types_repeated"] = o.types_repeated;
  j["unique_panels"] = o.unique_panels;
  j["repeat_share"] = o.repeat_share;
  j["met_tolerance"] = o.met_tolerance;
  j["max_joint_dev"] = o.max_joint_dev;
  j["surface_dev_max"] = o.surface_dev_max;
  j["iterations"] = o.iterations;
  j["seconds"] = o.seconds;
  return j;
}

}  // namespace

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
  const RepeatShare share = repeat_share(run.panels.type_of_face, o.types);
  o.types_repeated = share.types_repeated;
  o.unique_panels = share.unique_panels;
  o.repeat_share = share.repeat_share;
  o.met_tolerance = run.met_tolerance;
  o.max_joint_dev = run.max_joint_dev;
  o.surface_dev_max = surface_dev_to_design;
  o.iterations = run.iterations;
  o.seconds = run.seconds_total + extra_seconds;
  return o;
}

std::string layout_record_json(const RemeshedStart& start, const LayoutOutcome& remeshed, const LayoutOutcome* architect) {
  Json j = {{"note", start.note},
            {"kind", "remeshed"},
            {"edge_length", start.edge_length},
            {"direction_deg", start.remesh.direction_deg},
            {"offset", start.remesh.offset},
            {"estimated_classes", start.remesh.estimated_classes},
            {"flattening_area_ratio", {start.remesh.area_ratio_p05, start.remesh.area_ratio_p95}},
            {"remesh_seconds", start.remesh.seconds},
            {"remeshed", outcome_json(remeshed)}};
  j["architect"] = architect ? outcome_json(*architect) : Json(nullptr);
  return j.dump();
}

}  // namespace tessella
