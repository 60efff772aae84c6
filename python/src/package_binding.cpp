// tessella.fabricate, audit, write_run_folder, read_run_folder, write_package, read_package, and
// the Package object.
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "binding.h"
#include "core/errors.h"
#include "package/audit_package.h"
#include "package/fabrication_record.h"
#include "package/make_package.h"
#include "package/owned_output_folder.h"
#include "package/read_package.h"
#include "package/write_package.h"
#include "package/write_run_output.h"

namespace tessella::python {

py::dict panelization_dict(const Panelization& p) {
  py::dict d;
  py::list V, F, corners, types;
  for (Eigen::Index i = 0; i < p.surface.V.rows(); ++i)
    V.append(py::make_tuple(p.surface.V(i, 0), p.surface.V(i, 1), p.surface.V(i, 2)));
  for (Eigen::Index f = 0; f < p.surface.F.rows(); ++f) {
    F.append(py::make_tuple(p.surface.F(f, 0), p.surface.F(f, 1), p.surface.F(f, 2)));
    py::list rows;
    for (int k = 0; k < 3; ++k)
      rows.append(py::make_tuple(p.panel_corners(f, 3 * k), p.panel_corners(f, 3 * k + 1), p.panel_corners(f, 3 * k + 2)));
    corners.append(rows);
  }
  for (const CanonicalTriangle& t : p.types) types.append(py::make_tuple(t.x1, t.x2, t.y2));
  d["V"] = V;
  d["F"] = F;
  d["types"] = types;
  d["type_of_face"] = p.type_of_face;
  d["panel_corners"] = corners;
  py::list is_back;
  for (const char b : p.is_back) is_back.append(b != 0);
  d["is_back"] = is_back;
  return d;
}

namespace {

namespace fs = std::filesystem;

// fabricate() and write_run_folder() take a Run, or anything with a .run (RationalizeResult,
// ClusterResult), or the path of a run folder.
std::shared_ptr<RunFolder> run_of(const py::handle& object) {
  if (py::isinstance<RunFolder>(object)) return object.cast<std::shared_ptr<RunFolder>>();
  if (py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(object));
    auto run = std::make_shared<RunFolder>();
    py::gil_scoped_release release;
    *run = read_run_folder(path);
    return run;
  }
  if (py::hasattr(object, "run")) return object.attr("run").cast<std::shared_ptr<RunFolder>>();
  throw py::type_error("expected a Run, a RationalizeResult, a ClusterResult or a run folder path");
}

std::string path_of(const py::handle& object) {
  return py::str(py::module_::import("os").attr("fspath")(object));
}

// The composition of `tessella fabricate` (cli/fabricate_command.cpp run_fabricate): the same
// settings, record and make_package, so that write_package writes the same bytes.
std::unique_ptr<PackageHolder> fabricate_binding(const py::handle& run_object, const FabricationSettings& settings,
                                                 int threads) {
  const std::shared_ptr<RunFolder> run = run_of(run_object);
  auto holder = std::make_unique<PackageHolder>();
  py::gil_scoped_release release;
  const FabricationPlan plan = plan_fabrication(settings);
  ThreadLimit limit(threads);
  const FabricationRecord record = fabrication_record(*run, settings, plan);
  MadePackage made = make_package(*run, record);
  holder->package = std::move(made.package);
  holder->layouts = std::move(made.layouts);
  holder->record = record;
  return holder;
}

// As the CLI refuses `-o` onto the folder its input lies in: writing would replace the input.
void refuse_output_over_input(const std::string& output, const std::string& input) {
  if (!input.empty() && folder_owns_file(output, input))
    throw InvalidInput(input + ": is a file of the output folder " + output +
                       ", which this call replaces; copy it elsewhere or write to another folder");
}

void write_package_binding(const PackageHolder& holder, const py::handle& path, bool force) {
  if (!holder.record)
    throw py::value_error("this Package was read from a folder without fabrication.json: the options it was made "
                          "with are unknown; fabricate its run again to write it");
  const std::string output = path_of(path);
  refuse_output_over_input(output, holder.package.run.input_path);
  py::gil_scoped_release release;
  write_package(output, holder.package, holder.layouts, holder.record->exports, force);
}

void write_run_folder_binding(const py::handle& run_object, const py::handle& path, bool force) {
  const std::shared_ptr<RunFolder> run = run_of(run_object);
  const std::string output = path_of(path);
  refuse_output_over_input(output, run->info.input_path);
  py::gil_scoped_release release;
  write_run_output(output, run->panelization, run->info, force);
}

// A folder with fabrication.json is the package its run files and options make (what `tessella
// audit` rebuilds and compares); an older folder is read from its tables alone.
std::unique_ptr<PackageHolder> read_package_binding(const py::handle& path) {
  const std::string folder = path_of(path);
  auto holder = std::make_unique<PackageHolder>();
  py::gil_scoped_release release;
  const std::filesystem::path record_path = std::filesystem::path(folder) / kFabricationRecordName;
  std::error_code error;
  if (std::filesystem::exists(record_path, error)) {
    const RunFolder run = read_run_folder(folder);
    FabricationRecord record = read_fabrication_record(record_path);
    MadePackage made = make_package(run, record);
    holder->package = std::move(made.package);
    holder->layouts = std::move(made.layouts);
    holder->record = std::move(record);
    return holder;
  }
  holder->package = read_package(folder);
  return holder;
}

// A temporary folder (mkdtemp), removed with everything in it however the audit ends.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::string name = (std::filesystem::temp_directory_path() / "tessella-audit-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr)
      throw IoError(name + ": cannot create a temporary folder (" + std::strerror(errno) + ")");
    path = name;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

// `tessella audit` (package/audit_package.h): the package rebuilt from a folder's run files and
// fabrication.json and every file compared. A Package in memory is written first, into a
// temporary folder, exactly as write_package writes it.
std::unique_ptr<PackageAudit> audit_binding(const py::handle& package_or_path,
                                            const std::optional<std::string>& tolerance) {
  auto result = std::make_unique<PackageAudit>();
  if (py::isinstance<PackageHolder>(package_or_path)) {
    const PackageHolder& holder = package_or_path.cast<const PackageHolder&>();
    const TemporaryFolder scratch;
    write_package_binding(holder, py::str((scratch.path / "package").string()), false);
    py::gil_scoped_release release;
    *result = audit_package({.package_folder = (scratch.path / "package").string(), .tolerance = tolerance.value_or("")});
    return result;
  }
  const std::string folder = path_of(package_or_path);
  py::gil_scoped_release release;
  *result = audit_package({.package_folder = folder, .tolerance = tolerance.value_or("")});
  return result;
}

template <class T, class Get>
py::array column(const std::vector<T>& rows, Get get) {
  using V = decltype(get(rows.front()));
  py::array_t<V> a(static_cast<py::ssize_t>(rows.size()));
  auto w = a.template mutable_unchecked<1>();
  for (size_t i = 0; i < rows.size(); ++i) w(i) = get(rows[i]);
  return a;
}

template <class T, class Get>
py::array rows3(const std::vector<T>& rows, Get get) {
  using V = std::decay_t<decltype(get(rows.front())[0])>;
  py::array_t<V> a({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto w = a.template mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) w(i, k) = get(rows[i])[k];
  return a;
}

py::array panel_matrices(const std::vector<Panel>& panels, Eigen::Matrix3d Panel::*member) {
  py::array_t<double> a({static_cast<py::ssize_t>(panels.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto w = a.mutable_unchecked<3>();
  for (size_t i = 0; i < panels.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) w(i, r, c) = (panels[i].*member)(r, c);
  return a;
}

py::dict job_dict(const JobInfo& j) {
  py::dict d;
  d["input_path"] = j.input_path;
  d["input_sha256"] = j.input_sha256;
  d["tool_version"] = j.tool_version;
  d["project"] = j.project_name;
  d["client"] = j.client;
  d["drawing_prefix"] = j.drawing_prefix;
  d["revision"] = j.revision;
  d["issue_date"] = j.issue_date;
  d["drawn_by"] = j.drawn_by;
  d["checked_by"] = j.checked_by;
  d["status"] = j.status;
  py::list revisions;
  for (const Revision& r : j.revisions) {
    py::dict entry;
    entry["revision"] = r.revision;
    entry["date"] = r.date;
    entry["description"] = r.description;
    revisions.append(entry);
  }
  d["revisions"] = revisions;
  d["glass_makeup"] = j.glass_makeup;
  d["allow_mirror"] = j.allow_mirror;
  d["units"] = unit_name(j.units);
  d["joint_width_mm"] = j.joint_width_mm;
  d["kerf_mm"] = j.kerf_mm;
  d["glass_thickness_mm"] = j.glass_thickness_mm;
  py::list stock;
  for (const StockSize& size : j.stock_sizes) {
    py::dict item;
    item["width_mm"] = size.width_mm;
    item["height_mm"] = size.height_mm;
    stock.append(item);
  }
  d["stock_sizes"] = stock;
  return d;
}

py::dict type_dict(const PanelType& t) {
  py::dict d;
  d["id"] = t.id;
  d["x1"] = t.shape.x1;
  d["x2"] = t.shape.x2;
  d["y2"] = t.shape.y2;
  d["count"] = t.count;
  d["front_count"] = t.front_count;
  d["back_count"] = t.back_count;
  d["area"] = t.area;
  d["edge_lengths"] = t.edge_lengths;
  d["angles_deg"] = t.angles_deg;
  d["template_deviation"] = t.template_deviation;
  d["panels"] = t.panels;
  return d;
}

py::dict package_dict(const PackageHolder& h) {
  const Package& p = h.package;
  py::dict d;
  d["job"] = job_dict(p.job);
  d["open_seam_edges"] = p.run.open_seam_edges;
  d["audit"] = audit_dict(p.audit);
  py::list types, panels, joints, members;
  for (const PanelType& t : p.types) types.append(type_dict(t));
  for (const Panel& q : p.panels) {
    py::dict r;
    r["id"] = q.id;
    r["mesh_triangle"] = q.face;
    r["face_mark"] = face_mark(q);
    r["type"] = p.types[q.type].id;
    r["is_back"] = q.is_back;
    r["zone"] = q.zone;
    r["sequence"] = q.sequence;
    r["nodes"] = q.nodes;
    r["area"] = q.area;
    r["max_joint_dev"] = q.max_joint_dev;
    r["centroid"] = py::make_tuple(q.centroid.x(), q.centroid.y(), q.centroid.z());
    r["quaternion_wxyz"] = py::make_tuple(q.quaternion_wxyz(0), q.quaternion_wxyz(1), q.quaternion_wxyz(2), q.quaternion_wxyz(3));
    r["translation"] = py::make_tuple(q.translation.x(), q.translation.y(), q.translation.z());
    panels.append(r);
  }
  for (const Joint& j : p.joints) {
    py::dict r;
    r["id"] = j.id;
    r["panel_a"] = p.panels[j.panel_a].id;
    r["panel_b"] = p.panels[j.panel_b].id;
    r["node_u"] = j.node_u;
    r["node_v"] = j.node_v;
    r["length"] = j.length;
    r["dev"] = j.dev;
    r["gap"] = j.gap;
    r["slip"] = j.slip;
    r["step"] = j.step;
    r["pass"] = j.pass;
    joints.append(r);
  }
  for (const Member& m : p.members) {
    py::dict r;
    r["id"] = m.id;
    r["node_u"] = m.node_u;
    r["node_v"] = m.node_v;
    r["length"] = m.length;
    r["dihedral_deg"] = m.dihedral_deg;
    r["is_boundary"] = m.is_boundary;
    r["member_type"] = m.member_type;
    members.append(r);
  }
  d["types"] = types;
  d["panels"] = panels;
  d["joints"] = joints;
  d["members"] = members;
  return d;
}

}  // namespace

static void bind_audit_and_types(py::module_& m) {
  py::class_<AuditSummary>(m, "AuditSummary", "The joint audit (audit.json); lengths in model units.")
      .def_readonly("passed", &AuditSummary::pass, "every check: ε, clashes, joint range, surface tolerance")
      .def_readonly("tolerance_absolute", &AuditSummary::tolerance_absolute, "ε, model units")
      .def_readonly("tolerance_relative", &AuditSummary::tolerance_relative, "ε as a fraction of the diagonal")
      .def_readonly("diagonal", &AuditSummary::diagonal)
      .def_readonly("panels", &AuditSummary::panels)
      .def_readonly("types", &AuditSummary::types)
      .def_readonly("joints", &AuditSummary::joints)
      .def_readonly("dev_max", &AuditSummary::dev_max, "largest joint deviation")
      .def_readonly("dev_mean", &AuditSummary::dev_mean)
      .def_readonly("dev_rms", &AuditSummary::dev_rms)
      .def_readonly("dev_p95", &AuditSummary::dev_p95)
      .def_readonly("max_opening", &AuditSummary::max_opening)
      .def_readonly("max_overlap", &AuditSummary::max_overlap, "a positive magnitude")
      .def_readonly("max_slip", &AuditSummary::max_slip)
      .def_readonly("max_step", &AuditSummary::max_step)
      .def_readonly("corner_dev_max", &AuditSummary::corner_dev_max)
      .def_readonly("corner_dev_mean", &AuditSummary::corner_dev_mean)
      .def_readonly("corner_dev_rms", &AuditSummary::corner_dev_rms)
      .def_readonly("surface_dev_max", &AuditSummary::surface_dev_max)
      .def_readonly("surface_dev_mean", &AuditSummary::surface_dev_mean)
      .def_readonly("violations", &AuditSummary::violations, "joints with dev > ε")
      .def_readonly("joint_width", &AuditSummary::joint_width, "nominal joint width (0: not checked)")
      .def_readonly("joint_min", &AuditSummary::joint_min)
      .def_readonly("joint_max", &AuditSummary::joint_max)
      .def_readonly("clashes", &AuditSummary::clashes)
      .def_readonly("out_of_range", &AuditSummary::out_of_range)
      .def_readonly("surface_tolerance", &AuditSummary::surface_tolerance, "0: none")
      .def_readonly("surface_pass", &AuditSummary::surface_pass)
      .def("to_dict", &audit_dict)
      .def("__repr__", [](const AuditSummary& a) {
        return std::string("<AuditSummary ") + (a.pass ? "PASS" : "FAIL") + ", " + std::to_string(a.joints) +
               " joints, " + std::to_string(a.violations) + " violations>";
      });

  py::class_<PanelType>(m, "PanelType", "One panel type T01, T02, …: lengths in model units.")
      .def_readonly("id", &PanelType::id)
      .def_property_readonly("shape", [](const PanelType& t) { return py::make_tuple(t.shape.x1, t.shape.x2, t.shape.y2); },
                             "(x1, x2, y2): corners (0,0), (x1,0), (x2,y2) in the drawing frame")
      .def_readonly("count", &PanelType::count)
      .def_readonly("front_count", &PanelType::front_count)
      .def_readonly("back_count", &PanelType::back_count)
      .def_readonly("area", &PanelType::area, "model units²")
      .def_readonly("edge_lengths", &PanelType::edge_lengths, "(l0, l1, l2) = |c1−c0|, |c2−c1|, |c0−c2|")
      .def_readonly("angles_deg", &PanelType::angles_deg, "interior angles at c0, c1, c2, degrees")
      .def_readonly("template_deviation", &PanelType::template_deviation,
                    "largest corner deviation of its panels from their faces")
      .def_readonly("panels", &PanelType::panels, "indices into the package's panels, in sequence order")
      .def("to_dict", &type_dict)
      .def("__repr__", [](const PanelType& t) { return "<PanelType " + t.id + " ×" + std::to_string(t.count) + ">"; });

}

static void bind_package_class(py::module_& m) {
  py::class_<PackageHolder>(m, "Package",
                            "A fabrication package in memory (docs/design.md §4): types T01 … by count, panels "
                            "numbered in installation order, joints, nodes, members and the audit. Arrays are "
                            "copies, in face order for panels; lengths in model units.")
      .def_property_readonly("passed", [](const PackageHolder& h) { return h.package.audit.pass; },
                             "the audit passed (the CLI exits 1 otherwise)")
      .def_property_readonly("audit", [](const PackageHolder& h) { return h.package.audit; })
      .def_property_readonly("types", [](const PackageHolder& h) { return h.package.types; }, "list of PanelType")
      .def_property_readonly("job", [](const PackageHolder& h) { return job_dict(h.package.job); },
                             "title-block and fabrication facts (lengths in mm where the key says so)")
      .def_property_readonly("units", [](const PackageHolder& h) { return unit_name(h.package.job.units); })
      .def_property_readonly("open_seam_edges", [](const PackageHolder& h) { return h.package.run.open_seam_edges; },
                             "the run's input had this many boundary edges on open seams: joints no audit sees")
      .def_property_readonly("input_warnings", [](const PackageHolder& h) { return h.package.run.input_warnings; },
                             "what reading the run's input found, one line each")
      .def_property_readonly("run", [](const PackageHolder& h) {
        return std::make_shared<RunFolder>(RunFolder{h.package.panelization, h.package.run});
      }, "the Run with the types renumbered T01 … (as the package folder's run files)")
      .def_property_readonly("V", [](const PackageHolder& h) { return h.package.panelization.surface.V; },
                             "(n, 3) float64 node positions")
      .def_property_readonly("F", [](const PackageHolder& h) { return h.package.panelization.surface.F; })
      .def_property_readonly("panel_ids", [](const PackageHolder& h) {
        std::vector<std::string> ids;
        for (const Panel& p : h.package.panels) ids.push_back(p.id);
        return ids;
      }, "\"T03-0127\" per face")
      .def_property_readonly("panel_type", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.type; }); },
                             "(m,) int: index into types")
      .def_property_readonly("panel_zone", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.zone; }); })
      .def_property_readonly("panel_sequence", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.sequence; }); },
                             "(m,) int: 1-based installation order")
      .def_property_readonly("panel_is_back", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.is_back; }); })
      .def_property_readonly("panel_area", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.area; }); })
      .def_property_readonly("panel_max_joint_dev", [](const PackageHolder& h) { return column(h.package.panels, [](const Panel& p) { return p.max_joint_dev; }); })
      .def_property_readonly("panel_nodes", [](const PackageHolder& h) { return rows3(h.package.panels, [](const Panel& p) { return p.nodes; }); })
      .def_property_readonly("panel_corners", [](const PackageHolder& h) { return panel_matrices(h.package.panels, &Panel::corners); },
                             "(m, 3, 3) [panel, corner, xyz]")
      .def_property_readonly("panel_rotation", [](const PackageHolder& h) { return panel_matrices(h.package.panels, &Panel::rotation); },
                             "(m, 3, 3): drawing frame → model (model = R · drawing + translation)")
      .def_property_readonly("panel_translation", [](const PackageHolder& h) { return rows3(h.package.panels, [](const Panel& p) { return p.translation; }); })
      .def_property_readonly("panel_normal", [](const PackageHolder& h) { return rows3(h.package.panels, [](const Panel& p) { return p.normal; }); })
      .def_property_readonly("joint_ids", [](const PackageHolder& h) {
        std::vector<std::string> ids;
        for (const Joint& j : h.package.joints) ids.push_back(j.id);
        return ids;
      })
      .def_property_readonly("joint_panels", [](const PackageHolder& h) {
        py::array_t<int> a({static_cast<py::ssize_t>(h.package.joints.size()), py::ssize_t{2}});
        auto w = a.mutable_unchecked<2>();
        for (size_t j = 0; j < h.package.joints.size(); ++j) w(j, 0) = h.package.joints[j].panel_a, w(j, 1) = h.package.joints[j].panel_b;
        return a;
      }, "(j, 2) int: the two panels (indices) of each joint")
      .def_property_readonly("joint_dev", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.dev; }); })
      .def_property_readonly("joint_gap", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.gap; }); },
                             "+ opening, − overlap, in the tangent plane")
      .def_property_readonly("joint_slip", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.slip; }); })
      .def_property_readonly("joint_step", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.step; }); })
      .def_property_readonly("joint_length", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.length; }); })
      .def_property_readonly("joint_pass", [](const PackageHolder& h) { return column(h.package.joints, [](const Joint& j) { return j.pass; }); })
      .def_property_readonly("member_length", [](const PackageHolder& h) { return column(h.package.members, [](const Member& m) { return m.length; }); })
      .def_property_readonly("member_dihedral_deg", [](const PackageHolder& h) { return column(h.package.members, [](const Member& m) { return m.dihedral_deg; }); })
      .def_property_readonly("member_types", [](const PackageHolder& h) {
        std::vector<std::string> types;
        for (const Member& m : h.package.members) types.push_back(m.member_type);
        return types;
      }, "\"L01\" … per member: lengths grouped within the member tolerance")
      .def("to_dict", &package_dict, "Plain Python values: json.dump()-able.")
      .def("__repr__", [](const PackageHolder& h) {
        return "<tessella.Package " + std::to_string(h.package.panels.size()) + " panels, " +
               std::to_string(h.package.types.size()) + " types, audit " + (h.package.audit.pass ? "PASS" : "FAIL") + ">";
      });

}

