#include "cli/fair_command.h"

#include <fstream>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "package/rationalize_settings.h"
#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/fair_settings.h"
#include "package/read_pin_file.h"
#include "formats/write_mesh.h"

namespace tessella {
namespace {

// The first bytes of the side files fair writes: a file there that does not start so is the user's.
constexpr const char* kErrorsHeader = "face,error_before,error_after\n";

std::string errors_csv(const FairSkewResult& result) {
  std::string csv = kErrorsHeader;
  char line[96];
  for (int f = 0; f < result.face_error_before.size(); ++f) {
    std::snprintf(line, sizeof line, "%d,%.10g,%.10g\n", f, result.face_error_before(f),
                  result.face_error_after(f));
    csv += line;
  }
  return csv;
}

// The pin file numbers the file's vertices; welding renumbered them (and merged some).
std::vector<int> pinned_after_welding(const std::string& pin_file, const LoadedInput& input) {
  const int file_vertices = static_cast<int>(input.vertex_of_file_vertex.size());
  std::vector<int> pinned;
  for (const int v : read_pin_file(pin_file, file_vertices)) {
    const int welded = input.vertex_of_file_vertex[v];
    if (welded < 0)
      throw InvalidInput(pin_file + ": pins vertex " + std::to_string(v) + ", which no face of " + input.path + " uses");
    pinned.push_back(welded);
  }
  std::sort(pinned.begin(), pinned.end());
  pinned.erase(std::unique(pinned.begin(), pinned.end()), pinned.end());
  return pinned;
}

std::string tolerance_verdict(const FairSkewResult& r) {
  if (!(r.surface_tolerance > 0.0)) return "no surface tolerance";
  char text[96];
  std::snprintf(text, sizeof text, "surface tolerance %.4g %s", r.surface_tolerance,
                r.met_surface_tolerance ? "met" : "NOT met");
  return text;
}

// Whether the existing file `path` is one fair wrote: the error table's header, or a PLY whose
// header carries tessella's comment.
bool is_fair_side_file(const std::string& path, bool is_csv) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (is_csv) return head.rfind(kErrorsHeader, 0) == 0;
  const size_t end = head.find("end_header\n");
  return head.rfind("ply\n", 0) == 0 && end != std::string::npos && head.substr(0, end).find("\ncomment tessella\n") != std::string::npos;
}

// Side files are named after -o, not by the user: one that is not fair's is never replaced unless --force.
void check_side_files_are_ours(const FairOutputPaths& paths, bool force) {
  if (force) return;
  for (const auto& [path, is_csv] : {std::pair{paths.errors_csv, true}, std::pair{paths.errors_before_ply, false},
                                     std::pair{paths.errors_after_ply, false}}) {
    std::error_code error;
    if (std::filesystem::exists(std::filesystem::symlink_status(path, error)) && !is_fair_side_file(path, is_csv))
      throw InvalidInput(path + ": exists and was not written by tessella fair; move it away, or pass --force to "
                         "replace it");
  }
}

}  // namespace

FairOutputPaths fair_output_paths(const std::string& output) {
  std::filesystem::path stem(output);
  stem.replace_extension();
  const std::string base = stem.string();
  return {output, base + "-errors.csv", base + "-errors-before.ply", base + "-errors-after.ply"};
}

Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> error_colours(const Eigen::VectorXd& error,
                                                              double scale) {
  Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> colours(error.size(), 3);
  for (int f = 0; f < error.size(); ++f) {
    const double s = scale > 0.0 ? std::clamp(error(f) / scale, 0.0, 1.0) : 0.0;
    colours(f, 0) = 0;
    colours(f, 1) = static_cast<unsigned char>(std::lround(255.0 * s));
    colours(f, 2) = static_cast<unsigned char>(255 - colours(f, 1));
  }
  return colours;
}

