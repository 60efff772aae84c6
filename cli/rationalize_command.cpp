#include "cli/rationalize_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "package/rationalize_run.h"
#include "optimize/layout_quality.h"
#include "cli/repeat_share_text.h"
#include "package/write_run_output.h"
#include "core/errors.h"
#include "fabricate/repeat_share.h"

namespace tessella {
namespace {

// Custom panels are types of one panel in the result's panelization, so they count as unique.
RepeatShare result_repeat_share(const RationalizeResult& r) {
  return repeat_share(r.panels.type_of_face, static_cast<int>(r.panels.types.size()));
}

}  // namespace

void add_rationalize_options(CLI::App& command, RationalizeCommandOptions& o) {
  command.add_option("--tolerance", o.tolerance, "ε on every joint: 3mm, 0.003m or 0.05% (of the diagonal); a unit is required")
      ->capture_default_str();
  command.add_option("--mode", o.mode, "incremental (add classes as needed) or fixed")
      ->capture_default_str()
      ->check(CLI::IsMember({"incremental", "fixed"}));
  add_count_option(command, "--types", o.types, "fixed: the class count; incremental: the starting count",
                   rationalize_range::types.min, rationalize_range::types.max)
      ->capture_default_str();
  add_count_option(command, "--max-types", o.max_types,
                   "never more classes than this (default: a quarter of the panels, at least 64)",
                   rationalize_range::max_types.min, rationalize_range::max_types.max);
  command.add_flag("--min-types", o.min_types, "search for the least class count that meets ε");
  command.add_flag("--no-merge", o.no_merge,
                   "incremental: keep every class added, without trying to merge classes once ε is met");
  command.add_flag("--no-design-classes", o.no_design_classes,
                   "incremental: grow from one class even when the input's own triangles repeat (by default such a "
                   "design starts from the classes its unmoved triangles need, and also grows from three k-means "
                   "starts below that count, keeping the fewest classes)");
  add_number_option(command, "--merge-budget", o.merge_budget,
                    "merging may take this many times the iterations growth took (more: fewer classes, slower)",
                    rationalize_range::merge_budget)
      ->capture_default_str();
  command.add_flag("--no-mirror", o.no_mirror, "panels keep their front face outward");
  add_number_option(command, "--custom-share", o.custom_share, "share of panels that may stay unique (0–1)",
                    rationalize_range::custom_share)
      ->capture_default_str();
  add_number_option(command, "--fairness", o.fairness, "share of the normal-alignment rotation (0 off)",
                    rationalize_range::fairness)
      ->capture_default_str();
  add_number_option(command, "--alpha", o.alpha, "surface proximity weight", rationalize_range::proximity_weight)->capture_default_str();
  add_number_option(command, "--beta", o.beta, "boundary proximity weight", rationalize_range::proximity_weight)->capture_default_str();
  add_count_option(command, "--max-iterations", o.max_iterations, "iteration cap", rationalize_range::max_iterations.min,
                   rationalize_range::max_iterations.max)
      ->capture_default_str();
  add_count_option(command, "--stall-iterations", o.stall_iterations,
                   "iterations without 1 % progress before a class is added",
                   rationalize_range::stall_iterations.min, rationalize_range::stall_iterations.max)
      ->capture_default_str();
  command.add_option("--weights", o.weights, "gradient term weights: uniform (Σ corner deviations) or cotangent")
      ->capture_default_str()
      ->check(CLI::IsMember({"uniform", "cotangent"}));
  command.add_option("--surface-tolerance,--max-surface-dev", o.surface_tolerance,
                     "every vertex and panel corner within this of the input surface (50mm, 0.1%), none, or a sweep 20mm,50mm,none (the first is kept)")
      ->capture_default_str();
  command.add_option("--remesh", o.remesh,
                     "rationalize a new layout of the surface built for repetition, at this edge (1.5m, 2%, mean: the input's mean edge)");
  // The optional is set from the option's text once it passed the range check; the double CLI11
  // binds to lives as long as the callback that owns it.
  auto direction = std::make_shared<double>(0.0);
  add_number_option(command, "--remesh-direction", *direction, "with --remesh: the lattice direction in degrees (default: searched)",
                    rationalize_range::remesh_direction)
      ->each([&o, direction](const std::string& text) { o.remesh_direction = std::strtod(text.c_str(), nullptr); });
  command.add_flag("!--no-compare", o.compare_layouts,
                   "with --remesh: skip rationalizing the architect's layout for the side by side");
  add_number_option(command, "--crease-angle", o.crease_angle,
                    "with a surface tolerance, edges where the surface folds by more than this many degrees are creases: held like the boundary (180: none)",
                    rationalize_range::crease_angle)
      ->capture_default_str();
  command.add_flag("--accel,!--no-accel", o.accel,
                   "Anderson acceleration of the loop (default off: the plain loop measured fewer classes)");
  add_common_options(command, o.common);
}

// The loop's progress line every tenth iteration, timed from the start of the run.
std::function<void(const IterationStats&)> progress_lines(const CommonOptions& common) {
  if (common.quiet) return {};
  const auto begin = std::chrono::steady_clock::now();
  return [begin](const IterationStats& s) {
    if (s.iteration % 10 != 1) return;
    char line[256];
    std::snprintf(line, sizeof line, "iteration %5d  classes %3d  max joint dev %.6g  mean %.6g  surface dev %.4g  %.1f s%s",
                  s.iteration, s.types, s.max_joint_dev, s.mean_joint_dev, s.surface_dev_max,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
                  s.merging ? "  (merging: trying one class fewer)" : "");
    std::cerr << line << '\n';
  };
}

void check_rationalize_command_options(const RationalizeCommandOptions& o) {
  const LengthUnit units = parse_length_unit(o.common.units);
  parse_tolerance_option("--tolerance", o.tolerance, units);
  parse_surface_tolerances(o.surface_tolerance, units);
  check_rationalize_settings(o);
}

RationalizeResult run_rationalize(const RationalizeCommandOptions& o) {
  check_output_folder(o.output, o.common.force);
  check_output_keeps_input(o.output, o.input);
  // The options are checked before the input is read (a bad --tolerance costs no loading).
  check_rationalize_command_options(o);
  ThreadLimit threads(o.common.threads);
  LoadedInput input = load_input(o.input, o.common);
  if (o.check_input) o.check_input(input);
  const CommonOptions& common = o.common;
  RationalizedRun run = rationalize_input(input, o, o.input_label, o.common.max_faces,
                                          {.report = [&common](const std::string& line) { report(common, line); },
                                           .on_iteration = progress_lines(o.common)});
  write_run_output(o.output, run.result.panels, run.record, o.common.force);
  return std::move(run.result);
}

std::string rationalize_summary_line(const RationalizeResult& r, const std::string& output) {
  const double pct = 100.0 / r.diagonal;
  std::string verdict = r.met_joint_tolerance ? "ε met" : "ε NOT met";
  if (r.surface_tolerance_absolute > 0)
    verdict += r.met_surface_tolerance ? ", surface tolerance met" : ", surface tolerance NOT met";
  char surface[160] = "no surface tolerance";
  if (r.surface_tolerance_absolute > 0)
    std::snprintf(surface, sizeof surface, "surface tolerance %.4g = %.4f%%", r.surface_tolerance_absolute,
                  r.surface_tolerance_absolute * pct);
  char line[800];
  std::snprintf(line, sizeof line,
                "%s — %d classes + %d custom (%s), max joint dev %.4g (%.4f%% of diagonal; ε %.4g = %.4f%%), "
                "corner dev mean %.4f%% RMS %.4f%%, surface dev max %.4g (%.4f%%; %s), %d iterations, %.2f s",
                verdict.c_str(), r.class_types, r.custom_panels, repeat_share_text(result_repeat_share(r)).c_str(),
                r.max_joint_dev, r.max_joint_dev * pct, r.tolerance_absolute, r.tolerance_absolute * pct,
                r.corner_dev.mean * pct, r.corner_dev.rms * pct, r.surface_dev_max, r.surface_dev_max * pct, surface,
                r.iterations, r.seconds_total);
  // The path is appended, not formatted: a long one must not truncate the line.
  const std::string summary =
      "rationalize: " + (r.layout_note.empty() ? std::string() : r.layout_note + "; ") + line + " -> " + output;
  if (r.design_classes > 0)
    return summary + " (merged from the " + std::to_string(r.design_classes) +
           " classes in which the input's own triangles already met ε)";
  if (r.start_classes > 0)
    return summary + " (grown from " + std::to_string(r.start_classes) +
           " classes of the input's own, unmoved triangles: the best of the starts below the count at which they met ε)";
  return summary;
}

std::string rationalize_advice(const RationalizeResult& r) {
  if (r.met_joint_tolerance || r.stopped) return "";
  std::string why;
  if (r.max_iterations > 0 && r.iterations >= r.max_iterations)
    why = "the run used all " + std::to_string(r.max_iterations) + " iterations of --max-iterations, at " +
          std::to_string(r.class_types) + " classes; raise --max-iterations, or";
  else if (r.max_types > 0 && r.class_types >= r.max_types)
    why = "the run reached the class cap (--max-types " + std::to_string(r.max_types) +
          "; by default a quarter of the panels), so the geometry needs more freedom than these tolerances "
          "give it; allow more types (--max-types), let outliers be custom panels (--custom-share), or";
  else
    why = "the loop stalled at its fixed " + std::to_string(r.class_types) +
          " classes; give it more (--types), or";
  return "rationalize: ε not met: " + why +
         " loosen the joint tolerance (--tolerance) or the surface tolerance (--surface-tolerance); "
         "docs/design.md §3.6 says why some inputs need more";
}

std::string rationalize_summary_json(const RationalizeResult& r, const std::string& output) {
  const RepeatShare repeat = result_repeat_share(r);
  nlohmann::ordered_json j = {{"command", "rationalize"},
                              {"output", output},
                              {"met_tolerance", r.met_tolerance},
                              {"met_joint_tolerance", r.met_joint_tolerance},
                              {"met_surface_tolerance", r.met_surface_tolerance},
                              {"surface_tolerance_absolute", r.surface_tolerance_absolute},
                              {"types", r.class_types},
                              {"custom_panels", r.custom_panels},
                              {"types_repeated", repeat.types_repeated},
                              {"unique_panels", repeat.unique_panels},
                              {"repeat_share", repeat.repeat_share},
                              {"tolerance_absolute", r.tolerance_absolute},
                              {"diagonal", r.diagonal},
                              {"max_joint_dev", r.max_joint_dev},
                              {"mean_joint_dev", r.mean_joint_dev},
                              {"corner_dev", {{"max", r.corner_dev.max}, {"mean", r.corner_dev.mean}, {"rms", r.corner_dev.rms}}},
                              {"surface_dev", {{"max", r.surface_dev_max}, {"mean", r.surface_dev_mean},
                                               {"boundary_max", r.boundary_dev_max}}},
                              {"alpha", r.alpha_used},
                              {"beta", r.beta_used},
                              {"iterations", r.iterations},
                              {"seconds", r.seconds_total},
                              {"design_classes", r.design_classes},
                              {"start_classes", r.start_classes}};
  return j.dump();
}

void add_rationalize_command(CLI::App& app) {
  auto o = std::make_shared<RationalizeCommandOptions>();
  CLI::App* command = app.add_subcommand("rationalize", "few congruent panel types within ε on every joint");
  add_source_and_output(*command, "INPUT", o->input, "input mesh", o->output, "run folder to write");
  add_rationalize_options(*command, *o);
  command->callback([o] {
    const RationalizeResult result = run_rationalize(*o);
    if (o->common.json) std::cout << rationalize_summary_json(result, o->output) << '\n';
    if (!o->common.quiet) {
      std::cerr << rationalize_summary_line(result, o->output) << '\n';
      if (const std::string advice = rationalize_advice(result); !advice.empty()) std::cerr << advice << '\n';
    }
    command_exit_code() = result.met_tolerance ? 0 : 1;
  });
}

}  // namespace tessella
