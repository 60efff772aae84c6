#include "package/run_record_json.h"

#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "package/internal/json_fields.h"

// rationalization.json by one field table: each section's fields are listed once (visit_*_fields),
// and the writer and the reader both walk the list (package/internal/json_fields.h).

namespace tessella {
namespace {

using Json = nlohmann::ordered_json;
using internal::FieldReader;
using internal::FieldWriter;
using internal::fields_json;
using internal::JsonReader;
using internal::NanAsNull;
using internal::Presence;
using internal::shown;
using internal::ZeroAsNull;

template <class Record, class Visit>  // Record: RunRecord or const RunRecord
void visit_input_fields(Record& r, Visit&& visit) {
  visit("path", r.input_path, Presence::required);
  visit("sha256", r.input_sha256, Presence::required);
  visit("faces", r.input_faces, Presence::required);
  visit("diagonal", r.input_diagonal, Presence::required);
  visit("units", r.units, Presence::optional);
  // Written since issue 20; absent from older folders.
  visit("welded_vertices", r.welded_vertices, Presence::optional);
  visit("unreferenced_vertices", r.unreferenced_vertices, Presence::optional);
  visit("open_seam_edges", r.open_seam_edges, Presence::optional);
  visit("open_seam_gap", r.open_seam_gap, Presence::optional);
  visit("warnings", r.input_warnings, Presence::optional);
}

template <class Record, class Visit>
void visit_status_fields(Record& r, Visit&& visit) {
  visit("met_tolerance", r.met_tolerance, Presence::required);
  visit("iterations", r.iterations, Presence::required);
  visit("seconds_total", r.seconds_total, Presence::required);
  // Folders written before these fields existed lack them: 0, "unknown".
  visit("result_iteration", r.result_iteration, Presence::optional);
  visit("max_joint_dev", r.max_joint_dev, Presence::optional);
  visit("mean_joint_dev", r.mean_joint_dev, Presence::optional);
  visit("met_joint_tolerance", r.met_joint_tolerance, Presence::optional);
  visit("met_surface_tolerance", r.met_surface_tolerance, Presence::optional);
  visit("design_classes", r.design_classes, Presence::when_positive);
  visit("start_classes", r.start_classes, Presence::when_positive);
  visit("max_types", r.max_types, Presence::when_positive);
  visit("max_iterations", r.max_iterations, Presence::when_positive);
}

template <class Record, class Visit>
void visit_surface_dev_fields(Record& r, Visit&& visit) {
  visit("max", r.surface_dev_max, Presence::required);
  visit("mean", r.surface_dev_mean, Presence::required);
  visit("boundary_max", r.boundary_dev_max, Presence::optional);
}

template <class Entry, class Visit>  // Entry: IterationRecord or const IterationRecord
void visit_iteration_fields(Entry& e, Visit&& visit) {
  visit("iteration", e.iteration, Presence::required);
  visit("types", e.types, Presence::required);
  visit("max_joint_dev", NanAsNull{const_cast<double&>(e.max_joint_dev)}, Presence::required);
  visit("mean_joint_dev", NanAsNull{const_cast<double&>(e.mean_joint_dev)}, Presence::required);
  visit("energy", NanAsNull{const_cast<double&>(e.energy)}, Presence::required);
  visit("seconds", NanAsNull{const_cast<double&>(e.seconds)}, Presence::required);
}

template <class Entry, class Visit>  // Entry: SweepRecord or const SweepRecord
void visit_sweep_fields(Entry& e, Visit&& visit) {
  visit("surface_tolerance", ZeroAsNull{const_cast<double&>(e.surface_tolerance)}, Presence::required);
  visit("types", e.types, Presence::required);
  visit("met_tolerance", e.met_tolerance, Presence::required);
  visit("max_joint_dev", e.max_joint_dev, Presence::required);
  visit("surface_dev_max", e.surface_dev_max, Presence::required);
  visit("iterations", e.iterations, Presence::required);
  visit("seconds", e.seconds, Presence::required);
  visit("kept", e.kept, Presence::required);
}

// rationalization.json's "layout" (docs/design.md §3.8): the note and kind, these scalars, then
// the two outcomes.
constexpr const char* kRemeshedKind = "remeshed";

template <class Outcome, class Visit>  // Outcome: LayoutOutcome or const LayoutOutcome
void visit_outcome_fields(Outcome& o, Visit&& visit) {
  visit("faces", o.quality.faces, Presence::required);
  visit("vertices", o.quality.vertices, Presence::required);
  visit("strip_faces", o.quality.strip_faces, Presence::required);
  visit("min_angle_inside_deg", o.quality.min_angle_inside_deg, Presence::required);
  visit("min_angle_strip_deg", o.quality.min_angle_strip_deg, Presence::required);
  visit("max_angle_deg", o.quality.max_angle_deg, Presence::required);
  visit("edge_min", o.quality.edge_min, Presence::required);
  visit("edge_mean", o.quality.edge_mean, Presence::required);
  visit("edge_max", o.quality.edge_max, Presence::required);
  visit("area_min", o.quality.area_min, Presence::required);
  visit("area_max", o.quality.area_max, Presence::required);
  visit("layout_surface_dev_max", o.quality.surface_dev_max, Presence::required);
  visit("boundary_dev_max", o.quality.boundary_dev_max, Presence::required);
  visit("types", o.types, Presence::required);
  visit("types_repeated", o.repeat.types_repeated, Presence::required);
  visit("unique_panels", o.repeat.unique_panels, Presence::required);
  visit("repeat_share", o.repeat.repeat_share, Presence::required);
  visit("met_tolerance", o.met_tolerance, Presence::required);
  visit("max_joint_dev", o.max_joint_dev, Presence::required);
  visit("surface_dev_max", o.surface_dev_max, Presence::required);
  visit("iterations", o.iterations, Presence::required);
  visit("seconds", o.seconds, Presence::required);
}

template <class Layout, class Visit>  // Layout: LayoutRecord or const LayoutRecord
void visit_layout_fields(Layout& r, Visit&& visit) {
  visit("edge_length", r.edge_length, Presence::required);
  visit("flattening", r.flattening, Presence::required);
  visit("symmetry_order", r.symmetry_order, Presence::required);
  visit("mirror_symmetric", r.mirror_symmetric, Presence::required);
  visit("bays", r.bays, Presence::when_positive);  // only layouts laid out by bays say it (since session 16)
  visit("direction_deg", r.direction_deg, Presence::required);
  visit("offset", r.offset, Presence::required);
  visit("estimated_classes", r.estimated_classes, Presence::required);
  visit("flattening_area_ratio", r.flattening_area_ratio, Presence::required);
  visit("remesh_seconds", r.remesh_seconds, Presence::required);
}

Json tolerance_json(const Tolerance& tolerance, double diagonal, LengthUnit units) {
  Json t;
  t["value"] = tolerance.value;
  t["is_relative"] = tolerance.is_relative;
  t["absolute"] = tolerance.absolute(diagonal);
  t["relative"] = diagonal > 0 ? tolerance.absolute(diagonal) / diagonal : (tolerance.is_relative ? tolerance.value : 0.0);
  t["units"] = unit_name(units);
  return t;
}

Json outcome_json(const LayoutOutcome& o) {
  return fields_json([&](auto&& write) { visit_outcome_fields(o, write); });
}

Json layout_json(const LayoutRecord& r) {
  Json j = {{"note", r.note}, {"kind", kRemeshedKind}};
  visit_layout_fields(r, FieldWriter{j});
  j["remeshed"] = outcome_json(r.remeshed);
  j["architect"] = r.architect ? outcome_json(*r.architect) : Json(nullptr);
  return j;
}

template <class Entry, class VisitFields>
Json array_json(const std::vector<Entry>& entries, VisitFields&& visit_fields) {
  Json array = Json::array();
  for (const Entry& e : entries) array.push_back(fields_json([&](auto&& write) { visit_fields(e, write); }));
  return array;
}

Json options_object(const RunRecord& r, const std::string& path) {
  Json options;
  try {
    options = Json::parse(r.options_json);
  } catch (const Json::exception& error) {
    throw InvalidInput(path + ": options are not valid JSON: " + error.what());
  }
  if (!options.is_object()) throw InvalidInput(path + ": options are not a JSON object");
  return options;
}

// --- reading ---------------------------------------------------------------------------------

LayoutOutcome read_layout_outcome(const JsonReader& reader, const Json& object, const std::string& where) {
  if (!object.is_object()) reader.fail("'" + where.substr(0, where.size() - 1) + "' is not an object");
  LayoutOutcome o;
  visit_outcome_fields(o, FieldReader{reader, object, where});
  return o;
}

LayoutRecord read_layout(const JsonReader& reader, const Json& json) {
  if (!json.is_object()) reader.fail("'layout' is not an object");
  const std::string kind = reader.text(json, "kind", "layout.");
  if (kind != kRemeshedKind) reader.fail("'layout.kind' is " + shown(kind) + ", expected 'remeshed'");
  LayoutRecord r;
  r.note = reader.text(json, "note", "layout.");
  visit_layout_fields(r, FieldReader{reader, json, "layout."});
  r.remeshed = read_layout_outcome(reader, reader.at(json, "remeshed", "layout."), "layout.remeshed.");
  const Json& architect = reader.at(json, "architect", "layout.");
  if (!architect.is_null()) r.architect = read_layout_outcome(reader, architect, "layout.architect.");
  return r;
}

// An array section (history, sweep): each entry by its field list.
template <class Entry, class VisitFields>
std::vector<Entry> read_entries(const JsonReader& reader, const Json& array, const std::string& name,
                                VisitFields&& visit_fields) {
  if (!array.is_array()) reader.fail("'" + name + "' is not an array");
  std::vector<Entry> entries(array.size());
  for (size_t i = 0; i < array.size(); ++i)
    visit_fields(entries[i], FieldReader{reader, array[i], name + "[" + std::to_string(i) + "]."});
  return entries;
}

Tolerance read_tolerance(const JsonReader& reader, const Json& object, const std::string& name) {
  Tolerance t;
  t.value = reader.real(object, "value", name + ".");
  t.is_relative = reader.flag(object, "is_relative", name + ".");
  if (!(t.value > 0)) reader.fail("'" + name + ".value' must be positive");
  return t;
}

// The ranges a field list cannot say: counts that must not be negative, caps of at least one, and
// a result iteration that is an entry of the history.
void check_status_ranges(const JsonReader& reader, const RunRecord& r) {
  if (r.result_iteration < 0 || r.result_iteration > static_cast<int>(r.history.size()))
    reader.fail("status.result_iteration " + std::to_string(r.result_iteration) + " is not an entry of the history (" +
                std::to_string(r.history.size()) + " entries)");
  if (r.design_classes < 0) reader.fail("status.design_classes must not be negative");
  if (r.start_classes < 0) reader.fail("status.start_classes must not be negative");
}

std::vector<RecordedType> read_types(const JsonReader& reader, const Json& json) {
  const Json& types = reader.at(json, "types", "");
  if (!types.is_array()) reader.fail("'types' is not an array");
  std::vector<RecordedType> read(types.size());
  for (size_t t = 0; t < types.size(); ++t) {
    const std::string where = "types[" + std::to_string(t) + "].";
    if (types[t].contains("type_id")) read[t].type_id = reader.text(types[t], "type_id", where);
    read[t].x1 = reader.real(types[t], "x1", where);
  }
  return read;
}

void read_status(const JsonReader& reader, const Json& json, RunRecord& r) {
  const Json& status = reader.at(json, "status", "");
  visit_status_fields(r, FieldReader{reader, status, "status."});
  // Folders written before the surface tolerance existed have none: status met as before.
  if (!status.contains("met_joint_tolerance")) r.met_joint_tolerance = r.met_tolerance;
  // A cap is written only when the run had one, and then it is at least one.
  for (const auto& [key, cap] : {std::pair{"max_types", r.max_types}, std::pair{"max_iterations", r.max_iterations}})
    if (status.contains(key) && cap < 1) reader.fail(std::string("status.") + key + " must be at least 1");
}

}  // namespace

std::string rationalization_json_text(const RunRecord& r, const std::vector<RecordedType>& types,
                                      const std::string& path) {
  Json json;
  // A remeshed run says so first: its panels are not the architect's triangles.
  if (r.layout) json["layout"] = layout_json(*r.layout);
  json["options"] = options_object(r, path);
  json["input"] = fields_json([&](auto&& write) { visit_input_fields(r, write); });
  json["tolerance"] = tolerance_json(r.tolerance, r.input_diagonal, r.units);
  json["types"] = Json::array();
  for (const RecordedType& t : types)
    json["types"].push_back({{"type_id", t.type_id.value_or("")}, {"x1", t.x1}, {"x2", t.x2}, {"y2", t.y2}});
  json["history"] = array_json(r.history, [](const auto& e, auto&& write) { visit_iteration_fields(e, write); });
  json["status"] = fields_json([&](auto&& write) { visit_status_fields(r, write); });
  json["surface_dev"] = fields_json([&](auto&& write) { visit_surface_dev_fields(r, write); });
  json["surface_tolerance"] = r.surface_tolerance.value > 0
                                  ? tolerance_json(r.surface_tolerance, r.input_diagonal, r.units)
                                  : Json(nullptr);
  if (!r.sweep.empty())
    json["sweep"] = array_json(r.sweep, [](const auto& e, auto&& write) { visit_sweep_fields(e, write); });
  return json.dump(2) + "\n";
}

ReadRationalization read_rationalization_json(const std::string& path) {
  const JsonReader reader{path};
  const Json json = reader.parse_file();
  if (!json.is_object()) reader.fail("not a JSON object");
  ReadRationalization read;
  RunRecord& r = read.record;
  const Json& options = reader.at(json, "options", "");
  if (!options.is_object()) reader.fail("'options' is not an object");
  r.options_json = options.dump();
  if (json.contains("layout")) r.layout = read_layout(reader, json["layout"]);
  visit_input_fields(r, FieldReader{reader, reader.at(json, "input", ""), "input."});
  if (json.contains("tolerance")) r.tolerance = read_tolerance(reader, json["tolerance"], "tolerance");
  read.types = read_types(reader, json);
  r.history = read_entries<IterationRecord>(reader, reader.at(json, "history", ""), "history",
                                            [](auto& e, auto&& read) { visit_iteration_fields(e, read); });
  read_status(reader, json, r);
  check_status_ranges(reader, r);
  if (json.contains("surface_dev")) visit_surface_dev_fields(r, FieldReader{reader, json["surface_dev"], "surface_dev."});
  if (json.contains("surface_tolerance") && !json["surface_tolerance"].is_null())
    r.surface_tolerance = read_tolerance(reader, json["surface_tolerance"], "surface_tolerance");
  if (json.contains("sweep"))
    r.sweep = read_entries<SweepRecord>(reader, json["sweep"], "sweep",
                                        [](auto& e, auto&& read) { visit_sweep_fields(e, read); });
  return read;
}

}  // namespace tessella