FairSkewResult run_fair(const FairCommandOptions& o) {
  // Everything is checked before the first file is written.
  const SkewMapping mapping = parse_skew_mapping(o.mapping);
  if (!(o.alpha >= 0.0) || !std::isfinite(o.alpha))
    throw InvalidInput("--alpha must be a number >= 0");
  if (!(o.beta >= 0.0) || !std::isfinite(o.beta))
    throw InvalidInput("--beta must be a number >= 0");
  check_pin_angle(o.pin_angle_deg);
  if (o.iterations < 1) throw InvalidInput("--iterations must be at least 1");
  if (o.output.empty()) throw InvalidInput("fair: give an output file with -o");
  const std::string extension = std::filesystem::path(o.output).extension().string();
  if (extension != ".obj" && extension != ".ply")
    throw InvalidInput(o.output + ": output must be an .obj or .ply file");
  const FairOutputPaths paths = fair_output_paths(o.output);
  for (const std::string& path :
       {paths.mesh, paths.errors_csv, paths.errors_before_ply, paths.errors_after_ply}) {
    check_output_file(path);
    // No command writes over its own input.
    std::error_code ignored;
    if (std::filesystem::equivalent(path, o.input, ignored))
      throw InvalidInput(path + ": is the input; give another output file with -o");
  }
  check_side_files_are_ours(paths, o.common.force);
  const Tolerance surface_tolerance = parse_surface_tolerance(o.surface_tolerance, parse_length_unit(o.common.units));
  ThreadLimit threads(o.common.threads);
  const LoadedInput input = load_input(o.input, o.common);

  FairSkewOptions options{.mapping = mapping, .alpha = o.alpha, .beta = o.beta};
  if (o.pin == "corners")
    options.pin_corners = true;
  else if (!o.pin.empty())
    options.pinned_vertices = pinned_after_welding(o.pin, input);
  options.corner_angle_deg = o.pin_angle_deg;
  options.on_surface = o.on_surface;
  options.max_iterations = o.iterations;
  options.surface_tolerance = surface_tolerance.absolute(bounding_box_diagonal(input.mesh));

  report(o.common, "fair: " + std::to_string(input.mesh.V.rows()) + " vertices, " +
                       std::to_string(input.mesh.F.rows()) + " faces, mapping " + o.mapping);
  const FairSkewResult result = fair_skew(input.mesh, input.topology, options);
  for (const std::string& warning : result.warnings) report(o.common, "warning: " + warning);

  // The four files are one result: all are written under temporary names first and renamed
  // together, so a failure (disk full, a folder in the way) leaves the previous set, not a mix.
  StagedFiles staged;
  write_mesh(staged.stage(paths.mesh).string(), result.surface);
  write_file_atomically(staged.stage(paths.errors_csv), errors_csv(result));
  // One colour scale for both, set by the input, so that the two can be compared by eye.
  const double scale =
      result.face_error_before.size() > 0 ? result.face_error_before.maxCoeff() : 0.0;
  write_ply(staged.stage(paths.errors_before_ply).string(), input.mesh,
            error_colours(result.face_error_before, scale));
  write_ply(staged.stage(paths.errors_after_ply).string(), result.surface,
            error_colours(result.face_error_after, scale));
  staged.commit();
  return result;
}

std::string fair_summary_line(const FairSkewResult& r, const FairCommandOptions& o) {
  const double pct = r.diagonal > 0.0 ? 100.0 / r.diagonal : 0.0;
  char line[512];
  std::snprintf(line, sizeof line,
                "fair: skew energy %.6g -> %.6g (%.3f%% of the input), surface dev max %.4g "
                "(%.4f%% of diagonal) "
                "mean %.4g (%.4f%%), %s, %zu pinned, %d iterations in %d solves, %.2f s -> %s",
                r.energy_before, r.energy_after, 100.0 * r.ratio, r.max_surface_deviation,
                r.max_surface_deviation * pct, r.mean_surface_deviation,
                r.mean_surface_deviation * pct, tolerance_verdict(r).c_str(), r.pinned_vertices.size(),
                r.iterations, r.solves,
                r.seconds, o.output.c_str());
  return line;
}

