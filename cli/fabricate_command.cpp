#include "cli/fabricate_command.h"

#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/audit_lines.h"
#include "cli/common.h"
#include "core/errors.h"
#include "formats/run_folder.h"
#include "formats/write_package.h"

namespace tessella {
namespace {

FabricationPlan parse_job(const FabricateOptions& options) {
  if (options.output.empty()) throw InvalidInput("fabricate: give an output folder with -o");
  FabricationPlan plan = plan_fabrication(options);
  check_output_folder(options.output);
  return plan;
}

}  // namespace

void check_fabricate_options(const FabricateOptions& options) { parse_job(options); }

FabricateResult run_fabricate(const FabricateOptions& options) {
  if (options.run_folder.empty()) throw InvalidInput("fabricate: give a RUN folder");
  const FabricationPlan plan = parse_job(options);
  ThreadLimit threads(options.threads);

  const RunFolder run = read_run_folder(options.run_folder);
  FabricateResult result;
  result.package = package_of_run(run, options, plan);
  result.pass = result.package.audit.pass;
  write_package(options.output, result.package, run.info, package_layouts(result.package, plan), plan.exports);
  return result;
}

void add_drawing_set_flags(CLI::App& command, FabricateOptions& options) {
  command.add_option("--sheet-size", options.sheet_size, "drawing set sheets: A0, A1, A2 or A3")->capture_default_str();
  command.add_option("--project-file", options.project_file,
                     "JSON: project, client, drawing_prefix, revision, date, drawn_by, checked_by, glass_makeup");
  command.add_option("--client", options.client, "client for title blocks");
  command.add_option("--revision", options.revision, "drawing revision (default A)");
  command.add_option("--drawn-by", options.drawn_by, "title blocks: drawn by");
  command.add_option("--checked-by", options.checked_by, "title blocks: checked by");
  command.add_option("--drawing-prefix", options.drawing_prefix, "drawing numbers PREFIX-001 … (default TS)");
  command.add_option("--date", options.date, "issue date YYYY-MM-DD (default: project file, SOURCE_DATE_EPOCH, today)");
  command.add_option("--glass-makeup", options.glass_makeup, "glass make-up stated on drawings and schedule");
  command.add_option("--sheet-trim", options.sheet_trim, "edge trim kept clear on stock sheets")->capture_default_str();
  command.add_option("--zone-size", options.zone_size, "panels per installation zone")->capture_default_str();
}

void add_fabricate_command(CLI::App& app) {
  auto options = std::make_shared<FabricateOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("fabricate", "write the fabrication package of a run folder");
  command->add_option("RUN", options->run_folder, "run folder written by rationalize or cluster")->required();
  command->add_option("-o,--output", options->output, "package folder to write")->required();
  command->add_option("--joint", options->joint, "joint width (cut outline inset by half)")->capture_default_str();
  command->add_option("--kerf", options->kerf, "saw kerf between parts on a sheet")->capture_default_str();
  command->add_option("--sheet", options->sheet, "stock sheet WIDTHxHEIGHT")->capture_default_str();
  command->add_option("--project", options->project, "project name for title blocks")->capture_default_str();
  command->add_option("--glass-thickness", options->glass_thickness, "glass thickness")->capture_default_str();
  command->add_option("--dxf-version", options->dxf_version, "DXF flavour: r2000 or r12")->capture_default_str();
  command->add_flag("--gpu-instancing", options->gpu_instancing, "glTF with EXT_mesh_gpu_instancing");
  command->add_flag("--ifc,!--no-ifc", options->ifc, "write assembly.ifc (IFC4; default on)");
  command->add_option("--member-section", options->member_section, "member WIDTHxDEPTH in assembly.ifc")
      ->capture_default_str();
  command->add_option("--member-tolerance", options->member_tolerance, "member lengths within this share a type")
      ->capture_default_str();
  command->add_option("--tolerance", options->tolerance, "ε for the joint audit (default: the run's)");
  command->add_option("--joint-min", options->joint_min, "least glass-to-glass joint width allowed (default: half --joint)");
  command->add_option("--joint-max", options->joint_max, "largest glass-to-glass joint width allowed (default: 1.5 × --joint)");
  command->add_option("--threads", options->threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  add_drawing_set_flags(*command, *options);
  command->add_flag("--quiet", options->quiet, "no progress on stderr");
  command->add_flag("--json", *json, "print the audit summary as one JSON object on stdout");
  command->callback([options, json] {
    const FabricateResult result = run_fabricate(*options);
    const AuditSummary& a = result.package.audit;
    if (!options->quiet) {
      std::cerr << "wrote " << options->output << ": " << a.panels << " panels, " << a.types << " types, "
                << a.joints << " joints: " << (a.pass ? "PASS" : "FAIL") << '\n';
      for (const std::string& line : audit_check_lines(a, result.package.job.units)) std::cerr << "  " << line << '\n';
    }
    if (*json) {
      nlohmann::ordered_json out;
      out["package"] = options->output;
      out["pass"] = a.pass;
      out["panels"] = a.panels;
      out["types"] = a.types;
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
