#include "formats/run_folder.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/topology.h"
#include "core/validate_mesh.h"
#include "fabricate/number_panels.h"
#include "fabricate/place_panel.h"
#include "formats/atomic_output.h"
#include "formats/internal/csv_table.h"
#include "formats/internal/mesh_file_text.h"
#include "formats/read_mesh.h"
#include "formats/write_mesh.h"

// Decisions of the run folder (docs/architecture.md §4), so that a run folder and the package made from it agree:
// - type_id is the docs/design.md §8.1 name (T01 = most panels, then largest, see order_types) while the rows of
//   types.csv keep the Panelization's type order, so write → read gives the same Panelization;
// - panel_id is the §8.1 ID (Tnn-mmmm along the installation sequence), rows in face order;
// - panels.csv carries hand,cx,cy,cz,nx,ny,nz,qw,qx,qy,qz,tx,ty,tz,area after the 12 fixed
//   columns; of these only `hand` is read back (without it the hand is recovered from geometry);
// - rationalization.json adds "tolerance" and "surface_dev" to the first keys (all: docs/architecture.md §4.5).

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::array<const char*, 12> kPanelColumns = {"panel_id", "type_id", "face", "x0", "y0", "z0",
                                                      "x1",       "y1",      "z1",   "x2", "y2", "z2"};
constexpr std::array<const char*, 14> kTypeColumns = {"type_id", "count", "front_count", "back_count", "x1",
                                                     "x2",      "y2",    "l0",          "l1",         "l2",
                                                     "a0",      "a1",    "a2",          "area"};
// Congruence and derived figures are checked to this relative precision (the header's contract);
// files we write round-trip exactly, so only edited or foreign files come near it.
constexpr double kRelative = 1e-6;

std::string number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

using internal::CsvTable;
using internal::shown;

constexpr std::array<const char*, 2> kSurfaceDevColumns = {"vertex", "surface_dev"};

template <size_t N>
CsvTable read_table(const fs::path& path, const std::array<const char*, N>& fixed) {
  CsvTable table = internal::read_csv_table(path);
  internal::require_leading_columns(table, std::vector<const char*>(fixed.begin(), fixed.end()));
  return table;
}

std::array<double, 3> edge_lengths(const Eigen::Matrix3d& corners) {
  std::array<double, 3> l{};
  for (int k = 0; k < 3; ++k) l[k] = (corners.row((k + 1) % 3) - corners.row(k)).norm();
  return l;
}

std::array<double, 3> angles_deg(const Eigen::Matrix3d& c) {
  std::array<double, 3> a{};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d to_next = (c.row((k + 1) % 3) - c.row(k)).transpose();
    const Eigen::Vector3d to_prev = (c.row((k + 2) % 3) - c.row(k)).transpose();
    a[k] = std::acos(std::clamp(to_next.dot(to_prev) / (to_next.norm() * to_prev.norm()), -1.0, 1.0)) * 180.0 /
           std::numbers::pi;
  }
  return a;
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

// --- rationalization.json reading: every lookup names the key that is missing or wrong ---------

struct JsonReader {
  std::string path;
  [[noreturn]] void fail(const std::string& problem) const { throw InvalidInput(path + ": " + problem); }
  const Json& at(const Json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object() || !object.contains(key)) fail("missing '" + where + key + "'");
    return object.at(key);
  }
  double real(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail("'" + where + key + "' is not a finite number");
    return value.get<double>();
  }
  double real_or_nan(const Json& object, const std::string& key, const std::string& where) const {
    if (at(object, key, where).is_null()) return std::nan("");
    return real(object, key, where);
  }
  int int_value(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<std::uint64_t>() > INT_MAX) ||
        (!value.is_number_unsigned() && (value.get<std::int64_t>() < INT_MIN || value.get<std::int64_t>() > INT_MAX)))
      fail("'" + where + key + "' is not an integer within ±2147483647");
    return static_cast<int>(value.get<std::int64_t>());
  }
  std::string text(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_string()) fail("'" + where + key + "' is not a string");
    return value.get<std::string>();
  }
  bool flag(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_boolean()) fail("'" + where + key + "' is not true or false");
    return value.get<bool>();
  }
};

