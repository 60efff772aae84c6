#include "package/fabrication_settings.h"

#include <algorithm>
#include <limits>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/shown_number.h"
#include "package/read_project_file.h"
#include "formats/write_drawing_set_pdf.h"

namespace tessella {
namespace {

// Physical bounds (issue 31): a float-glass jumbo is at most 6–18 m long; a joint, kerf, trim,
// glass, member section or tolerance past 10 m is a typo; title-block text is a line, not a file.
constexpr double kMaxStockSideMm = 30'000.0;
constexpr double kMaxPartLengthMm = 10'000.0;
constexpr std::size_t kMaxTitleTextBytes = 200;

std::string fixed_mm(double mm) { return shown_number(mm) + " mm"; }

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

// "3210x6000mm,3210x2250mm" → the stock sizes, jumbo first.
std::vector<StockSize> parse_stock_sizes(const std::string& text) {
  std::vector<StockSize> sizes;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      const auto [w, h] = parse_sheet_mm(item);
      sizes.push_back({w, h});
    } catch (const InvalidInput& error) {
      if (item == text) throw;
      throw InvalidInput("--sheet '" + text + "': " + error.what());
    }
    if (comma == std::string::npos) return sizes;
    start = comma + 1;
  }
}

// "60x120mm" → {60, 120}: a member's width (across the surface) and depth (along its normal).
std::pair<double, double> parse_member_section_mm(const std::string& text) {
  try {
    return parse_sheet_mm(text);
  } catch (const InvalidInput&) {
    throw InvalidInput("--member-section '" + text + "' must be WIDTHxDEPTH with positive sides, e.g. 60x120mm");
  }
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

TypeSheets parse_type_sheets(const std::string& text) {
  if (text == "packed") return TypeSheets::packed;
  if (text == "one") return TypeSheets::one;
  throw InvalidInput("--type-sheets '" + text + "' must be packed or one");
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

bool is_one_line(const std::string& text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

// Lengths that parse can still be no physical setting (issue 31): refused here, before any work,
// naming the option, rather than turning a check off (`--joint 0mm` would pass clashing glass) or
// writing NaN coordinates (`--kerf 1e308mm`).
void check_physical_bounds(const FabricationSettings& options, const FabricationPlan& plan, double member_width_mm,
                           double member_depth_mm) {
  const JobInfo& job = plan.job;
  double shortest_side = std::numeric_limits<double>::infinity();
  for (const StockSize& size : job.stock_sizes) {
    if (size.width_mm > kMaxStockSideMm || size.height_mm > kMaxStockSideMm)
      throw InvalidInput("--sheet '" + options.sheet + "': a side above " + fixed_mm(kMaxStockSideMm) +
                         " is no stock sheet");
    shortest_side = std::min({shortest_side, size.width_mm, size.height_mm});
  }
  if (!(job.joint_width_mm > 0))
    throw InvalidInput("--joint '" + options.joint + "' must be positive: the clash and joint-width checks need it");
  const auto below_half_sheet = [&](const char* flag, const std::string& text, double mm) {
    if (!(2 * mm < shortest_side))
      throw InvalidInput(std::string(flag) + " '" + text + "' must be less than half the shortest stock-sheet side (" +
                         fixed_mm(shortest_side) + ")");
  };
  below_half_sheet("--joint", options.joint, job.joint_width_mm);
  below_half_sheet("--kerf", options.kerf, job.kerf_mm);
  below_half_sheet("--sheet-trim", options.sheet_trim, plan.sheet_trim_mm);
  const auto [joint_min, joint_max] = allowed_joint_range(job.joint_width_mm, plan.joint_min_mm, plan.joint_max_mm);
  if (!(joint_min <= job.joint_width_mm && job.joint_width_mm <= joint_max))
    throw InvalidInput("--joint-min " + fixed_mm(joint_min) + ", --joint " + fixed_mm(job.joint_width_mm) + " and --joint-max " +
                       fixed_mm(joint_max) + " must satisfy joint-min <= joint <= joint-max");
  for (const auto& [flag, text, mm] : {std::tuple<const char*, const std::string&, double>{"--glass-thickness", options.glass_thickness, job.glass_thickness_mm},
                                       {"--member-tolerance", options.member_tolerance, plan.member_tolerance_mm},
                                       {"--member-section", options.member_section, std::max(member_width_mm, member_depth_mm)}})
    if (!(mm <= kMaxPartLengthMm))
      throw InvalidInput(std::string(flag) + " '" + text + "' must be at most " + fixed_mm(kMaxPartLengthMm));
}

void apply_title_block(const FabricationSettings& options, JobInfo& job) {
  ProjectFile file;
  if (!options.project_file.empty()) file = read_project_file(options.project_file);
  const auto pick = [](const std::string& option, const std::optional<std::string>& from_file,
                       const std::string& fallback) {
    return !option.empty() ? option : from_file ? *from_file : fallback;
  };
  job.project_name = options.project != "tessella" ? options.project : file.project.value_or(options.project);
  job.client = pick(options.client, file.client, "");
  job.revision = pick(options.revision, file.revision, file.revisions.empty() ? "A" : file.revisions.back().revision);
  job.status = pick(options.status, file.status, "PRELIMINARY");
  job.revisions = file.revisions;
  job.drawn_by = pick(options.drawn_by, file.drawn_by, "");
  job.checked_by = pick(options.checked_by, file.checked_by, "");
  job.drawing_prefix = pick(options.drawing_prefix, file.drawing_prefix, "TS");
  job.glass_makeup = pick(options.glass_makeup, file.glass_makeup, "");
  job.issue_date = resolve_date(options.date, file.date);
  // Title-block text goes into DXF group values, SVG, PDF and the schedule: one line each.
  for (const auto& [what, text] : {std::pair<const char*, const std::string&>{"--project", job.project_name},
                                   {"--client", job.client}, {"--revision", job.revision},
                                   {"--drawn-by", job.drawn_by}, {"--checked-by", job.checked_by},
                                   {"--status", job.status},
                                   {"--drawing-prefix", job.drawing_prefix}, {"--glass-makeup", job.glass_makeup}})
    if (!is_one_line(text)) throw InvalidInput(std::string(what) + " must be one line of text without control characters");
    else if (text.size() > kMaxTitleTextBytes)
      throw InvalidInput(std::string(what) + ": " + std::to_string(text.size()) + " characters; at most " +
                         std::to_string(kMaxTitleTextBytes) + " (it is printed in every title block)");
  for (const Revision& r : job.revisions)
    if (!is_one_line(r.revision) || !is_one_line(r.description))
      throw InvalidInput(options.project_file + ": revisions must be one line of text each, without control characters");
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

}  // namespace

// The run's options say whether panels may be turned over (`--no-mirror` of rationalize).
bool run_allows_mirror(const std::string& options_json) {
  const nlohmann::json options = nlohmann::json::parse(options_json, nullptr, false);
  if (!options.is_object()) return true;
  if (options.contains("no_mirror") && options["no_mirror"].is_boolean()) return !options["no_mirror"].get<bool>();
  if (options.contains("allow_mirror") && options["allow_mirror"].is_boolean())
    return options["allow_mirror"].get<bool>();
  return true;
}

// The order of the checks is the order of the messages a user sees first (the CLI's bad-input matrix).
FabricationPlan plan_fabrication(const FabricationSettings& options) {
  if (options.dxf_version != "r2000" && options.dxf_version != "r12")
    throw InvalidInput("--dxf-version '" + options.dxf_version + "' must be r2000 or r12");
  FabricationPlan plan;
  JobInfo& job = plan.job;
  job.joint_width_mm = parse_length_option("--joint", options.joint, true);
  job.kerf_mm = parse_length_option("--kerf", options.kerf, true);
  job.glass_thickness_mm = parse_length_option("--glass-thickness", options.glass_thickness, false);
  job.stock_sizes = parse_stock_sizes(options.sheet);
  plan.member_tolerance_mm = parse_length_option("--member-tolerance", options.member_tolerance, true);
  const auto [member_width_mm, member_depth_mm] = parse_member_section_mm(options.member_section);
  const std::int64_t timestamp = source_date_epoch();
  job.project_name = options.project;
  job.tool_version = TESSELLA_VERSION;
  const SheetSize sheet_size = parse_sheet_size(options.sheet_size);
  const TypeSheets type_sheets = parse_type_sheets(options.type_sheets);
  plan.sheet_trim_mm = parse_length_option("--sheet-trim", options.sheet_trim, true);
  if (options.zone_size < 1) throw InvalidInput("--zone-size must be at least 1");
  if (!options.joint_min.empty()) plan.joint_min_mm = parse_length_option("--joint-min", options.joint_min, true);
  if (!options.joint_max.empty()) plan.joint_max_mm = parse_length_option("--joint-max", options.joint_max, false);
  check_physical_bounds(options, plan, member_width_mm, member_depth_mm);
  apply_title_block(options, job);
  plan.exports = {.dxf_version = options.dxf_version == "r12" ? DxfVersion::r12 : DxfVersion::r2000,
                  .gpu_instancing = options.gpu_instancing,
                  .ifc = options.ifc,
                  .member_width_mm = member_width_mm,
                  .member_depth_mm = member_depth_mm,
                  .timestamp_unix = timestamp,
                  .sheet_size = sheet_size,
                  .type_sheets = type_sheets};
  return plan;
}

FabricationRecord fabrication_record(const RunFolder& run, const FabricationSettings& settings,
                                     const FabricationPlan& plan) {
  const RunRecord& info = run.info;
  const Tolerance tolerance = settings.tolerance.empty()
                                  ? info.tolerance
                                  : parse_tolerance_option("--tolerance", settings.tolerance, info.units);
  JobInfo job = plan.job;
  // Drawings, schedule and report name the input by its file name (its SHA-256 identifies it), so
  // that they are byte-identical whatever path or working directory it was given from;
  // rationalization.json keeps the path as given.
  job.input_path = std::filesystem::path(info.input_path).filename().string();
  job.input_sha256 = info.input_sha256;
  job.units = info.units;
  job.allow_mirror = run_allows_mirror(info.options_json);
  const auto area = drawing_area_mm(plan.exports.sheet_size);
  return {.build = {.tolerance = tolerance,
                    .diagonal = info.input_diagonal,
                    .member_tolerance_mm = plan.member_tolerance_mm,
                    .allow_mirror = job.allow_mirror,
                    .surface_dev_max = std::max(info.surface_dev_max, info.boundary_dev_max),
                    .surface_dev_mean = info.surface_dev_mean,
                    .surface_tolerance =
                        info.surface_tolerance.value > 0 ? info.surface_tolerance.absolute(info.input_diagonal) : 0.0,
                    .joint_min_mm = plan.joint_min_mm,
                    .joint_max_mm = plan.joint_max_mm,
                    .max_zone_panels = settings.zone_size,
                    .job = job},
          .cutting = {.edge_margin_mm = plan.sheet_trim_mm},
          .key_plan = {.area_width_mm = area[0], .area_height_mm = area[1]},
          .exports = plan.exports};
}

}  // namespace tessella
