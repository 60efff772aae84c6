#include "package/run_folder.h"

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

#include "core/errors.h"
#include "core/topology.h"
#include "core/validate_mesh.h"
#include "fabricate/number_panels.h"
#include "fabricate/place_panel.h"
#include "io/atomic_output.h"
#include "io/csv_table.h"
#include "io/mesh_file_text.h"
#include "package/run_record_json.h"
#include "formats/read_mesh.h"
#include "formats/write_mesh.h"

// Decisions of the run folder (docs/architecture.md §4), so that a run folder and the package made from it agree:
// - type_id is the docs/design.md §8.1 name (T01 = most panels, then largest, see order_types) while the rows of
//   types.csv keep the Panelization's type order, so write → read gives the same Panelization;
// - panel_id is the §8.1 ID (Tnn-mmmm along the installation sequence), rows in face order;
// - panels.csv carries face_mark,cx,cy,cz,nx,ny,nz,qw,qx,qy,qz,tx,ty,tz,area after the 12 fixed
//   columns; of these only `face_mark` is read back (F/B; folders before it: `hand` front/back;
//   without either the face is recovered from geometry); column 3 is `mesh_triangle` (before: `face`);
// - rationalization.json: package/run_record_json.cpp (all keys: docs/architecture.md §4.5).