// rationalization.json's "layout" (docs/design.md §3.8): one field list, written and read.
constexpr const char* kRemeshedKind = "remeshed";

template <class Outcome, class Visit>  // Outcome: LayoutOutcome or const LayoutOutcome
void visit_outcome_fields(Outcome& o, Visit&& visit) {
  visit("faces", o.quality.faces);
  visit("vertices", o.quality.vertices);
  visit("strip_faces", o.quality.strip_faces);
  visit("min_angle_inside_deg", o.quality.min_angle_inside_deg);
  visit("min_angle_strip_deg", o.quality.min_angle_strip_deg);
  visit("max_angle_deg", o.quality.max_angle_deg);
  visit("edge_min", o.quality.edge_min);
  visit("edge_mean", o.quality.edge_mean);
  visit("edge_max", o.quality.edge_max);
  visit("area_min", o.quality.area_min);
  visit("area_max", o.quality.area_max);
  visit("layout_surface_dev_max", o.quality.surface_dev_max);
  visit("boundary_dev_max", o.quality.boundary_dev_max);
  visit("types", o.types);
  visit("types_repeated", o.types_repeated);
  visit("unique_panels", o.unique_panels);
  visit("repeat_share", o.repeat_share);
  visit("met_tolerance", o.met_tolerance);
  visit("max_joint_dev", o.max_joint_dev);
  visit("surface_dev_max", o.surface_dev_max);
  visit("iterations", o.iterations);
  visit("seconds", o.seconds);
}

// The record's scalars after the note and kind, before the outcomes.
template <class Record, class Visit>  // Record: LayoutRecord or const LayoutRecord
void visit_record_fields(Record& r, Visit&& visit) {
  visit("edge_length", r.edge_length);
  visit("flattening", r.flattening);
  visit("symmetry_order", r.symmetry_order);
  visit("mirror_symmetric", r.mirror_symmetric);
  visit("direction_deg", r.direction_deg);
  visit("offset", r.offset);
  visit("estimated_classes", r.estimated_classes);
  visit("flattening_area_ratio", r.flattening_area_ratio);
  visit("remesh_seconds", r.remesh_seconds);
}

