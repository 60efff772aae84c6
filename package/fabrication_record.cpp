#include "package/fabrication_record.h"

#include <array>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/internal/json_fields.h"

// fabrication.json by one field table, as rationalization.json and audit.json are: each section's
// fields are listed once (visit_*), and the writer and the reader both walk the list
// (package/internal/json_fields.h); this file adds the lists of records and the named choices.

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using internal::FieldReader;
using internal::FieldWriter;
using internal::JsonReader;
using internal::Presence;
using internal::shown;

/// An enum written by name; `names` lists every value.
template <class Enum, size_t N>
struct Choice {
  Enum& value;
  const std::array<std::pair<std::remove_const_t<Enum>, const char*>, N>& names;
};

constexpr std::array<std::pair<DxfVersion, const char*>, 2> dxf_names{{{DxfVersion::r2000, "r2000"},
                                                                      {DxfVersion::r12, "r12"}}};
constexpr std::array<std::pair<SheetSize, const char*>, 4> sheet_size_names{
    {{SheetSize::a0, "A0"}, {SheetSize::a1, "A1"}, {SheetSize::a2, "A2"}, {SheetSize::a3, "A3"}}};
constexpr std::array<std::pair<TypeSheets, const char*>, 2> type_sheet_names{{{TypeSheets::packed, "packed"},
                                                                             {TypeSheets::one, "one"}}};

template <class Options, class Visit>  // PackageOptions or const PackageOptions
void visit_build(Options& b, Visit&& visit) {
  visit("tolerance", b.tolerance, Presence::required);
  visit("diagonal", b.diagonal, Presence::required);
  visit("member_tolerance_mm", b.member_tolerance_mm, Presence::required);
  visit("allow_mirror", b.allow_mirror, Presence::required);
  visit("surface_dev_max", b.surface_dev_max, Presence::required);
  visit("surface_dev_mean", b.surface_dev_mean, Presence::required);
  visit("surface_tolerance", b.surface_tolerance, Presence::required);
  visit("joint_min_mm", b.joint_min_mm, Presence::required);
  visit("joint_max_mm", b.joint_max_mm, Presence::required);
  visit("max_zone_panels", b.max_zone_panels, Presence::required);
}

template <class Job, class Visit>  // JobInfo or const JobInfo
void visit_job(Job& job, Visit&& visit) {
  visit("input_path", job.input_path, Presence::required);
  visit("input_sha256", job.input_sha256, Presence::required);
  visit("tool_version", job.tool_version, Presence::required);
  visit("project_name", job.project_name, Presence::required);
  visit("client", job.client, Presence::required);
  visit("drawing_prefix", job.drawing_prefix, Presence::required);
  visit("revision", job.revision, Presence::required);
  visit("issue_date", job.issue_date, Presence::required);
  visit("drawn_by", job.drawn_by, Presence::required);
  visit("checked_by", job.checked_by, Presence::required);
  // Packages from before the issue status and the revision history lack them: the defaults.
  visit("status", job.status, Presence::optional);
  visit("revisions", job.revisions, Presence::optional);
  visit("glass_makeup", job.glass_makeup, Presence::required);
  visit("allow_mirror", job.allow_mirror, Presence::required);
  visit("units", job.units, Presence::required);
  visit("joint_width_mm", job.joint_width_mm, Presence::required);
  visit("kerf_mm", job.kerf_mm, Presence::required);
  visit("glass_thickness_mm", job.glass_thickness_mm, Presence::required);
  visit("stock_sizes", job.stock_sizes, Presence::optional);  // older packages: one sheet_width/height_mm
}

template <class Record, class Visit>  // FabricationRecord or const FabricationRecord
void visit_layouts(Record& r, Visit&& visit_cutting, Visit&& visit_key_plan) {
  visit_cutting("edge_margin_mm", r.cutting.edge_margin_mm, Presence::required);  // an old file's guillotine_depth is unused
  visit_key_plan("area_width_mm", r.key_plan.area_width_mm, Presence::required);
  visit_key_plan("area_height_mm", r.key_plan.area_height_mm, Presence::required);
  visit_key_plan("label_room_mm", r.key_plan.label_room_mm, Presence::required);
}

template <class Exports, class Visit>  // ExportSettings or const ExportSettings
void visit_exports(Exports& e, Visit&& visit) {
  visit("dxf_version", Choice{e.dxf_version, dxf_names}, Presence::required);
  visit("gpu_instancing", e.gpu_instancing, Presence::required);
  visit("ifc", e.ifc, Presence::required);
  visit("member_width_mm", e.member_width_mm, Presence::required);
  visit("member_depth_mm", e.member_depth_mm, Presence::required);
  visit("timestamp_unix", e.timestamp_unix, Presence::required);
  visit("sheet_size", Choice{e.sheet_size, sheet_size_names}, Presence::required);
  visit("type_sheets", Choice{e.type_sheets, type_sheet_names}, Presence::optional);  // older: one per sheet
}

// --- writing --------------------------------------------------------------------------------