static void bind_audit_result(py::module_& m) {
  py::class_<PackageAudit>(m, "AuditResult",
                           "`tessella audit`: the package rebuilt from its run files and fabrication.json and every "
                           "file compared with the stored one; the joint audit of the rebuild.")
      .def_readonly("summary", &PackageAudit::summary)
      .def_property_readonly("passed", [](const PackageAudit& a) { return a.summary.pass; },
                             "the joint audit passed (with matches_stored, what `tessella audit` exits 0 for)")
      .def_property_readonly("matches_stored", [](const PackageAudit& a) { return a.differences.empty(); },
                             "every stored file agrees with the rebuild, and the manifest with the files")
      .def_readonly("differences", &PackageAudit::differences, "one line per file, row and field that disagree")
      .def_readonly("files_compared", &PackageAudit::files_compared, "files of the rebuild compared with the stored")
      .def_property_readonly("units", [](const PackageAudit& a) { return unit_name(a.units); })
      .def_property_readonly("joint_dev", [](const PackageAudit& a) { return column(a.joints, [](const Joint& j) { return j.dev; }); },
                             "(j,) float64 recomputed joint deviations, model units, in joints.csv order")
      .def("to_dict", [](const PackageAudit& a) {
        py::dict d = audit_dict(a.summary);
        d["matches_stored"] = a.differences.empty();
        d["files_compared"] = a.files_compared;
        d["differences"] = a.differences;
        return d;
      })
      .def("__repr__", [](const PackageAudit& a) {
        return std::string("<tessella.AuditResult ") + (a.summary.pass ? "PASS" : "FAIL") + ", " +
               std::to_string(a.summary.violations) + " violations" +
               (a.differences.empty() ? "" : ", " + std::to_string(a.differences.size()) + " differences from the rebuild") + ">";
      });
}