namespace tessella {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 12> kPanelColumns = {"panel_id", "type_id", "mesh_triangle", "x0", "y0", "z0",
                                                      "x1",       "y1",      "z1",            "x2", "y2", "z2"};
// What column 3 was called before `mesh_triangle` (a reader took it for a face mark).
constexpr const char* kOldMeshTriangleColumn = "face";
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


void check_panelization(const std::string& folder, const Panelization& p, const PanelTable& table) {
  const long face_count = p.surface.F.rows();
  const int type_count = static_cast<int>(p.types.size());
  if (static_cast<long>(p.type_of_face.size()) != face_count || p.panel_corners.rows() != face_count ||
      p.panel_corners.cols() != 9 || static_cast<long>(p.is_back.size()) != face_count)
    throw InvalidInput(folder + ": panelization has " + std::to_string(face_count) +
                       " faces but type_of_face, panel_corners or is_back disagree");
  for (long f = 0; f < face_count; ++f)
    if (p.type_of_face[f] < 0 || p.type_of_face[f] >= type_count)
      throw InvalidInput(folder + ": face " + std::to_string(f) + " has type index out of range");
  if (table.numbering.panel_id.size() != static_cast<size_t>(face_count) ||
      table.placements.size() != static_cast<size_t>(face_count) ||
      table.numbering.type_id.size() != static_cast<size_t>(type_count))
    throw InvalidInput(folder + ": the panel table does not match the panelization");
}

void write_panels_csv(const fs::path& path, const Panelization& p, const PanelTable& table, LengthUnit units) {
  write_file_atomically(path, [&](std::ostream& out) {
    using internal::ColumnUnit;
    std::vector<internal::UnitColumn> columns;
    for (size_t c = 0; c < kPanelColumns.size(); ++c)
      columns.push_back({kPanelColumns[c], c >= 3 ? ColumnUnit::length : ColumnUnit::none});
    for (const char* name : {"face_mark", "cx", "cy", "cz", "nx", "ny", "nz", "qw", "qx", "qy", "qz", "tx", "ty", "tz", "area"})
      columns.push_back({name, name[0] == 'c' || name[0] == 't' ? ColumnUnit::length
                               : name[0] == 'a'                 ? ColumnUnit::area
                                                                : ColumnUnit::none});
    out << internal::units_header(columns, units) << '\n';
    for (long f = 0; f < p.surface.F.rows(); ++f) {
      const int t = p.type_of_face[f];
      const Eigen::Matrix3d corners = panel_corner_rows(p, static_cast<int>(f));
      const PanelPlacement& placement = table.placements[f];
      out << table.numbering.panel_id[f] << ',' << table.numbering.type_id[t] << ',' << f;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) out << ',' << number(corners(k, i));
      out << ',' << (p.is_back[f] ? "B" : "F");
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.centroid[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.normal[i]);
      for (int i = 0; i < 4; ++i) out << ',' << number(placement.quaternion_wxyz[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(placement.translation[i]);
      out << ',' << number(canonical_area(p.types[t])) << '\n';
    }
  });
}

void write_types_csv(const fs::path& path, const Panelization& p, const PanelNumbering& numbering, LengthUnit units) {
  const int type_count = static_cast<int>(p.types.size());
  std::vector<int> front(type_count, 0), back(type_count, 0);
  for (long f = 0; f < p.surface.F.rows(); ++f) ++(p.is_back[f] ? back : front)[p.type_of_face[f]];
  write_file_atomically(path, [&](std::ostream& out) {
    std::vector<internal::UnitColumn> columns;
    for (size_t c = 0; c < kTypeColumns.size(); ++c)  // x1 … l2 lengths, a0 … a2 angles, area
      columns.push_back({kTypeColumns[c], c < 4 ? internal::ColumnUnit::none
                                          : c < 10 ? internal::ColumnUnit::length
                                          : c < 13 ? internal::ColumnUnit::angle
                                                   : internal::ColumnUnit::area});
    out << internal::units_header(columns, units) << '\n';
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
}

std::vector<RecordedType> recorded_types(const Panelization& p, const PanelNumbering& numbering) {
  std::vector<RecordedType> types;
  for (size_t t = 0; t < p.types.size(); ++t)
    types.push_back({numbering.type_id[t], p.types[t].x1, p.types[t].x2, p.types[t].y2});
  return types;
}

void write_surface_dev_csv(const fs::path& path, const std::vector<double>& deviations, LengthUnit units) {
  std::string text = internal::units_header({{"vertex"}, {"surface_dev", internal::ColumnUnit::length}}, units) + "\n";
  for (size_t v = 0; v < deviations.size(); ++v) text += std::to_string(v) + ',' + number(deviations[v]) + '\n';
  write_file_atomically(path, text);
}

// --- reading ---------------------------------------------------------------------------------

struct ReadTypes {
  std::vector<CanonicalTriangle> shapes;
  std::map<std::string, int> index;                ///< type_id → row
  std::vector<std::array<long, 3>> declared_counts;  ///< count, front_count, back_count
  CsvTable table;
};

// types.csv: rows in type order; type_id is a name the panels refer to.
ReadTypes read_types_csv(const fs::path& path) {
  ReadTypes read{.table = read_table(path, kTypeColumns)};
  const CsvTable& types = read.table;
  for (size_t r = 0; r < types.rows.size(); ++r) {
    const std::string& id = types.rows[r][0];
    if (id.empty()) types.fail_at(r, "empty type_id");
    if (!read.index.emplace(id, static_cast<int>(r)).second) types.fail_at(r, "duplicate type_id " + shown(id));
    const CanonicalTriangle shape{types.real(r, 4), types.real(r, 5), types.real(r, 6)};
    if (!(shape.x1 > 0) || !(shape.y2 > 0)) types.fail_at(r, "type " + shown(id) + " needs x1 > 0 and y2 > 0");
    const std::array<double, 3> l = edge_lengths(canonical_corners(shape));
    const double scale = std::max({l[0], l[1], l[2]});
    for (int k = 0; k < 3; ++k)
      if (std::abs(types.real(r, 7 + k) - l[k]) > kRelative * scale)
        types.fail_at(r, "type " + shown(id) + ": l" + std::to_string(k) + " does not match x1, x2, y2");
    read.declared_counts.push_back({types.integer(r, 1), types.integer(r, 2), types.integer(r, 3)});
    read.shapes.push_back(shape);
  }
  if (read.shapes.empty()) types.fail("no types");
  return read;
}

// Congruent to the type: the edge lengths agree under some corner correspondence. All six
// permutations of the three lengths are reachable (turning a panel over is a rotation in 3D).
// Returns whether the panel is congruent without turning over (cyclic); fails when not at all.
bool check_congruent(const CsvTable& panels, size_t r, const Eigen::Matrix3d& corners, const CanonicalTriangle& type,
                     const std::string& type_id) {
  const std::array<double, 3> panel_l = edge_lengths(corners);
  const std::array<double, 3> type_l = edge_lengths(canonical_corners(type));
  const double scale = std::max({type_l[0], type_l[1], type_l[2]});
  const auto matches = [&](const std::array<int, 3>& edge_of) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(panel_l[k] - type_l[edge_of[k]]) > kRelative * scale) return false;
    return true;
  };
  const bool cyclic = matches({0, 1, 2}) || matches({1, 2, 0}) || matches({2, 0, 1});
  const bool mirrored = matches({2, 1, 0}) || matches({1, 0, 2}) || matches({0, 2, 1});
  if (!cyclic && !mirrored)
    panels.fail_at(r, "panel " + shown(panels.rows[r][0]) + " is not congruent to its type " + shown(type_id) + " (edges " +
                          number(panel_l[0]) + ", " + number(panel_l[1]) + ", " + number(panel_l[2]) + " vs " +
                          number(type_l[0]) + ", " + number(type_l[1]) + ", " + number(type_l[2]) + ")");
  return cyclic;
}

// panels.csv's table with its fixed columns checked; column 3 may have its old name.
CsvTable read_panels_table(const fs::path& path) {
  CsvTable table = internal::read_csv_table(path);
  std::vector<const char*> fixed(kPanelColumns.begin(), kPanelColumns.end());
  if (table.header.size() > 2 && internal::bare_column_name(table.header[2]) == kOldMeshTriangleColumn)
    fixed[2] = kOldMeshTriangleColumn;
  internal::require_leading_columns(table, fixed);
  return table;
}

// panels.csv: one row per face, any order.
void read_panels_csv(const fs::path& path, const ReadTypes& types, Panelization& p) {
  const long face_count = p.surface.F.rows();
  const CsvTable panels = read_panels_table(path);
  if (static_cast<long>(panels.rows.size()) != face_count)
    panels.fail(std::to_string(panels.rows.size()) + " panels, but surface.obj has " + std::to_string(face_count) +
                " faces");
  const int mark_column = panels.find_column("face_mark");
  const int hand_column = panels.find_column("hand");  // folders written before face_mark
  p.type_of_face.assign(face_count, -1);
  p.is_back.assign(face_count, 0);
  p.panel_corners.setZero(face_count, 9);
  for (size_t r = 0; r < panels.rows.size(); ++r) {
    const long f = panels.integer(r, 2);
    if (f < 0 || f >= face_count)
      panels.fail_at(r, "mesh_triangle " + std::to_string(f) + " out of range (surface.obj has " +
                            std::to_string(face_count) + " faces)");
    if (p.type_of_face[f] >= 0) panels.fail_at(r, "mesh_triangle " + std::to_string(f) + " appears twice");
    const auto type = types.index.find(panels.rows[r][1]);
    if (type == types.index.end())
      panels.fail_at(r, "unknown type_id " + shown(panels.rows[r][1]) + " (not in types.csv)");
    p.type_of_face[f] = type->second;
    Eigen::Matrix3d corners;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) corners(k, i) = panels.real(r, 3 + 3 * k + i);
    for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(f, 3 * k) = corners.row(k);
    const bool cyclic = check_congruent(panels, r, corners, p.types[type->second], type->first);
    if (mark_column >= 0) {
      const std::string& mark = panels.rows[r][mark_column];
      if (mark != "F" && mark != "B") panels.fail_at(r, "face_mark is " + shown(mark) + ", expected F or B");
      p.is_back[f] = mark == "B";
    } else if (hand_column >= 0) {
      const std::string& hand = panels.rows[r][hand_column];
      if (hand != "front" && hand != "back") panels.fail_at(r, "hand is " + shown(hand) + ", expected front or back");
      p.is_back[f] = hand == "back";
    } else {
      p.is_back[f] = !cyclic;
    }
  }
}

void check_declared_counts(const ReadTypes& types, const Panelization& p) {
  for (int t = 0; t < static_cast<int>(p.types.size()); ++t) {
    long count = 0, back = 0;
    for (long f = 0; f < p.surface.F.rows(); ++f)
      if (p.type_of_face[f] == t) {
        ++count;
        back += p.is_back[f];
      }
    const std::array<long, 3>& declared = types.declared_counts[t];
    if (declared[0] != count || declared[1] != count - back || declared[2] != back)
      types.table.fail_at(t, "type " + shown(types.table.rows[t][0]) + " declares " + std::to_string(declared[0]) +
                                 " panels (" + std::to_string(declared[1]) + " front, " + std::to_string(declared[2]) +
                                 " back) but panels.csv has " + std::to_string(count) + " (" +
                                 std::to_string(count - back) + " front, " + std::to_string(back) + " back)");
  }
}

// rationalization.json against the panels: the faces of its layout and its types.
void check_record_matches(const std::string& path, const ReadRationalization& read, const ReadTypes& types,
                          long face_count) {
  const RunRecord& r = read.record;
  const auto fail = [&](const std::string& problem) { throw InvalidInput(path + ": " + problem); };
  // A remeshed run's panels are its layout's, whose face count the layout record gives.
  const int layout_faces = r.layout ? r.layout->remeshed.quality.faces : r.input_faces;
  if (layout_faces != face_count)
    fail((r.layout ? "layout.remeshed has " : "input has ") + std::to_string(layout_faces) +
         " faces but surface.obj has " + std::to_string(face_count));
  if (read.types.size() != types.shapes.size())
    fail(std::to_string(read.types.size()) + " types but types.csv has " + std::to_string(types.shapes.size()));
  for (size_t t = 0; t < read.types.size(); ++t) {
    const std::string where = "types[" + std::to_string(t) + "].";
    if (read.types[t].type_id && *read.types[t].type_id != types.table.rows[t][0])
      fail(where + "type_id is not types.csv's " + shown(types.table.rows[t][0]));
    if (std::abs(read.types[t].x1 - types.shapes[t].x1) > kRelative * types.shapes[t].x1)
      fail(where + "x1 does not match types.csv");
  }
}

std::vector<double> read_surface_dev_csv(const fs::path& path, long vertex_count) {
  const CsvTable table = read_table(path, kSurfaceDevColumns);
  if (table.rows.size() != static_cast<size_t>(vertex_count))
    table.fail(std::to_string(table.rows.size()) + " rows but surface.obj has " + std::to_string(vertex_count) +
               " vertices");
  std::vector<double> deviations(table.rows.size());
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (table.integer(r, 0) != static_cast<long>(r)) table.fail_at(r, "vertex " + table.rows[r][0] + " out of order");
    deviations[r] = table.real(r, 1);
  }
  return deviations;
}

