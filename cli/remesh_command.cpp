#include "cli/remesh_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/errors.h"
#include "formats/write_mesh.h"

namespace tessella {
namespace {

nlohmann::ordered_json quality_json(const LayoutQuality& q) {
  return {{"faces", q.faces},
          {"vertices", q.vertices},
          {"strip_faces", q.strip_faces},
          {"min_angle_inside_deg", q.min_angle_inside_deg},
          {"min_angle_strip_deg", q.min_angle_strip_deg},
          {"max_angle_deg", q.max_angle_deg},
          {"edge", {{"min", q.edge_min}, {"mean", q.edge_mean}, {"max", q.edge_max}}},
          {"area", {{"min", q.area_min}, {"max", q.area_max}}},
          {"surface_dev_max", q.surface_dev_max},
          {"boundary_dev_max", q.boundary_dev_max}};
}

std::string symmetry_text(const RemeshResult& r) {
  if (r.bays > 1) return "one of the design's " + std::to_string(r.bays) + " equal bays, moved on;";
  return r.symmetry_order > 1 ? "one wedge of the design's " + std::to_string(r.symmetry_order) + "-fold symmetry" +
                                    (r.mirror_symmetric ? ", halved at its mirror plane," : "") + " turned round;"
                              : "laid out whole;";
}

}  // namespace

RemeshCommandResult run_remesh(const RemeshCommandOptions& o) {
  if (o.output.empty()) throw InvalidInput("remesh: give an output file with -o");
  const std::string extension = std::filesystem::path(o.output).extension().string();
  if (extension != ".obj" && extension != ".ply") throw InvalidInput(o.output + ": output must be an .obj or .ply file");
  check_output_file(o.output);
  std::error_code ignored;
  if (std::filesystem::equivalent(o.output, o.input, ignored))
    throw InvalidInput(o.output + ": is the input; give another output file with -o");
  const LengthUnit units = parse_length_unit(o.common.units);
  const Tolerance tolerance = parse_tolerance_option("--tolerance", o.tolerance, units);
  ThreadLimit threads(o.common.threads);
  const LoadedInput input = load_input(o.input, o.common);
  const double diagonal = bounding_box_diagonal(input.mesh);
  RemeshOptions options;
  try {
    options = remesh_options(o, input.mesh, input.topology, units, tolerance.absolute(diagonal), o.common.max_faces);
  } catch (const InvalidInput& e) {
    throw InvalidInput(o.input + ": " + e.what());
  }
  RemeshCommandResult result;
  try {
    result.remesh = remesh_surface(input.mesh, input.topology, options);
  } catch (const InvalidInput& e) {
    throw InvalidInput(o.input + ": " + e.what());
  }
  result.edge_length = options.edge_length;
  result.units = units;
  result.input_quality = layout_quality(input.mesh, input.topology, input.mesh, input.topology);
  for (const std::string& warning : result.remesh.warnings) report(o.common, "warning: " + o.input + ": " + warning);
  write_mesh(o.output, result.remesh.mesh, {remeshed_layout_note(options.edge_length, units, o.input)});
  return result;
}

std::string remesh_summary_line(const RemeshCommandResult& r, const RemeshCommandOptions& o) {
  const LayoutQuality& q = r.remesh.quality;
  const std::string unit = unit_name(r.units);
  char line[768];
  std::snprintf(line, sizeof line,
                "remesh: %s; %d panels (%d in the boundary strip) against the input's %d; edges %.4g–%.4g %s (mean %.4g); "
                "smallest angle %.1f° inside, %.1f° in the strip; surface dev %.4g %s, boundary nodes %.2g %s; "
                "%s lattice at %.1f° in the %s, offset %.2f, %d shapes at 4 ε (estimate); %.2f s -> %s",
                remeshed_layout_note(r.edge_length, r.units, o.input).c_str(), q.faces, q.strip_faces,
                r.input_quality.faces, q.edge_min, q.edge_max, unit.c_str(), q.edge_mean, q.min_angle_inside_deg,
                q.min_angle_strip_deg, q.surface_dev_max, unit.c_str(), q.boundary_dev_max, unit.c_str(),
                symmetry_text(r.remesh).c_str(), r.remesh.direction_deg, r.remesh.flattening.c_str(), r.remesh.offset, r.remesh.estimated_classes, r.remesh.seconds, o.output.c_str());
  return line;
}

std::string remesh_summary_json(const RemeshCommandResult& r, const RemeshCommandOptions& o) {
  nlohmann::ordered_json candidates = nlohmann::ordered_json::array();
  for (const LayoutCandidate& c : r.remesh.candidates)
    candidates.push_back({{"flattening", c.flattening},
                          {"direction_deg", c.direction_deg},
                          {"offset", c.offset},
                          {"faces", c.faces},
                          {"estimated_classes", c.estimated_classes}});
  const nlohmann::ordered_json j = {{"command", "remesh"},
                                    {"layout", remeshed_layout_note(r.edge_length, r.units, o.input)},
                                    {"input", o.input},
                                    {"output", o.output},
                                    {"units", unit_name(r.units)},
                                    {"edge_length", r.edge_length},
                                    {"symmetry_order", r.remesh.symmetry_order},
                                    {"mirror_symmetric", r.remesh.mirror_symmetric},
                                    {"bays", r.remesh.bays},
                                    {"direction_deg", r.remesh.direction_deg},
                                    {"offset", r.remesh.offset},
                                    {"estimated_classes", r.remesh.estimated_classes},
                                    {"remeshed", quality_json(r.remesh.quality)},
                                    {"input_layout", quality_json(r.input_quality)},
                                    {"flattening", {{"method", r.remesh.flattening}, {"area_ratio_p05", r.remesh.area_ratio_p05}, {"area_ratio_p95", r.remesh.area_ratio_p95}}},
                                    {"candidates", candidates},
                                    {"seconds", r.remesh.seconds},
                                    {"warnings", r.remesh.warnings}};
  return j.dump();
}

void add_remesh_command(CLI::App& app) {
  auto o = std::make_shared<RemeshCommandOptions>();
  CLI::App* command = app.add_subcommand("remesh", "a new panel layout of the input's surface, built for repetition");
  add_source_and_output(*command, "INPUT", o->input, "input mesh (the design surface)", o->output,
                        "layout mesh (.obj or .ply)");
  command->add_option("--edge", o->edge, "target panel edge: a length (1.5m, 1200mm), a share of the diagonal (2%) or mean (the input's mean edge)")
      ->capture_default_str();
  auto direction = std::make_shared<double>(0.0);
  add_number_option(*command, "--direction", *direction, "lattice direction in degrees (default: searched)",
                    {.min = -360.0, .max = 360.0});
  add_count_option(*command, "--directions", o->directions, "directions searched when --direction is not given", 1, 60)
      ->capture_default_str();
  add_count_option(*command, "--offsets", o->offsets, "lattice offsets tried per direction", 1, 12)->capture_default_str();
  command->add_option("--tolerance", o->tolerance, "ε the lattices are compared at (3mm, 0.05%)")->capture_default_str();
  add_number_option(*command, "--crease-angle", o->crease_angle, "edges folding more than this (degrees) are creases, kept as edge lines (180: none)",
                    {.min = 0.0, .max = 180.0, .min_open = true})
      ->capture_default_str();
  add_common_options(*command, o->common);
  command->callback([o, command, direction] {
    if (command->count("--direction") > 0) o->direction_deg = *direction;
    const RemeshCommandResult result = run_remesh(*o);
    if (o->common.json) std::cout << remesh_summary_json(result, *o) << '\n';
    if (!o->common.quiet) std::cerr << remesh_summary_line(result, *o) << '\n';
    command_exit_code() = 0;
  });
}

}  // namespace tessella