static void bind_fabricate(py::module_& m) {
  m.def(
      "fabricate",
      [](const py::handle& run, const std::string& joint, const std::string& kerf, const std::string& sheet,
         const std::string& project, const std::string& glass_thickness, const std::string& dxf_version,
         bool gpu_instancing, bool ifc, const std::string& member_section, const std::string& member_tolerance,
         const std::optional<std::string>& tolerance, const std::optional<std::string>& joint_min,
         const std::optional<std::string>& joint_max, const std::string& sheet_size,
         const std::optional<std::string>& project_file, const std::string& client, const std::string& revision,
         const std::string& drawn_by, const std::string& checked_by, const std::string& drawing_prefix,
         const std::string& glass_makeup, const std::optional<std::string>& date, const std::string& sheet_trim,
         int zone_size, const std::string& type_sheets, const std::string& status, int threads) {
        FabricationSettings s;
        s.joint = joint;
        s.kerf = kerf;
        s.sheet = sheet;
        s.project = project;
        s.glass_thickness = glass_thickness;
        s.dxf_version = dxf_version;
        s.gpu_instancing = gpu_instancing;
        s.ifc = ifc;
        s.member_section = member_section;
        s.member_tolerance = member_tolerance;
        s.tolerance = tolerance.value_or("");
        s.joint_min = joint_min.value_or("");
        s.joint_max = joint_max.value_or("");
        s.sheet_size = sheet_size;
        s.project_file = project_file.value_or("");
        s.client = client;
        s.revision = revision;
        s.drawn_by = drawn_by;
        s.checked_by = checked_by;
        s.drawing_prefix = drawing_prefix;
        s.glass_makeup = glass_makeup;
        s.date = date.value_or("");
        s.sheet_trim = sheet_trim;
        s.zone_size = zone_size;
        s.type_sheets = type_sheets;
        s.status = status;
        return fabricate_binding(run, s, threads);
      },
      py::arg("run"), py::kw_only(), py::arg("joint") = "12mm", py::arg("kerf") = "3mm",
      py::arg("sheet") = FabricationSettings{}.sheet, py::arg("project") = "tessella", py::arg("glass_thickness") = "10mm",
      py::arg("dxf_version") = "r2000", py::arg("gpu_instancing") = false, py::arg("ifc") = true,
      py::arg("member_section") = "60x120mm", py::arg("member_tolerance") = "1mm", py::arg("tolerance") = py::none(),
      py::arg("joint_min") = py::none(), py::arg("joint_max") = py::none(), py::arg("sheet_size") = "A1",
      py::arg("project_file") = py::none(), py::arg("client") = "", py::arg("revision") = "", py::arg("drawn_by") = "",
      py::arg("checked_by") = "", py::arg("drawing_prefix") = "", py::arg("glass_makeup") = "",
      py::arg("date") = py::none(), py::arg("sheet_trim") = FabricationSettings{}.sheet_trim, py::arg("zone_size") = 100,
      py::arg("type_sheets") = FabricationSettings{}.type_sheets, py::arg("status") = "", py::arg("threads") = 0,
      "The fabrication package of a run (`tessella fabricate`, same defaults and messages): run is a Run, a "
      "RationalizeResult, a ClusterResult or a run folder path. Lengths are text with a unit, a bare number "
      "is mm: joint (joint width; the cut outline is inset by half), kerf, glass_thickness, member_tolerance, "
      "sheet \"WIDTHxHEIGHT[,WIDTHxHEIGHT…]\" (stock sizes, jumbo first), member_section \"WIDTHxDEPTH\", joint_min/joint_max (glass-to-glass; None: half "
      "and 1.5 × the joint), sheet_trim. tolerance: the audit's ε (None: the run's). date: YYYY-MM-DD (None: the "
      "project file's, SOURCE_DATE_EPOCH's or today's, UTC). type_sheets: \"packed\" (several types per drawing "
      "sheet) or \"one\"; status: the title blocks' issue status (empty: the project file's, else PRELIMINARY). An audit that fails is a result "
      "(Package.passed), not an error. Nothing is written: see write_package.");
}

