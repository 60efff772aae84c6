#include "cli/fabricate_command.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <filesystem>
#include <iostream>
#include <limits>
#include <tuple>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/audit_lines.h"
#include "cli/common.h"
#include "cli/make_package.h"
#include "core/errors.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "formats/run_folder.h"
#include "formats/read_project_file.h"
#include "formats/write_drawing_set_pdf.h"
#include "formats/write_package.h"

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
  double w = 0, h = 0;
  try {
    w = parse_length_mm(width, "width");
    h = parse_length_mm(height, "height");
  } catch (const InvalidInput& error) {
    throw InvalidInput("--sheet '" + text + "': " + error.what() + " (e.g. 3210x6000mm)");
  }
  if (!(w > 0) || !(h > 0)) throw InvalidInput("--sheet '" + text + "' must have positive sides");
  return {w, h};
}

double parse_positive_mm(const std::string& text, const char* flag, bool allow_zero) {
  return parse_length_option(flag, text, allow_zero);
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


SheetSize parse_sheet_size(const std::string& text) {
  std::string upper;
  for (const char c : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "A0") return SheetSize::a0;
  if (upper == "A1") return SheetSize::a1;
  if (upper == "A2") return SheetSize::a2;
  if (upper == "A3") return SheetSize::a3;
  throw InvalidInput("--sheet-size '" + text + "' must be A0, A1, A2 or A3");
}

// The issue date: the option, else the project file's, else SOURCE_DATE_EPOCH's (reproducible
// builds), else today's in UTC — so reruns on one day, or with either set, give the same bytes.
std::string resolve_date(const std::string& option, const std::optional<std::string>& from_file) {
  if (!option.empty()) {
    if (!is_iso_date(option)) throw InvalidInput("--date '" + option + "' must be YYYY-MM-DD");
    return option;
  }
  if (from_file) return *from_file;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (*end != '\0') throw InvalidInput(std::string("SOURCE_DATE_EPOCH '") + epoch + "' must be an integer");
    return iso_date_of_epoch(seconds);
  }
  return iso_date_of_epoch(static_cast<long long>(std::time(nullptr)));
}

