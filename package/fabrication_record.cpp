#include "package/fabrication_record.h"

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/internal/strict_json.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json revisions_json(const std::vector<Revision>& revisions) {
  Json list = Json::array();
  for (const Revision& r : revisions)
    list.push_back({{"revision", r.revision}, {"date", r.date}, {"description", r.description}});
  return list;
}

Json stock_json(const std::vector<StockSize>& sizes) {
  Json list = Json::array();
  for (const StockSize& s : sizes) list.push_back({{"width_mm", s.width_mm}, {"height_mm", s.height_mm}});
  return list;
}

Json job_json(const JobInfo& job) {
  return {{"input_path", job.input_path},         {"input_sha256", job.input_sha256},
          {"tool_version", job.tool_version},     {"project_name", job.project_name},
          {"client", job.client},                 {"drawing_prefix", job.drawing_prefix},
          {"revision", job.revision},             {"issue_date", job.issue_date},
          {"drawn_by", job.drawn_by},             {"checked_by", job.checked_by},
          {"status", job.status},                 {"revisions", revisions_json(job.revisions)},
          {"glass_makeup", job.glass_makeup},     {"allow_mirror", job.allow_mirror},
          {"units", unit_name(job.units)},        {"joint_width_mm", job.joint_width_mm},
          {"kerf_mm", job.kerf_mm},               {"glass_thickness_mm", job.glass_thickness_mm},
          {"stock_sizes", stock_json(job.stock_sizes)}};
}

const char* sheet_size_name(SheetSize size) { return sheet_format(size).name; }

// Field access that names the file and the field in every message.
struct Reader {
  std::string path;
  const Json& at(const Json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key)) throw InvalidInput(path + ": missing '" + key + "'");
    return object[key];
  }
  double real(const Json& object, const char* key) const {
    const Json& value = at(object, key);
    if (!value.is_number()) throw InvalidInput(path + ": '" + key + "' is not a number");
    return value.get<double>();
  }
  long long integer(const Json& object, const char* key) const {
    const Json& value = at(object, key);
    if (!value.is_number_integer()) throw InvalidInput(path + ": '" + key + "' is not a whole number");
    return value.get<long long>();
  }
  bool flag(const Json& object, const char* key) const {
    const Json& value = at(object, key);
    if (!value.is_boolean()) throw InvalidInput(path + ": '" + key + "' is not true or false");
    return value.get<bool>();
  }
  std::string text(const Json& object, const char* key) const {
    const Json& value = at(object, key);
    if (!value.is_string()) throw InvalidInput(path + ": '" + key + "' is not text");
    return value.get<std::string>();
  }
};

JobInfo read_job(const Reader& r, const Json& j) {
  JobInfo job;
  job.input_path = r.text(j, "input_path");
  job.input_sha256 = r.text(j, "input_sha256");
  job.tool_version = r.text(j, "tool_version");
  job.project_name = r.text(j, "project_name");
  job.client = r.text(j, "client");
  job.drawing_prefix = r.text(j, "drawing_prefix");
  job.revision = r.text(j, "revision");
  job.issue_date = r.text(j, "issue_date");
  job.drawn_by = r.text(j, "drawn_by");
  job.checked_by = r.text(j, "checked_by");
  // Packages from before the issue status and the revision history: the defaults.
  if (j.contains("status")) job.status = r.text(j, "status");
  if (j.contains("revisions")) {
    const Json& list = r.at(j, "revisions");
    if (!list.is_array()) throw InvalidInput(r.path + ": 'revisions' is not a list");
    for (const Json& entry : list)
      job.revisions.push_back({r.text(entry, "revision"), r.text(entry, "date"), r.text(entry, "description")});
  }
  job.glass_makeup = r.text(j, "glass_makeup");
  job.allow_mirror = r.flag(j, "allow_mirror");
  try {
    job.units = parse_length_unit(r.text(j, "units"));
  } catch (const InvalidInput& error) {
    throw InvalidInput(r.path + ": units: " + error.what());
  }
  job.joint_width_mm = r.real(j, "joint_width_mm");
  job.kerf_mm = r.real(j, "kerf_mm");
  job.glass_thickness_mm = r.real(j, "glass_thickness_mm");
  // A package from before the sheet list names one size.
  if (j.contains("stock_sizes")) {
    const Json& list = r.at(j, "stock_sizes");
    if (!list.is_array() || list.empty()) throw InvalidInput(r.path + ": 'stock_sizes' is not a list of sizes");
    job.stock_sizes.clear();
    for (const Json& size : list) job.stock_sizes.push_back({r.real(size, "width_mm"), r.real(size, "height_mm")});
  } else {
    job.stock_sizes = {{r.real(j, "sheet_width_mm"), r.real(j, "sheet_height_mm")}};
  }
  return job;
}

SheetSize read_sheet_size(const Reader& r, const std::string& name) {
  for (SheetSize size : {SheetSize::a0, SheetSize::a1, SheetSize::a2, SheetSize::a3})
    if (name == sheet_size_name(size)) return size;
  throw InvalidInput(r.path + ": sheet_size '" + name + "' is not A0, A1, A2 or A3");
}