static void bind_folders(py::module_& m) {
  m.def("write_package", &write_package_binding, py::arg("package"), py::arg("path"), py::kw_only(),
        py::arg("force") = false,
        "Writes the package folder (drawings/, cutting/, assembly.glb/.ifc, schedule.xlsx, report.html, tables "
        "and run files, fabrication.json, tessella-manifest.json) as `tessella fabricate` does, byte for byte: staged "
        "beside `path` and swapped in whole only when complete. Refuses (ValueError) a path that is a file or a "
        "folder that is not tessella's (no tessella-manifest.json); an existing tessella folder is replaced, and "
        "files a user added to it are kept. A file of it that changed since tessella wrote it is refused "
        "(ValueError naming it) unless force=True. A package read from a folder without fabrication.json cannot be "
        "written (ValueError).");
  m.def("write_run_folder", &write_run_folder_binding, py::arg("run"), py::arg("path"), py::kw_only(),
        py::arg("force") = false,
        "Writes a run folder (surface.obj, panels.csv, types.csv, rationalization.json, surface_dev.csv) as "
        "`tessella rationalize` does, with its tessella-manifest.json, staged and swapped in whole; the same checks "
        "as write_package, and files a user added are kept.");
  m.def(
      "read_run_folder",
      [](const std::string& path) {
        auto run = std::make_shared<RunFolder>();
        py::gil_scoped_release release;
        *run = read_run_folder(path);
        return run;
      },
      py::arg("path"), "Reads and validates a run folder; ValueError \"FILE: problem\" when malformed.");
  m.def("read_package", &read_package_binding, py::arg("path"),
        "Reads a package folder back into a Package: with fabrication.json, the package its run files and recorded "
        "options make (as `tessella audit` rebuilds it; write_package writes it again); without, its tables "
        "alone. ValueError when malformed.");
  m.def("audit", &audit_binding, py::arg("package"), py::arg("tolerance") = py::none(),
        "`tessella audit`: rebuilds a package folder (a path) from its run files and fabrication.json and "
        "compares every file (differences, matches_stored) and the manifest; a Package in memory is first "
        "written to a temporary folder as write_package writes it. tolerance: the joint audit's ε (\"3mm\", "
        "\"0.05%\"; None: the package's). A failed audit is a result (passed False), not an error.");
}

void bind_package(py::module_& m) {
  bind_audit_and_types(m);
  bind_package_class(m);
  bind_audit_result(m);
  bind_fabricate(m);
  bind_folders(m);
}

}  // namespace tessella::python