std::string fair_summary_json(const FairSkewResult& r, const FairCommandOptions& o) {
  const FairOutputPaths paths = fair_output_paths(o.output);
  const double relative = r.diagonal > 0.0 ? 1.0 / r.diagonal : 0.0;
  nlohmann::ordered_json j = {{"command", "fair"},
                              {"input", o.input},
                              {"output", o.output},
                              {"files",
                               {{"errors_csv", paths.errors_csv},
                                {"errors_before_ply", paths.errors_before_ply},
                                {"errors_after_ply", paths.errors_after_ply}}},
                              {"mapping", o.mapping},
                              {"alpha", o.alpha},
                              {"beta", o.beta},
                              {"on_surface", o.on_surface},
                              {"pinned", r.pinned_vertices.size()},
                              {"vertices", r.surface.V.rows()},
                              {"faces", r.surface.F.rows()},
                              {"energy_before", r.energy_before},
                              {"energy_after", r.energy_after},
                              {"ratio", r.ratio},
                              {"diagonal", r.diagonal},
                              {"surface_dev",
                               {{"max", r.max_surface_deviation},
                                {"mean", r.mean_surface_deviation},
                                {"max_relative", r.max_surface_deviation * relative},
                                {"mean_relative", r.mean_surface_deviation * relative},
                                {"units", o.common.units}}},
                              {"surface_tolerance", o.surface_tolerance},
                              {"surface_tolerance_absolute", r.surface_tolerance},
                              {"met_surface_tolerance", r.met_surface_tolerance},
                              {"iterations", r.iterations},
                              {"solves", r.solves},
                              {"seconds", r.seconds},
                              {"warnings", r.warnings}};
  return j.dump();
}

void add_fair_command(CLI::App& app) {
  auto o = std::make_shared<FairCommandOptions>();
  CLI::App* command =
      app.add_subcommand("fair", "skew fairing: make neighbouring triangles alike (seed Ch. IV)");
  add_source_and_output(*command, "INPUT", o->input, "input mesh", o->output,
                        "faired mesh (.obj or .ply); error CSV and PLYs beside it");
  command
      ->add_option("--mapping", o->mapping, "min (default), reflection, rotation or parallelogram")
      ->capture_default_str()
      ->check(CLI::IsMember({"min", "reflection", "rotation", "parallelogram"}));
  add_number_option(*command, "--alpha", o->alpha, "surface proximity weight (offsets in mean edge lengths)",
                    {.min = 0.0})
      ->capture_default_str();
  add_number_option(*command, "--beta", o->beta, "boundary proximity weight (offsets in mean edge lengths)",
                    {.min = 0.0})
      ->capture_default_str();
  command->add_option("--pin", o->pin,
                      "'corners' (boundary corners) or a file of 0-based vertex indices");
  add_number_option(*command, "--pin-angle", o->pin_angle_deg, "boundary turning angle (degrees) that makes a corner",
                    {.min = 0.0, .max = 180.0, .min_open = true, .max_open = true})
      ->capture_default_str();
  command->add_flag("--on-surface", o->on_surface,
                    "keep every vertex exactly on the input surface");
  add_count_option(*command, "--iterations", o->iterations, "Levenberg–Marquardt iterations in total", 1,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
  command
      ->add_option("--surface-tolerance", o->surface_tolerance,
                   "every vertex within this of the input surface (2%, 50mm) or none; exit 1 when not met")
      ->capture_default_str();
  add_common_options(*command, o->common);
  command->callback([o] {
    const FairSkewResult result = run_fair(*o);
    if (o->common.json) std::cout << fair_summary_json(result, *o) << '\n';
    if (!o->common.quiet) std::cerr << fair_summary_line(result, *o) << '\n';
    command_exit_code() = result.met_surface_tolerance ? 0 : 1;
  });
}

}  // namespace tessella