void apply_title_block(const FabricateOptions& options, JobInfo& job) {
  ProjectFile file;
  if (!options.project_file.empty()) file = read_project_file(options.project_file);
  const auto pick = [](const std::string& option, const std::optional<std::string>& from_file,
                       const std::string& fallback) {
    return !option.empty() ? option : from_file ? *from_file : fallback;
  };
  job.project_name = options.project != "tessella" ? options.project : file.project.value_or(options.project);
  job.client = pick(options.client, file.client, "");
  job.revision = pick(options.revision, file.revision, "A");
  job.drawn_by = pick(options.drawn_by, file.drawn_by, "");
  job.checked_by = pick(options.checked_by, file.checked_by, "");
  job.drawing_prefix = pick(options.drawing_prefix, file.drawing_prefix, "TS");
  job.glass_makeup = pick(options.glass_makeup, file.glass_makeup, "");
  job.issue_date = resolve_date(options.date, file.date);
  // Title-block text goes into DXF group values, SVG, PDF and the schedule: one line each.
  for (const auto& [what, text] : {std::pair<const char*, const std::string&>{"--project", job.project_name},
                                   {"--client", job.client}, {"--revision", job.revision},
                                   {"--drawn-by", job.drawn_by}, {"--checked-by", job.checked_by},
                                   {"--drawing-prefix", job.drawing_prefix}, {"--glass-makeup", job.glass_makeup}})
    for (const char c : text)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        throw InvalidInput(std::string(what) + " must be one line of text without control characters");
}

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
  parse_sheet_size(options.sheet_size);
  parse_positive_mm(options.sheet_trim, "--sheet-trim", true);
  if (options.zone_size < 1) throw InvalidInput("--zone-size must be at least 1");
  if (!options.joint_min.empty()) parse_positive_mm(options.joint_min, "--joint-min", true);
  if (!options.joint_max.empty()) parse_positive_mm(options.joint_max, "--joint-max", false);
  apply_title_block(options, job);
  check_output_folder(options.output);
  return job;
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
  double member_tolerance_mm = 0;
  JobInfo job = parse_job(options, member_tolerance_mm);
  job.units = units;
  const double margin_mm = parse_positive_mm(options.sheet_trim, "--sheet-trim", true);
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
                     ", edges " + edges + ") cannot be cut with a " + options.joint + " joint from a " + options.sheet +
                     " sheet; " + fit_hint(units));
}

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
  const Tolerance tolerance =
      options.tolerance.empty() ? info.tolerance : parse_tolerance_option("--tolerance", options.tolerance, info.units);
  // Drawings, schedule and report name the input by its file name (its SHA-256 identifies it), so
  // that they are byte-identical whatever path or working directory it was given from;
  // rationalization.json keeps the path as given.
  job.input_path = std::filesystem::path(info.input_path).filename().string();
  job.input_sha256 = info.input_sha256;
  job.units = info.units;

  const bool allow_mirror = run_allows_mirror(info.options_json);
  job.allow_mirror = allow_mirror;
  const double joint_min_mm = options.joint_min.empty() ? -1.0 : parse_positive_mm(options.joint_min, "--joint-min", true);
  const double joint_max_mm = options.joint_max.empty() ? -1.0 : parse_positive_mm(options.joint_max, "--joint-max", false);
  const auto [member_width_mm, member_depth_mm] = parse_member_section_mm(options.member_section);
  const SheetSize sheet_size = parse_sheet_size(options.sheet_size);
  const auto area = drawing_area_mm(sheet_size);
  const FabricationRecord record{
      .build = {.tolerance = tolerance,
                .diagonal = info.input_diagonal,
                .member_tolerance_mm = member_tolerance_mm,
                .allow_mirror = allow_mirror,
                .surface_dev_max = std::max(info.surface_dev_max, info.boundary_dev_max),
                .surface_dev_mean = info.surface_dev_mean,
                .surface_tolerance =
                    info.surface_tolerance.value > 0 ? info.surface_tolerance.absolute(info.input_diagonal) : 0.0,
                .joint_min_mm = joint_min_mm,
                .joint_max_mm = joint_max_mm,
                .max_zone_panels = options.zone_size,
                .job = job},
      .cutting = {.edge_margin_mm = parse_positive_mm(options.sheet_trim, "--sheet-trim", true)},
      .key_plan = {.area_width_mm = area[0], .area_height_mm = area[1]},
      .exports = {.dxf_version = options.dxf_version == "r12" ? DxfVersion::r12 : DxfVersion::r2000,
                  .gpu_instancing = options.gpu_instancing,
                  .ifc = options.ifc,
                  .member_width_mm = member_width_mm,
                  .member_depth_mm = member_depth_mm,
                  .timestamp_unix = source_date_epoch(),
                  .sheet_size = sheet_size}};
  // The fabrication stage fails when geometry and settings disagree (a panel larger than the sheet,
  // a joint wider than a panel): say which run and input, and what to change.
  MadePackage made;
  try {
    made = make_package(run, record);
  } catch (const InvalidInput& error) {
    throw InvalidInput(options.run_folder + " (input " + job.input_path + "): " + error.what() + "; " +
                       fit_hint(job.units));
  }
  write_package(options.output, made.package, info, made.layouts, record.exports);
  FabricateResult result;
  result.package = std::move(made.package);
  result.open_seam_edges = info.open_seam_edges;
  result.pass = result.package.audit.pass;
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
  add_count_option(command, "--zone-size", options.zone_size, "panels per installation zone", 1,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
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
  add_count_option(*command, "--threads", options->threads, "worker threads (0: all cores)", 0,
                   std::numeric_limits<int>::max())
      ->capture_default_str();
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
      if (result.open_seam_edges > 0) std::cerr << open_seam_warning(result.open_seam_edges) << '\n';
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