Json outcome_json(const LayoutOutcome& o) {
  Json j = Json::object();
  visit_outcome_fields(o, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

Json layout_json(const LayoutRecord& r) {
  Json j = {{"note", r.note}, {"kind", kRemeshedKind}};
  visit_record_fields(r, [&](const char* key, const auto& value) { j[key] = value; });
  j["remeshed"] = outcome_json(r.remeshed);
  j["architect"] = r.architect ? outcome_json(*r.architect) : Json(nullptr);
  return j;
}

// Reads one field of the layout record into `value` by its type.
struct LayoutFieldReader {
  const JsonReader& reader;
  const Json& object;
  std::string where;
  void operator()(const char* key, int& value) const { value = reader.int_value(object, key, where); }
  void operator()(const char* key, double& value) const { value = reader.real(object, key, where); }
  void operator()(const char* key, bool& value) const { value = reader.flag(object, key, where); }
  void operator()(const char* key, std::string& value) const { value = reader.text(object, key, where); }
  void operator()(const char* key, std::array<double, 2>& value) const {
    const Json& pair = reader.at(object, key, where);
    if (!pair.is_array() || pair.size() != 2) reader.fail("'" + where + key + "' is not a pair of numbers");
    for (size_t i = 0; i < 2; ++i) {
      if (!pair[i].is_number() || !std::isfinite(pair[i].get<double>()))
        reader.fail("'" + where + key + "[" + std::to_string(i) + "]' is not a finite number");
      value[i] = pair[i].get<double>();
    }
  }
};

LayoutOutcome read_layout_outcome(const JsonReader& reader, const Json& object, const std::string& where) {
  if (!object.is_object()) reader.fail("'" + where.substr(0, where.size() - 1) + "' is not an object");
  LayoutOutcome o;
  visit_outcome_fields(o, LayoutFieldReader{reader, object, where});
  return o;
}

LayoutRecord read_layout(const JsonReader& reader, const Json& json) {
  if (!json.is_object()) reader.fail("'layout' is not an object");
  const std::string kind = reader.text(json, "kind", "layout.");
  if (kind != kRemeshedKind) reader.fail("'layout.kind' is " + shown(kind) + ", expected 'remeshed'");
  LayoutRecord r;
  r.note = reader.text(json, "note", "layout.");
  visit_record_fields(r, LayoutFieldReader{reader, json, "layout."});
  r.remeshed = read_layout_outcome(reader, reader.at(json, "remeshed", "layout."), "layout.remeshed.");
  const Json& architect = reader.at(json, "architect", "layout.");
  if (!architect.is_null()) r.architect = read_layout_outcome(reader, architect, "layout.architect.");
  return r;
}

}  // namespace

void write_run_folder(const std::string& folder, const RunFolder& run, const PanelTable& table) {
  const Panelization& p = run.panelization;
  const fs::path dir(folder);
  const long face_count = p.surface.F.rows();
  const int type_count = static_cast<int>(p.types.size());
  if (static_cast<long>(p.type_of_face.size()) != face_count || p.panel_corners.rows() != face_count ||
      p.panel_corners.cols() != 9 || static_cast<long>(p.is_back.size()) != face_count)
    throw InvalidInput(folder + ": panelization has " + std::to_string(face_count) +
                       " faces but type_of_face, panel_corners or is_back disagree");
  for (long f = 0; f < face_count; ++f)
    if (p.type_of_face[f] < 0 || p.type_of_face[f] >= type_count)
      throw InvalidInput(folder + ": face " + std::to_string(f) + " has type index out of range");
  Json options;
  try {
    options = Json::parse(run.info.options_json);
  } catch (const Json::exception& error) {
    throw InvalidInput(folder + "/rationalization.json: options are not valid JSON: " + error.what());
  }
  if (!options.is_object()) throw InvalidInput(folder + "/rationalization.json: options are not a JSON object");

  if (table.numbering.panel_id.size() != static_cast<size_t>(face_count) ||
      table.placements.size() != static_cast<size_t>(face_count) ||
      table.numbering.type_id.size() != static_cast<size_t>(type_count))
    throw InvalidInput(folder + ": the panel table does not match the panelization");
  const PanelNumbering& numbering = table.numbering;

  write_obj((dir / "surface.obj").string(), p.surface);

  std::vector<int> front(type_count, 0), back(type_count, 0);
  write_file_atomically(dir / "panels.csv", [&](std::ostream& out) {
    using internal::ColumnUnit;
    std::vector<internal::UnitColumn> columns;
    for (size_t c = 0; c < kPanelColumns.size(); ++c)
      columns.push_back({kPanelColumns[c], c >= 3 ? ColumnUnit::length : ColumnUnit::none});
    for (const char* name : {"hand", "cx", "cy", "cz", "nx", "ny", "nz", "qw", "qx", "qy", "qz", "tx", "ty", "tz", "area"})
      columns.push_back({name, name[0] == 'c' || name[0] == 't' ? ColumnUnit::length
                               : name[0] == 'a'                 ? ColumnUnit::area
                                                                : ColumnUnit::none});
    out << internal::units_header(columns, run.info.units) << '\n';
    for (long f = 0; f < face_count; ++f) {
      const int t = p.type_of_face[f];
      const Eigen::Matrix3d corners = panel_corner_rows(p, static_cast<int>(f));
      const PanelPlacement& placement = table.placements[f];
      out << numbering.panel_id[f] << ',' << numbering.type_id[t] << ',' << f;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) out << ',' << number(corners(k, i));
      out << ',' << (p.is_back[f] ? "back" : "front");
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.centroid[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.normal[i]);
      for (int i = 0; i < 4; ++i) out << ',' << number(placement.quaternion_wxyz[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.translation[i]);
      out << ',' << number(canonical_area(p.types[t])) << '\n';
    }
  });
  for (long f = 0; f < face_count; ++f) ++(p.is_back[f] ? back : front)[p.type_of_face[f]];

  write_file_atomically(dir / "types.csv", [&](std::ostream& out) {
    std::vector<internal::UnitColumn> columns;
    for (size_t c = 0; c < kTypeColumns.size(); ++c)  // x1 … l2 lengths, a0 … a2 angles, area
      columns.push_back({kTypeColumns[c], c < 4 ? internal::ColumnUnit::none
                                          : c < 10 ? internal::ColumnUnit::length
                                          : c < 13 ? internal::ColumnUnit::angle
                                                   : internal::ColumnUnit::area});
    out << internal::units_header(columns, run.info.units) << '\n';
    for (int t = 0; t < type_count; ++t) {
      const CanonicalTriangle& shape = p.types[t];
      const Eigen::Matrix3d c = canonical_corners(shape);
      const std::array<double, 3> l = edge_lengths(c), a = angles_deg(c);
      out << numbering.type_id[t] << ',' << front[t] + back[t] << ',' << front[t] << ',' << back[t] << ','
          << number(shape.x1) << ',' << number(shape.x2) << ',' << number(shape.y2);
      for (double v : l) out << ',' << number(v);
      for (double v : a) out << ',' << number(v);
      out << ',' << number(canonical_area(shape)) << '\n';
    }
  });

  const RunInfo& info = run.info;
  Json json;
  // A remeshed run says so first: its panels are not the architect's triangles.
  if (info.layout) json["layout"] = layout_json(*info.layout);
  json["options"] = options;
  json["input"] = {{"path", info.input_path},
                   {"sha256", info.input_sha256},
                   {"faces", info.input_faces},
                   {"diagonal", info.input_diagonal},
                   {"units", unit_name(info.units)},
                   {"welded_vertices", info.welded_vertices},
                   {"unreferenced_vertices", info.unreferenced_vertices},
                   {"open_seam_edges", info.open_seam_edges},
                   {"open_seam_gap", info.open_seam_gap},
                   {"warnings", info.input_warnings}};
  json["tolerance"] = tolerance_json(info.tolerance, info.input_diagonal, info.units);
  json["types"] = Json::array();
  for (int t = 0; t < type_count; ++t)
    json["types"].push_back(
        {{"type_id", numbering.type_id[t]}, {"x1", p.types[t].x1}, {"x2", p.types[t].x2}, {"y2", p.types[t].y2}});
  json["history"] = Json::array();
  for (const IterationRecord& r : info.history)
    json["history"].push_back({{"iteration", r.iteration},
                               {"types", r.types},
                               {"max_joint_dev", r.max_joint_dev},
                               {"mean_joint_dev", r.mean_joint_dev},
                               {"energy", r.energy},
                               {"seconds", r.seconds}});
  json["status"] = {{"met_tolerance", info.met_tolerance},
                    {"iterations", info.iterations},
                    {"seconds_total", info.seconds_total},
                    {"result_iteration", info.result_iteration},
                    {"max_joint_dev", info.max_joint_dev},
                    {"mean_joint_dev", info.mean_joint_dev}};
  json["status"]["met_joint_tolerance"] = info.met_joint_tolerance;
  json["status"]["met_surface_tolerance"] = info.met_surface_tolerance;
  if (info.design_classes > 0) json["status"]["design_classes"] = info.design_classes;
  if (info.start_classes > 0) json["status"]["start_classes"] = info.start_classes;
  if (info.max_types > 0) json["status"]["max_types"] = info.max_types;
  if (info.max_iterations > 0) json["status"]["max_iterations"] = info.max_iterations;
  json["surface_dev"] = {{"max", info.surface_dev_max}, {"mean", info.surface_dev_mean},
                         {"boundary_max", info.boundary_dev_max}};
  json["surface_tolerance"] = info.surface_tolerance.value > 0
                                  ? tolerance_json(info.surface_tolerance, info.input_diagonal, info.units)
                                  : Json(nullptr);
  if (!info.sweep.empty()) {
    json["sweep"] = Json::array();
    for (const SweepRecord& r : info.sweep)
      json["sweep"].push_back({{"surface_tolerance", r.surface_tolerance > 0 ? Json(r.surface_tolerance) : Json(nullptr)},
                               {"types", r.types},
                               {"met_tolerance", r.met_tolerance},
                               {"max_joint_dev", r.max_joint_dev},
                               {"surface_dev_max", r.surface_dev_max},
                               {"iterations", r.iterations},
                               {"seconds", r.seconds},
                               {"kept", r.kept}});
  }
  write_file_atomically(dir / "rationalization.json", json.dump(2) + "\n");
  if (!info.vertex_surface_dev.empty()) {
    std::string text = internal::units_header({{"vertex"}, {"surface_dev", internal::ColumnUnit::length}}, info.units) + "\n";
    for (size_t v = 0; v < info.vertex_surface_dev.size(); ++v)
      text += std::to_string(v) + ',' + number(info.vertex_surface_dev[v]) + '\n';
    write_file_atomically(dir / "surface_dev.csv", text);
  }
}

// Folders written before the surface tolerance existed have none: status met as before.
void read_surface_tolerance(const JsonReader& reader, const Json& json, RunInfo& info) {
  const Json& status = json["status"];
  info.met_joint_tolerance = info.met_tolerance;
  if (status.contains("met_joint_tolerance"))
    info.met_joint_tolerance = reader.flag(status, "met_joint_tolerance", "status.");
  if (status.contains("met_surface_tolerance"))
    info.met_surface_tolerance = reader.flag(status, "met_surface_tolerance", "status.");
  if (!json.contains("surface_tolerance") || json["surface_tolerance"].is_null()) return;
  const Json& t = json["surface_tolerance"];
  info.surface_tolerance.value = reader.real(t, "value", "surface_tolerance.");
  info.surface_tolerance.is_relative = reader.flag(t, "is_relative", "surface_tolerance.");
  if (!(info.surface_tolerance.value > 0)) reader.fail("'surface_tolerance.value' must be positive");
}

void read_sweep(const JsonReader& reader, const Json& json, RunInfo& info) {
  if (!json.contains("sweep")) return;
  const Json& sweep = json["sweep"];
  if (!sweep.is_array()) reader.fail("'sweep' is not an array");
  for (size_t i = 0; i < sweep.size(); ++i) {
    const std::string where = "sweep[" + std::to_string(i) + "].";
    SweepRecord r;
    const Json& bound = reader.at(sweep[i], "surface_tolerance", where);
    r.surface_tolerance = bound.is_null() ? 0.0 : reader.real(sweep[i], "surface_tolerance", where);
    r.types = reader.int_value(sweep[i], "types", where);
    r.met_tolerance = reader.flag(sweep[i], "met_tolerance", where);
    r.max_joint_dev = reader.real(sweep[i], "max_joint_dev", where);
    r.surface_dev_max = reader.real(sweep[i], "surface_dev_max", where);
    r.iterations = reader.int_value(sweep[i], "iterations", where);
    r.seconds = reader.real(sweep[i], "seconds", where);
    r.kept = reader.flag(sweep[i], "kept", where);
    info.sweep.push_back(r);
  }
}

RunFolder read_run_folder(const std::string& folder) {
  const fs::path dir(folder);
  if (!fs::exists(dir)) throw InvalidInput(folder + ": run folder does not exist");
  if (!fs::is_directory(dir)) throw InvalidInput(folder + ": not a folder (expected a run folder)");
  for (const char* name : {"surface.obj", "panels.csv", "types.csv", "rationalization.json"})
    if (!fs::is_regular_file(dir / name))
      throw InvalidInput((dir / name).string() + ": missing (a run folder holds surface.obj, panels.csv, types.csv "
                                                 "and rationalization.json)");

  RunFolder run;
  Panelization& p = run.panelization;
  const std::string surface_path = (dir / "surface.obj").string();
  p.surface = read_mesh(surface_path);
  try {
    validate_mesh(p.surface);
  } catch (const InvalidInput& error) {
    throw InvalidInput(surface_path + ": " + error.what());
  }
  const long face_count = p.surface.F.rows();

  // types.csv: rows in type order; type_id is a name the panels refer to.
  const CsvTable types = read_table(dir / "types.csv", kTypeColumns);
  std::map<std::string, int> type_index;
  std::vector<std::array<long, 3>> declared_counts;
  for (size_t r = 0; r < types.rows.size(); ++r) {
    const std::string& id = types.rows[r][0];
    if (id.empty()) types.fail_at(r, "empty type_id");
    if (!type_index.emplace(id, static_cast<int>(r)).second) types.fail_at(r, "duplicate type_id " + shown(id));
    const CanonicalTriangle shape{types.real(r, 4), types.real(r, 5), types.real(r, 6)};
    if (!(shape.x1 > 0) || !(shape.y2 > 0)) types.fail_at(r, "type " + shown(id) + " needs x1 > 0 and y2 > 0");
    const std::array<double, 3> l = edge_lengths(canonical_corners(shape));
    const double scale = std::max({l[0], l[1], l[2]});
    for (int k = 0; k < 3; ++k)
      if (std::abs(types.real(r, 7 + k) - l[k]) > kRelative * scale)
        types.fail_at(r, "type " + shown(id) + ": l" + std::to_string(k) + " does not match x1, x2, y2");
    declared_counts.push_back({types.integer(r, 1), types.integer(r, 2), types.integer(r, 3)});
    p.types.push_back(shape);
  }
  if (p.types.empty()) types.fail("no types");

  // panels.csv: one row per face, any order.
  const CsvTable panels = read_table(dir / "panels.csv", kPanelColumns);
  if (static_cast<long>(panels.rows.size()) != face_count)
    panels.fail(std::to_string(panels.rows.size()) + " panels, but surface.obj has " + std::to_string(face_count) +
                " faces");
  const int hand_column = panels.find_column("hand");
  p.type_of_face.assign(face_count, -1);
  p.is_back.assign(face_count, 0);
  p.panel_corners.setZero(face_count, 9);
  for (size_t r = 0; r < panels.rows.size(); ++r) {
    const long f = panels.integer(r, 2);
    if (f < 0 || f >= face_count)
      panels.fail_at(r, "face " + std::to_string(f) + " out of range (surface.obj has " + std::to_string(face_count) +
                            " faces)");
    if (p.type_of_face[f] >= 0) panels.fail_at(r, "face " + std::to_string(f) + " appears twice");
    const auto type = type_index.find(panels.rows[r][1]);
    if (type == type_index.end()) panels.fail_at(r, "unknown type_id " + shown(panels.rows[r][1]) + " (not in types.csv)");
    p.type_of_face[f] = type->second;
    Eigen::Matrix3d corners;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) corners(k, i) = panels.real(r, 3 + 3 * k + i);
    for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(f, 3 * k) = corners.row(k);

    // Congruent to the type: the edge lengths agree under some corner correspondence. All six
    // permutations of the three lengths are reachable (turning a panel over is a rotation in 3D).
    const std::array<double, 3> panel_l = edge_lengths(corners);
    const std::array<double, 3> type_l = edge_lengths(canonical_corners(p.types[type->second]));
    const double scale = std::max({type_l[0], type_l[1], type_l[2]});
    const auto matches = [&](const std::array<int, 3>& edge_of) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(panel_l[k] - type_l[edge_of[k]]) > kRelative * scale) return false;
      return true;
    };
    const bool cyclic = matches({0, 1, 2}) || matches({1, 2, 0}) || matches({2, 0, 1});
    const bool mirrored = matches({2, 1, 0}) || matches({1, 0, 2}) || matches({0, 2, 1});
    if (!cyclic && !mirrored)
      panels.fail_at(r, "panel " + shown(panels.rows[r][0]) + " is not congruent to its type " + shown(type->first) + " (edges " +
                            number(panel_l[0]) + ", " + number(panel_l[1]) + ", " + number(panel_l[2]) +
                            " vs " + number(type_l[0]) + ", " + number(type_l[1]) + ", " + number(type_l[2]) + ")");
    if (hand_column >= 0) {
      const std::string& hand = panels.rows[r][hand_column];
      if (hand != "front" && hand != "back") panels.fail_at(r, "hand is " + shown(hand) + ", expected front or back");
      p.is_back[f] = hand == "back";
    } else {
      p.is_back[f] = !cyclic;
    }
  }
  for (int t = 0; t < static_cast<int>(p.types.size()); ++t) {
    long count = 0, back = 0;
    for (long f = 0; f < face_count; ++f)
      if (p.type_of_face[f] == t) {
        ++count;
        back += p.is_back[f];
      }
    const std::array<long, 3>& declared = declared_counts[t];
    if (declared[0] != count || declared[1] != count - back || declared[2] != back)
      types.fail_at(t, "type " + shown(types.rows[t][0]) + " declares " + std::to_string(declared[0]) + " panels (" +
                           std::to_string(declared[1]) + " front, " + std::to_string(declared[2]) +
                           " back) but panels.csv has " + std::to_string(count) + " (" +
                           std::to_string(count - back) + " front, " + std::to_string(back) + " back)");
  }

  // rationalization.json
  const JsonReader reader{(dir / "rationalization.json").string()};
  Json json;
  {
    std::ifstream in(dir / "rationalization.json", std::ios::binary);
    if (!in) throw IoError(reader.path + ": cannot open for reading");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError(reader.path + ": read error");
    internal::check_utf8_text(reader.path, bytes);
    try {
      json = Json::parse(bytes);
    } catch (const Json::exception& error) {
      // nlohmann quotes the token it stopped at, which may be a million digits long.
      reader.fail("not valid JSON: " + internal::one_line_excerpt(error.what()));
    }
  }
  if (!json.is_object()) reader.fail("not a JSON object");
  RunInfo& info = run.info;
  const Json& options = reader.at(json, "options", "");
  if (!options.is_object()) reader.fail("'options' is not an object");
  info.options_json = options.dump();
  if (json.contains("layout")) info.layout = read_layout(reader, json["layout"]);
  const Json& input = reader.at(json, "input", "");
  info.input_path = reader.text(input, "path", "input.");
  info.input_sha256 = reader.text(input, "sha256", "input.");
  info.input_faces = reader.int_value(input, "faces", "input.");
  info.input_diagonal = reader.real(input, "diagonal", "input.");
  if (input.contains("units")) {
    const std::string units = reader.text(input, "units", "input.");
    try {
      info.units = parse_length_unit(units);
    } catch (const InvalidInput&) {
      reader.fail("'input.units' is " + shown(units) + ", expected m, mm, cm, in or ft");
    }
  }
  // Written since issue 20; absent from older folders.
  if (input.contains("welded_vertices")) info.welded_vertices = reader.int_value(input, "welded_vertices", "input.");
  if (input.contains("unreferenced_vertices"))
    info.unreferenced_vertices = reader.int_value(input, "unreferenced_vertices", "input.");
  if (input.contains("open_seam_edges")) info.open_seam_edges = reader.int_value(input, "open_seam_edges", "input.");
  if (input.contains("open_seam_gap")) info.open_seam_gap = reader.real(input, "open_seam_gap", "input.");
  if (input.contains("warnings")) {
    if (!input["warnings"].is_array()) reader.fail("'input.warnings' is not an array");
    for (const Json& warning : input["warnings"]) {
      if (!warning.is_string()) reader.fail("'input.warnings' holds a value that is not text");
      info.input_warnings.push_back(warning.get<std::string>());
    }
  }
  // A remeshed run's panels are its layout's, whose face count the layout record gives.
  const int layout_faces = info.layout ? info.layout->remeshed.quality.faces : info.input_faces;
  if (layout_faces != face_count)
    reader.fail((info.layout ? "layout.remeshed has " : "input has ") + std::to_string(layout_faces) +
                " faces but surface.obj has " + std::to_string(face_count));
  if (json.contains("tolerance")) {
    const Json& tolerance = json["tolerance"];
    info.tolerance.value = reader.real(tolerance, "value", "tolerance.");
    info.tolerance.is_relative = reader.flag(tolerance, "is_relative", "tolerance.");
    if (!(info.tolerance.value > 0)) reader.fail("'tolerance.value' must be positive");
  }
  const Json& json_types = reader.at(json, "types", "");
  if (!json_types.is_array()) reader.fail("'types' is not an array");
  if (json_types.size() != p.types.size())
    reader.fail(std::to_string(json_types.size()) + " types but types.csv has " + std::to_string(p.types.size()));
  for (size_t t = 0; t < json_types.size(); ++t) {
    const std::string where = "types[" + std::to_string(t) + "].";
    if (json_types[t].contains("type_id") && reader.text(json_types[t], "type_id", where) != types.rows[t][0])
      reader.fail(where + "type_id is not types.csv's " + shown(types.rows[t][0]));
    const double x1 = reader.real(json_types[t], "x1", where);
    if (std::abs(x1 - p.types[t].x1) > kRelative * p.types[t].x1)
      reader.fail(where + "x1 does not match types.csv");
  }
  const Json& history = reader.at(json, "history", "");
  if (!history.is_array()) reader.fail("'history' is not an array");
  for (size_t i = 0; i < history.size(); ++i) {
    const std::string where = "history[" + std::to_string(i) + "].";
    IterationRecord record;
    record.iteration = reader.int_value(history[i], "iteration", where);
    record.types = reader.int_value(history[i], "types", where);
    record.max_joint_dev = reader.real_or_nan(history[i], "max_joint_dev", where);
    record.mean_joint_dev = reader.real_or_nan(history[i], "mean_joint_dev", where);
    record.energy = reader.real_or_nan(history[i], "energy", where);
    record.seconds = reader.real_or_nan(history[i], "seconds", where);
    info.history.push_back(record);
  }
  const Json& status = reader.at(json, "status", "");
  info.met_tolerance = reader.flag(status, "met_tolerance", "status.");
  info.iterations = reader.int_value(status, "iterations", "status.");
  info.seconds_total = reader.real(status, "seconds_total", "status.");
  // Folders written before these fields existed lack them: 0, "unknown".
  if (status.is_object() && status.contains("result_iteration")) {
    info.result_iteration = reader.int_value(status, "result_iteration", "status.");
    if (info.result_iteration < 0 || info.result_iteration > static_cast<int>(info.history.size()))
      reader.fail("status.result_iteration " + std::to_string(info.result_iteration) +
                  " is not an entry of the history (" + std::to_string(info.history.size()) + " entries)");
    info.max_joint_dev = reader.real(status, "max_joint_dev", "status.");
    info.mean_joint_dev = reader.real(status, "mean_joint_dev", "status.");
  }
  if (status.is_object() && status.contains("design_classes")) {
    info.design_classes = reader.int_value(status, "design_classes", "status.");
    if (info.design_classes < 0) reader.fail("status.design_classes must not be negative");
  }
  if (status.is_object() && status.contains("start_classes")) {
    info.start_classes = reader.int_value(status, "start_classes", "status.");
    if (info.start_classes < 0) reader.fail("status.start_classes must not be negative");
  }
  for (auto [key, cap] : {std::pair{"max_types", &info.max_types}, std::pair{"max_iterations", &info.max_iterations}})
    if (status.is_object() && status.contains(key)) {
      *cap = reader.int_value(status, key, "status.");
      if (*cap < 1) reader.fail(std::string("status.") + key + " must be at least 1");
    }
  if (json.contains("surface_dev")) {
    info.surface_dev_max = reader.real(json["surface_dev"], "max", "surface_dev.");
    info.surface_dev_mean = reader.real(json["surface_dev"], "mean", "surface_dev.");
    if (json["surface_dev"].contains("boundary_max"))
      info.boundary_dev_max = reader.real(json["surface_dev"], "boundary_max", "surface_dev.");
  }
  read_surface_tolerance(reader, json, info);
  read_sweep(reader, json, info);
  if (fs::is_regular_file(dir / "surface_dev.csv")) {
    const CsvTable table = read_table(dir / "surface_dev.csv", kSurfaceDevColumns);
    if (table.rows.size() != static_cast<size_t>(p.surface.V.rows()))
      table.fail(std::to_string(table.rows.size()) + " rows but surface.obj has " + std::to_string(p.surface.V.rows()) +
                 " vertices");
    info.vertex_surface_dev.resize(table.rows.size());
    for (size_t r = 0; r < table.rows.size(); ++r) {
      if (table.integer(r, 0) != static_cast<long>(r)) table.fail_at(r, "vertex " + table.rows[r][0] + " out of order");
      info.vertex_surface_dev[r] = table.real(r, 1);
    }
  }
  return run;
}

}  // namespace tessella
