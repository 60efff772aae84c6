#include "cli/fabricate_command.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <tuple>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/parallel_invoke.h>

#include "cli/commands.h"
#include "cli/audit_lines.h"
#include "cli/common.h"
#include "core/errors.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "formats/atomic_output.h"
#include "formats/run_folder.h"
#include "formats/write_assembly_glb.h"
#include "formats/write_assembly_ifc.h"
#include "formats/write_cutting_plans.h"
#include "formats/write_drawings.h"
#include "formats/write_package_tables.h"
#include "formats/write_report_html.h"
#include "formats/write_schedule_xlsx.h"

namespace tessella {
namespace {

// "3210x6000mm" → {3210, 6000} mm; a unit on the second number applies to both.
std::pair<double, double> parse_sheet_mm(const std::string& text) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size())
    throw InvalidInput("--sheet '" + text + "' must be WIDTHxHEIGHT, e.g. 3210x6000mm");
  std::string width = text.substr(0, x), height = text.substr(x + 1);
  size_t unit = height.size();
  while (unit > 0 && std::isalpha(static_cast<unsigned char>(height[unit - 1]))) --unit;
  if (!width.empty() && std::isdigit(static_cast<unsigned char>(width.back()))) width += height.substr(unit);
  const double w = parse_length_mm(width), h = parse_length_mm(height);
  if (!(w > 0) || !(h > 0)) throw InvalidInput("--sheet '" + text + "' must have positive sides");
  return {w, h};
}

double parse_positive_mm(const std::string& text, const char* flag, bool allow_zero) {
  double mm = 0;
  try {
    mm = parse_length_mm(text);
  } catch (const InvalidInput& error) {
    throw InvalidInput(std::string(flag) + ": " + error.what());
  }
  if (!(mm > 0) && !(allow_zero && mm == 0))
    throw InvalidInput(std::string(flag) + " '" + text + "' must be " + (allow_zero ? "non-negative" : "positive"));
  return mm;
}

// "60x120mm" → {60, 120}: a member's width (across the surface) and depth (along its normal).
std::pair<double, double> parse_member_section_mm(const std::string& text) {
  try {
    return parse_sheet_mm(text);
  } catch (const InvalidInput&) {
    throw InvalidInput("--member-section '" + text + "' must be WIDTHxDEPTH with positive sides, e.g. 60x120mm");
  }
}

// The run's options say whether panels may be turned over (`--no-mirror` of rationalize).
bool run_allows_mirror(const std::string& options_json) {
  const nlohmann::json options = nlohmann::json::parse(options_json, nullptr, false);
  if (!options.is_object()) return true;
  if (options.contains("no_mirror") && options["no_mirror"].is_boolean()) return !options["no_mirror"].get<bool>();
  if (options.contains("allow_mirror") && options["allow_mirror"].is_boolean())
    return options["allow_mirror"].get<bool>();
  return true;
}

}  // namespace

void write_package_exports(const std::filesystem::path& folder, const Package& package,
                           const ExportSettings& settings) {
  const DxfVersion dxf = settings.dxf_version == "r12" ? DxfVersion::r12 : DxfVersion::r2000;
  const CuttingPlan plan = cutting_plan(package);
  // Each writer reads the package and writes only its own files, so the schedule (the longest)
  // runs beside the others; the bytes do not depend on the order (--threads 1 runs them in turn).
  tbb::parallel_invoke(
      [&] { write_schedule_xlsx((folder / "schedule.xlsx").string(), package, {.cutting_plan = &plan}); },
      [&] {
        DrawingOptions drawing;
        drawing.dxf_version = dxf;
        write_drawings(package, folder / "drawings", drawing);
        CuttingPlanFilesOptions sheets;
        sheets.dxf_version = dxf;
        write_cutting_plans(package, plan, folder / "cutting", sheets);
        write_assembly_glb((folder / "assembly.glb").string(), package, {.gpu_instancing = settings.gpu_instancing});
        write_report_html((folder / "report.html").string(), package, {.links_ifc = settings.ifc});
      },
      [&] {
        if (!settings.ifc) return;
        write_assembly_ifc((folder / "assembly.ifc").string(), package, plan,
                           {.member_width_mm = settings.member_width_mm,
                            .member_depth_mm = settings.member_depth_mm,
                            .timestamp_unix = settings.timestamp_unix});
      });
}