Mesh read_surface(const fs::path& dir) {
  const std::string surface_path = (dir / "surface.obj").string();
  Mesh surface = read_mesh(surface_path);
  try {
    validate_mesh(surface);
  } catch (const InvalidInput& error) {
    throw InvalidInput(surface_path + ": " + error.what());
  }
  return surface;
}

}  // namespace

void write_run_folder(const std::string& folder, const RunFolder& run, const PanelTable& table) {
  const Panelization& p = run.panelization;
  const fs::path dir(folder);
  check_panelization(folder, p, table);
  // Composed first: options that are not a JSON object are refused before anything is written.
  const std::string json = rationalization_json_text(run.info, recorded_types(p, table.numbering),
                                                     folder + "/rationalization.json");
  write_obj((dir / "surface.obj").string(), p.surface);
  write_panels_csv(dir / "panels.csv", p, table, run.info.units);
  write_types_csv(dir / "types.csv", p, table.numbering, run.info.units);
  write_file_atomically(dir / "rationalization.json", json);
  if (!run.info.vertex_surface_dev.empty())
    write_surface_dev_csv(dir / "surface_dev.csv", run.info.vertex_surface_dev, run.info.units);
}

RunFolder read_run_folder(const std::string& folder, const RunFolderChecks& checks) {
  const fs::path dir(folder);
  if (!fs::exists(dir)) throw InvalidInput(folder + ": run folder does not exist");
  if (!fs::is_directory(dir)) throw InvalidInput(folder + ": not a folder (expected a run folder)");
  for (const char* name : {"surface.obj", "panels.csv", "types.csv", "rationalization.json"})
    if (!fs::is_regular_file(dir / name))
      throw InvalidInput((dir / name).string() + ": missing (a run folder holds surface.obj, panels.csv, types.csv "
                                                 "and rationalization.json)");
  RunFolder run;
  Panelization& p = run.panelization;
  p.surface = read_surface(dir);
  const ReadTypes types = read_types_csv(dir / "types.csv");
  p.types = types.shapes;
  read_panels_csv(dir / "panels.csv", types, p);
  if (checks.declared_counts) check_declared_counts(types, p);
  const std::string json_path = (dir / "rationalization.json").string();
  ReadRationalization read = read_rationalization_json(json_path);
  check_record_matches(json_path, read, types, p.surface.F.rows());
  run.info = std::move(read.record);
  if (fs::is_regular_file(dir / "surface_dev.csv"))
    run.info.vertex_surface_dev = read_surface_dev_csv(dir / "surface_dev.csv", p.surface.V.rows());
  return run;
}

}  // namespace tessella
