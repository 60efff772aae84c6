#include "package/remesh_settings.h"

#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "optimize/layout_quality.h"

namespace tessella {

RemeshOptions remesh_options(const RemeshSettings& settings, const Mesh& mesh, const Topology& topology,
                             LengthUnit units, double estimate_tolerance, long max_faces) {
  RemeshOptions options;
  options.edge_length = settings.edge == "mean"
                            ? mean_edge_length(mesh, topology)
                            : parse_tolerance_option("--edge", settings.edge, units).absolute(bounding_box_diagonal(mesh));
  if (settings.direction_deg && !std::isfinite(*settings.direction_deg))
    throw InvalidInput("--direction must be a finite angle in degrees");
  options.direction_deg = settings.direction_deg;
  if (settings.directions < 1 || settings.offsets < 1) throw InvalidInput("--directions and --offsets must be at least 1");
  options.directions = settings.directions;
  options.offsets = settings.offsets;
  options.crease_angle_deg = settings.crease_angle;
  options.estimate_tolerance = estimate_tolerance;
  options.max_faces = max_faces;
  return options;
}

std::string remeshed_layout_note(double edge_length, LengthUnit units, const std::string& input) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g %s", edge_length, unit_name(units).c_str());
  return std::string("layout: remeshed at ") + text + " from " + input;
}

}  // namespace tessella