namespace {

// Reproducible builds' convention (reproducible-builds.org): SOURCE_DATE_EPOCH, when set, is the
// time stamp to write; otherwise a fixed epoch, never the clock, so reruns give the same bytes.
std::int64_t source_date_epoch() {
  const char* text = std::getenv("SOURCE_DATE_EPOCH");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const long long seconds = std::strtoll(text, &end, 10);
  if (*end != '\0' || seconds < 0)
    throw InvalidInput(std::string("SOURCE_DATE_EPOCH '") + text + "' must be a non-negative whole number of seconds");
  return seconds;
}

JobInfo parse_job(const FabricateOptions& options, double& member_tolerance_mm) {
  if (options.output.empty()) throw InvalidInput("fabricate: give an output folder with -o");
  if (options.dxf_version != "r2000" && options.dxf_version != "r12")
    throw InvalidInput("--dxf-version '" + options.dxf_version + "' must be r2000 or r12");
  JobInfo job;
  job.joint_width_mm = parse_positive_mm(options.joint, "--joint", true);
  job.kerf_mm = parse_positive_mm(options.kerf, "--kerf", true);
  job.glass_thickness_mm = parse_positive_mm(options.glass_thickness, "--glass-thickness", false);
  std::tie(job.sheet_width_mm, job.sheet_height_mm) = parse_sheet_mm(options.sheet);
  member_tolerance_mm = parse_positive_mm(options.member_tolerance, "--member-tolerance", true);
  parse_member_section_mm(options.member_section);
  source_date_epoch();
  job.project_name = options.project;
  job.tool_version = TESSELLA_VERSION;
  check_output_folder(options.output);
  return job;
}

}  // namespace

void check_fabricate_options(const FabricateOptions& options) {
  double member_tolerance_mm = 0;
  parse_job(options, member_tolerance_mm);
}

FabricateResult run_fabricate(const FabricateOptions& options) {
  if (options.run_folder.empty()) throw InvalidInput("fabricate: give a RUN folder");
  double member_tolerance_mm = 0;
  JobInfo job = parse_job(options, member_tolerance_mm);
  ThreadLimit threads(options.threads);

  RunFolder run = read_run_folder(options.run_folder);
  const RunInfo& info = run.info;
  const Tolerance tolerance = options.tolerance.empty() ? info.tolerance : parse_tolerance(options.tolerance, info.units);
  // Drawings, schedule and report name the input by its file name (its SHA-256 identifies it), so
  // that they are byte-identical whatever path or working directory it was given from;
  // rationalization.json keeps the path as given.
  job.input_path = std::filesystem::path(info.input_path).filename().string();
  job.input_sha256 = info.input_sha256;
  job.units = info.units;

  FabricateResult result;
  const double joint_min_mm = options.joint_min.empty() ? -1.0 : parse_positive_mm(options.joint_min, "--joint-min", true);
  const double joint_max_mm = options.joint_max.empty() ? -1.0 : parse_positive_mm(options.joint_max, "--joint-max", false);
  result.package = build_package(run.panelization,
                                 {.tolerance = tolerance,
                                  .diagonal = info.input_diagonal,
                                  .member_tolerance_mm = member_tolerance_mm,
                                  .allow_mirror = run_allows_mirror(info.options_json),
                                  .surface_dev_max = std::max(info.surface_dev_max, info.boundary_dev_max),
                                  .surface_dev_mean = info.surface_dev_mean,
                                  .surface_tolerance = info.surface_tolerance.value > 0
                                                           ? info.surface_tolerance.absolute(info.input_diagonal)
                                                           : 0.0,
                                  .joint_min_mm = joint_min_mm,
                                  .joint_max_mm = joint_max_mm,
                                  .job = job});
  Package& package = result.package;
  package.vertex_surface_dev = info.vertex_surface_dev;
  package.sweep = info.sweep;
  package.history = info.history;
  package.result_iteration = info.result_iteration;
  result.pass = package.audit.pass;

  StagedFolder staged(options.output);
  tbb::parallel_invoke(
      [&] {
        write_run_folder(staged.staging().string(), {.panelization = package.panelization, .info = info});
        write_package_tables(staged.staging().string(), package);
      },
      [&] {
        const auto [member_width_mm, member_depth_mm] = parse_member_section_mm(options.member_section);
        write_package_exports(staged.staging(), package,
                              {.dxf_version = options.dxf_version,
                               .gpu_instancing = options.gpu_instancing,
                               .ifc = options.ifc,
                               .member_width_mm = member_width_mm,
                               .member_depth_mm = member_depth_mm,
                               .timestamp_unix = source_date_epoch()});
      });
  staged.commit();
  return result;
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
  command->add_flag("--quiet", options->quiet, "no progress on stderr");
  command->add_flag("--json", *json, "print the audit summary as one JSON object on stdout");
  command->callback([options, json] {
    const FabricateResult result = run_fabricate(*options);
    const AuditSummary& a = result.package.audit;
    const double mm = metres_per_unit(result.package.job.units) * 1000.0;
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