// A package from before `--type-sheets` drew one type per sheet.
TypeSheets read_type_sheets(const Reader& r, const Json& exports) {
  if (!exports.contains("type_sheets")) return TypeSheets::one;
  const std::string name = r.text(exports, "type_sheets");
  if (name == "packed") return TypeSheets::packed;
  if (name == "one") return TypeSheets::one;
  throw InvalidInput(r.path + ": type_sheets '" + name + "' is not packed or one");
}

}  // namespace

void write_fabrication_record(const fs::path& path, const FabricationRecord& record) {
  const PackageOptions& b = record.build;
  Json json;
  json["format_version"] = 1;
  json["build"] = {{"tolerance", {{"value", b.tolerance.value}, {"is_relative", b.tolerance.is_relative}}},
                   {"diagonal", b.diagonal},
                   {"member_tolerance_mm", b.member_tolerance_mm},
                   {"allow_mirror", b.allow_mirror},
                   {"surface_dev_max", b.surface_dev_max},
                   {"surface_dev_mean", b.surface_dev_mean},
                   {"surface_tolerance", b.surface_tolerance},
                   {"joint_min_mm", b.joint_min_mm},
                   {"joint_max_mm", b.joint_max_mm},
                   {"max_zone_panels", b.max_zone_panels}};
  json["job"] = job_json(b.job);
  json["cutting_plan"] = {{"edge_margin_mm", record.cutting.edge_margin_mm}};
  json["key_plan"] = {{"area_width_mm", record.key_plan.area_width_mm},
                      {"area_height_mm", record.key_plan.area_height_mm},
                      {"label_room_mm", record.key_plan.label_room_mm}};
  const ExportSettings& e = record.exports;
  json["exports"] = {{"dxf_version", e.dxf_version == DxfVersion::r12 ? "r12" : "r2000"},
                     {"gpu_instancing", e.gpu_instancing},
                     {"ifc", e.ifc},
                     {"member_width_mm", e.member_width_mm},
                     {"member_depth_mm", e.member_depth_mm},
                     {"timestamp_unix", e.timestamp_unix},
                     {"sheet_size", sheet_size_name(e.sheet_size)},
                     {"type_sheets", e.type_sheets == TypeSheets::one ? "one" : "packed"}};
  write_file_atomically(path, json.dump(1) + "\n");
}

FabricationRecord read_fabrication_record(const fs::path& path) {
  const Reader r{path.string()};
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw InvalidInput(r.path + ": missing");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(r.path + ": cannot open for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Json json = internal::parse_json_strictly(bytes, r.path);
  if (!json.is_object()) throw InvalidInput(r.path + ": not a JSON object");
  if (r.integer(json, "format_version") != 1) throw InvalidInput(r.path + ": format_version is not 1");
  FabricationRecord record;
  const Json& b = r.at(json, "build");
  const Json& tolerance = r.at(b, "tolerance");
  record.build.tolerance = {.value = r.real(tolerance, "value"), .is_relative = r.flag(tolerance, "is_relative")};
  record.build.diagonal = r.real(b, "diagonal");
  record.build.member_tolerance_mm = r.real(b, "member_tolerance_mm");
  record.build.allow_mirror = r.flag(b, "allow_mirror");
  record.build.surface_dev_max = r.real(b, "surface_dev_max");
  record.build.surface_dev_mean = r.real(b, "surface_dev_mean");
  record.build.surface_tolerance = r.real(b, "surface_tolerance");
  record.build.joint_min_mm = r.real(b, "joint_min_mm");
  record.build.joint_max_mm = r.real(b, "joint_max_mm");
  record.build.max_zone_panels = static_cast<int>(r.integer(b, "max_zone_panels"));
  record.build.job = read_job(r, r.at(json, "job"));
  const Json& cutting = r.at(json, "cutting_plan");
  record.cutting = {.edge_margin_mm = r.real(cutting, "edge_margin_mm")};  // an old file's guillotine_depth is unused
  const Json& key = r.at(json, "key_plan");
  record.key_plan = {.area_width_mm = r.real(key, "area_width_mm"),
                     .area_height_mm = r.real(key, "area_height_mm"),
                     .label_room_mm = r.real(key, "label_room_mm")};
  const Json& e = r.at(json, "exports");
  const std::string dxf = r.text(e, "dxf_version");
  if (dxf != "r2000" && dxf != "r12") throw InvalidInput(r.path + ": dxf_version '" + dxf + "' is not r2000 or r12");
  record.exports = {.dxf_version = dxf == "r12" ? DxfVersion::r12 : DxfVersion::r2000,
                    .gpu_instancing = r.flag(e, "gpu_instancing"),
                    .ifc = r.flag(e, "ifc"),
                    .member_width_mm = r.real(e, "member_width_mm"),
                    .member_depth_mm = r.real(e, "member_depth_mm"),
                    .timestamp_unix = r.integer(e, "timestamp_unix"),
                    .sheet_size = read_sheet_size(r, r.text(e, "sheet_size")),
                    .type_sheets = read_type_sheets(r, e)};
  return record;
}

}  // namespace tessella
