#include "cli/fabricate_command.h"

#include <cstdio>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/audit_lines.h"
#include "cli/common.h"
#include "cli/repeat_share_text.h"
#include "package/make_package.h"
#include "core/errors.h"
#include "fabricate/cutting_plan.h"
#include "package/run_folder.h"
#include "package/write_package.h"

namespace tessella {
namespace {

// The settings checked as `tessella fabricate` checks them: the output folder last, so that a bad
// setting is named before a bad path.
FabricationPlan plan_command(const FabricateOptions& options) {
  if (options.output.empty()) throw InvalidInput("fabricate: give an output folder with -o");
  FabricationPlan plan = plan_fabrication(options);
  check_output_folder(options.output, options.force);
  return plan;
}

// What to change when the geometry and the fabrication settings do not agree: a model in the wrong
// unit is 1000× too large or small, and the sheet and joint are the other two lengths involved.
std::string fit_hint(LengthUnit units) {
  return "check --units (the model is read in " + unit_name(units) + "), --sheet and --joint";
}

}  // namespace

std::string open_seam_warning(int edges) {
  return "warning: the input has " + std::to_string(edges) +
         " boundary edges on open seams (rationalization.json input.open_seam_edges): the joints across them are "
         "not in this audit";
}

void check_input_fits_sheet(const FabricateOptions& options, const Mesh& mesh, LengthUnit units,
                            const std::string& input_path) {
  const FabricationPlan plan = plan_command(options);
  JobInfo job = plan.job;
  job.units = units;
  const double margin_mm = plan.sheet_trim_mm;
  const double mm = metres_per_unit(units) * 1000.0;
  int misfits = 0, first = -1;
  for (int f = 0; f < mesh.F.rows(); ++f)
    if (!cut_triangle_fits_sheet(face_corners(mesh, f), job, margin_mm) && misfits++ == 0) first = f;
  if (misfits == 0) return;
  const Eigen::Matrix3d c = face_corners(mesh, first) * mm;
  char edges[96];
  std::snprintf(edges, sizeof edges, "%.0f x %.0f x %.0f mm", (c.row(1) - c.row(0)).norm(),
                (c.row(2) - c.row(1)).norm(), (c.row(0) - c.row(2)).norm());
  throw InvalidInput(input_path + ": " + std::to_string(misfits) + " faces (the first: face " + std::to_string(first) +
                     ", edges " + edges + ") cannot be cut with a " + options.joint + " joint from any of the --sheet sizes " + options.sheet +
                     " less the --sheet-trim; " + fit_hint(units));
}

void check_fabricate_options(const FabricateOptions& options) { plan_command(options); }

FabricateResult run_fabricate(const FabricateOptions& options) {
  if (options.run_folder.empty()) throw InvalidInput("fabricate: give a RUN folder");
  const FabricationPlan plan = plan_command(options);
  ThreadLimit threads(options.threads);

  RunFolder run = read_run_folder(options.run_folder);
  const FabricationRecord record = fabrication_record(run, options, plan);
  const JobInfo& job = record.build.job;
  // The fabrication stage fails when geometry and settings disagree (a panel larger than the sheet,
  // a joint wider than a panel): say which run and input, and what to change.
  MadePackage made;
  try {
    made = make_package(run, record);
  } catch (const InvalidInput& error) {
    throw InvalidInput(options.run_folder + " (input " + job.input_path + "): " + error.what() + "; " +
                       fit_hint(job.units));
  }
  write_package(options.output, made.package, made.layouts, record.exports, options.force);
  FabricateResult result;
  result.package = std::move(made.package);
  result.pass = result.package.audit.pass;
  return result;
}

void add_drawing_set_flags(CLI::App& command, FabricateOptions& options) {
  command.add_option("--sheet-size", options.sheet_size, "drawing set sheets: A0, A1, A2 or A3")->capture_default_str();
  command.add_option("--type-sheets", options.type_sheets, "type sheets: packed (several types per sheet) or one")
      ->capture_default_str();
  command.add_option("--project-file", options.project_file,
                     "JSON: project, client, drawing_prefix, revision, date, status, drawn_by, checked_by, "
                     "glass_makeup, revisions [{revision, date, description}]");
  command.add_option("--client", options.client, "client for title blocks");
  command.add_option("--revision", options.revision, "drawing revision (default A)");
  command.add_option("--status", options.status, "issue status in title blocks (default PRELIMINARY)");
  command.add_option("--drawn-by", options.drawn_by, "title blocks: drawn by");
  command.add_option("--checked-by", options.checked_by, "title blocks: checked by");
  command.add_option("--drawing-prefix", options.drawing_prefix, "drawing numbers PREFIX-001 … (default TS)");
  command.add_option("--date", options.date, "issue date YYYY-MM-DD (default: project file, SOURCE_DATE_EPOCH, today)");
  command.add_option("--glass-makeup", options.glass_makeup, "glass make-up stated on drawings and schedule");
  command.add_option("--sheet-trim", options.sheet_trim, "edge trim kept clear on stock sheets")->capture_default_str();
  add_count_option(command, "--zone-size", options.zone_size, "panels per installation zone", 1,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
}

void add_package_flags(CLI::App& command, FabricateOptions& options) {
  command.add_option("--joint", options.joint, "joint width (cut outline inset by half)")->capture_default_str();
  // Left out, they follow --joint; given empty (a script's unset variable), they are refused.
  const CLI::Validator given_length([](std::string& text) { return text.empty() ? std::string("'' is not a length, e.g. 6mm") : std::string(); },
                                    "LENGTH");
  command.add_option("--joint-min", options.joint_min, "least glass-to-glass joint width allowed (default: half --joint)")
      ->check(given_length);
  command.add_option("--joint-max", options.joint_max, "largest glass-to-glass joint width allowed (default: 1.5 × --joint)")
      ->check(given_length);
  command.add_option("--kerf", options.kerf, "saw kerf between parts on a sheet")->capture_default_str();
  command.add_option("--sheet", options.sheet, "stock sheet sizes WIDTHxHEIGHT[,WIDTHxHEIGHT…], jumbo first")->capture_default_str();
  command.add_option("--project", options.project, "project name for title blocks")->capture_default_str();
  command.add_option("--glass-thickness", options.glass_thickness, "glass thickness, for panel weights")->capture_default_str();
  command.add_option("--dxf-version", options.dxf_version, "DXF flavour: r2000 or r12")->capture_default_str();
  command.add_flag("--gpu-instancing", options.gpu_instancing, "glTF with EXT_mesh_gpu_instancing");
  command.add_flag("--ifc,!--no-ifc", options.ifc, "write assembly.ifc (IFC4; default on)");
  command.add_option("--member-section", options.member_section, "member WIDTHxDEPTH in assembly.ifc")
      ->capture_default_str();
  command.add_option("--member-tolerance", options.member_tolerance, "member lengths within this share a type")
      ->capture_default_str();
  add_drawing_set_flags(command, options);
}

void add_fabricate_command(CLI::App& app) {
  auto options = std::make_shared<FabricateOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("fabricate", "write the fabrication package of a run folder");
  add_source_and_output(*command, "RUN", options->run_folder, "run folder written by rationalize or cluster",
                        options->output, "package folder to write");
  add_package_flags(*command, *options);
  command->add_option("--tolerance", options->tolerance, "ε for the joint audit (default: the run's)");
  add_count_option(*command, "--threads", options->threads, "worker threads (0: all cores)", 0,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
  command->add_flag("--quiet", options->quiet, "no progress on stderr");
  command->add_flag("--force", options->force, "replace package files that changed since tessella wrote them");
  command->add_flag("--json", *json, "print the audit summary as one JSON object on stdout");
  command->callback([options, json] {
    const FabricateResult result = run_fabricate(*options);
    const AuditSummary& a = result.package.audit;
    if (!options->quiet) {
      std::cerr << "wrote " << options->output << ": " << a.panels << " panels, " << a.types << " types ("
                << repeat_share_text(a.repeat) << "), " << a.joints << " joints: " << (a.pass ? "PASS" : "FAIL")
                << '\n';
      for (const std::string& line : audit_check_lines(a, result.package.job.units)) std::cerr << "  " << line << '\n';
      if (const int seams = result.package.run.open_seam_edges; seams > 0) std::cerr << open_seam_warning(seams) << '\n';
    }
    if (*json) {
      nlohmann::ordered_json out;
      out["package"] = options->output;
      out["pass"] = a.pass;
      out["panels"] = a.panels;
      out["types"] = a.types;
      out["types_repeated"] = a.repeat.types_repeated;
      out["unique_panels"] = a.repeat.unique_panels;
      out["repeat_share"] = a.repeat.repeat_share;
      out["joints"] = a.joints;
      out["violations"] = a.violations;
      out["joint_dev_max"] = a.dev_max;
      out["tolerance_absolute"] = a.tolerance_absolute;
      out["units"] = unit_name(result.package.job.units);
      std::cout << out.dump() << '\n';
    }
    command_exit_code() = result.pass ? 0 : 1;
  });
}

}  // namespace tessella