struct RecordWriter : FieldWriter {
  using FieldWriter::operator();
  void operator()(const char* key, const Tolerance& t, Presence) const {
    object[key] = {{"value", t.value}, {"is_relative", t.is_relative}};
  }
  void operator()(const char* key, const std::vector<Revision>& revisions, Presence) const {
    Json list = Json::array();
    for (const Revision& r : revisions)
      list.push_back({{"revision", r.revision}, {"date", r.date}, {"description", r.description}});
    object[key] = std::move(list);
  }
  void operator()(const char* key, const std::vector<StockSize>& sizes, Presence) const {
    Json list = Json::array();
    for (const StockSize& s : sizes) list.push_back({{"width_mm", s.width_mm}, {"height_mm", s.height_mm}});
    object[key] = std::move(list);
  }
  template <class Enum, size_t N>
  void operator()(const char* key, const Choice<Enum, N>& choice, Presence) const {
    for (const auto& [value, name] : choice.names)
      if (value == choice.value) object[key] = name;
  }
};

template <class Fields>
Json section_json(Fields&& visit_fields) {
  Json j = Json::object();
  visit_fields(RecordWriter{{j}});
  return j;
}

// --- reading --------------------------------------------------------------------------------

struct RecordReader : FieldReader {
  using FieldReader::operator();
  bool absent(const char* key, Presence presence) const {
    return presence != Presence::required && !(object.is_object() && object.contains(key));
  }
  const Json& list(const char* key) const {
    const Json& items = reader.at(object, key, where);
    if (!items.is_array()) reader.fail("'" + where + key + "' is not a list");
    return items;
  }
  RecordReader inside(const Json& item, const std::string& name) const { return {{reader, item, where + name + "."}}; }

  void operator()(const char* key, Tolerance& t, Presence) const {
    const RecordReader tolerance = inside(reader.at(object, key, where), key);
    tolerance("value", t.value, Presence::required);
    tolerance("is_relative", t.is_relative, Presence::required);
  }
  void operator()(const char* key, std::vector<Revision>& revisions, Presence presence) const {
    if (absent(key, presence)) return;
    for (const Json& item : list(key)) {
      const RecordReader entry = inside(item, key);
      Revision& r = revisions.emplace_back();
      entry("revision", r.revision, Presence::required);
      entry("date", r.date, Presence::required);
      entry("description", r.description, Presence::required);
    }
  }
  void operator()(const char* key, std::vector<StockSize>& sizes, Presence presence) const {
    if (absent(key, presence)) return;
    const Json& items = list(key);
    if (items.empty()) reader.fail("'" + where + key + "' is not a list of sizes");
    sizes.clear();
    for (const Json& item : items) {
      const RecordReader size = inside(item, key);
      StockSize& s = sizes.emplace_back();
      size("width_mm", s.width_mm, Presence::required);
      size("height_mm", s.height_mm, Presence::required);
    }
  }
  template <class Enum, size_t N>
  void operator()(const char* key, Choice<Enum, N> choice, Presence presence) const {
    if (absent(key, presence)) return;
    const std::string name = reader.text(object, key, where);
    std::string expected;
    for (size_t i = 0; i < N; ++i) {
      if (name == choice.names[i].second) return void(choice.value = choice.names[i].first);
      expected += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + choice.names[i].second;
    }
    reader.fail("'" + where + key + "' is " + shown(name) + ", expected " + expected);
  }
};

JobInfo read_job(const RecordReader& r) {
  JobInfo job;
  visit_job(job, r);
  if (!r.object.contains("stock_sizes")) {  // a package from before the sheet list names one size
    job.stock_sizes = {{}};
    r("sheet_width_mm", job.stock_sizes[0].width_mm, Presence::required);
    r("sheet_height_mm", job.stock_sizes[0].height_mm, Presence::required);
  }
  return job;
}

}  // namespace

void write_fabrication_record(const fs::path& path, const FabricationRecord& record) {
  Json json;
  json["format_version"] = 1;
  json["build"] = section_json([&](auto&& visit) { visit_build(record.build, visit); });
  json["job"] = section_json([&](auto&& visit) { visit_job(record.build.job, visit); });
  Json cutting = Json::object(), key_plan = Json::object();
  visit_layouts(record, RecordWriter{{cutting}}, RecordWriter{{key_plan}});
  json["cutting_plan"] = std::move(cutting);
  json["key_plan"] = std::move(key_plan);
  json["exports"] = section_json([&](auto&& visit) { visit_exports(record.exports, visit); });
  write_file_atomically(path, json.dump(1) + "\n");
}

FabricationRecord read_fabrication_record(const fs::path& path) {
  const JsonReader reader{path.string()};
  std::error_code error;
  if (!fs::is_regular_file(path, error)) reader.fail("missing");
  const Json json = reader.parse_file();
  if (!json.is_object()) reader.fail("not a JSON object");
  if (reader.int_value(json, "format_version", "") != 1) reader.fail("format_version is not 1");
  const auto section = [&](const char* name) {
    return RecordReader{{reader, reader.at(json, name, ""), std::string(name) + "."}};
  };
  FabricationRecord record;
  visit_build(record.build, section("build"));
  record.build.job = read_job(section("job"));
  visit_layouts(record, section("cutting_plan"), section("key_plan"));
  record.exports.type_sheets = TypeSheets::one;  // what a package from before --type-sheets drew
  visit_exports(record.exports, section("exports"));
  return record;
}

}  // namespace tessella
