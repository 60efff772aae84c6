// tessella.rationalize, cluster and fair, and the objects they return.
#include <chrono>

#include <nlohmann/json.hpp>

#include "binding.h"
#include "core/errors.h"
#include "core/validate_mesh.h"
#include "package/rationalize_settings.h"
#include "package/remesh_settings.h"
#include "package/cluster_run.h"
#include "package/fair_settings.h"
#include "package/rationalize_run.h"
#include "optimize/remesh_surface.h"
#include "optimize/cluster_triangles.h"
#include "optimize/fair_skew.h"
#include "optimize/place_panels.h"
#include "core/weld_vertices.h"
#include "package/load_input.h"

namespace tessella::python {
namespace {

// A Mesh, or V and F arrays; `units` (None: the Mesh's, or m) overrides the Mesh's.
InputMesh input_of(const py::handle& mesh, const py::object& F, const std::optional<std::string>& units) {
  InputMesh input;
  if (py::isinstance<InputMesh>(mesh)) {
    if (!F.is_none()) throw py::value_error("give a Mesh, or V and F arrays, not a Mesh and F");
    input = mesh.cast<const InputMesh&>();
  } else {
    if (F.is_none()) throw py::value_error("give a Mesh, or V and F arrays (F is missing)");
    Mesh arrays;
    arrays.V = vertices_from_array(mesh);
    arrays.F = faces_from_array(F, arrays.V.rows());
    input = prepare_input(arrays, "mesh", {.units = units.value_or("m"), .weld = "off"});
    input.path.clear();
  }
  if (units) input.units = unit_from(*units);
  return input;
}

// A result's surface as a Mesh to pass on (a copy, prepared as an input named `name`, no path).
InputMesh mesh_copy(const Mesh& surface, LengthUnit units, const char* name) {
  InputMesh mesh = prepare_input(surface, name, {.units = unit_name(units), .weld = "off"});
  mesh.path.clear();
  return mesh;
}

Topology topology_of(const InputMesh& input) {
  try {
    return validate_mesh(input.mesh).topology;
  } catch (const InvalidInput& error) {
    throw InvalidInput(input_label(input) + ": " + error.what());
  }
}

// The progress callback's bridge: called on the rationalizing thread with the GIL released, it
// takes the GIL, runs the Python callback and checks for Ctrl-C. KeyboardInterrupt (raised by the
// callback or by a signal) stops the run with its best iterate; any other exception stops it and
// is raised again once the run has ended.
struct ProgressBridge {
  py::object callback;
  bool stop = false;
  std::optional<py::error_already_set> error;

  void operator()(const IterationStats& stats) {
    py::gil_scoped_acquire gil;
    if (stop) return;
    try {
      if (!callback.is_none()) callback(stats);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      stop = true;
      if (!e.matches(PyExc_KeyboardInterrupt)) error = std::move(e);
    }
  }
};

std::unique_ptr<RationalizeRun> rationalize_binding(
    const py::handle& mesh, const py::object& F, const std::string& tolerance_text,
    const std::optional<std::string>& surface_tolerance, int types, const std::optional<int>& max_types,
    const std::string& mode, bool min_types, bool merge_types, bool design_classes, double merge_budget, bool allow_mirror,
    double custom_share, double fairness, double alpha, double beta, int max_iterations, int stall_iterations,
    const std::string& weights, double crease_angle, bool accelerate, bool fair, const std::optional<std::string>& remesh,
    const std::optional<double>& remesh_direction_deg, bool compare_layouts, const std::optional<std::string>& units,
    int threads, const py::object& on_iteration) {
  if (remesh && fair) throw py::value_error("remesh and fair: a remeshed layout is regular already; give one of them");
  if (max_types && *max_types < 1) throw py::value_error("max_types must be at least 1 (or None: the default)");
  if (!on_iteration.is_none() && !PyCallable_Check(on_iteration.ptr()))
    throw py::type_error("on_iteration must be callable (it receives an IterationStats)");
  const std::string surface_text = surface_tolerance.value_or("none");
  if (surface_text.find(',') != std::string::npos)
    throw py::value_error("surface_tolerance '" + surface_text +
                          "': one bound per call (call rationalize once per bound to sweep)");

  const InputMesh input = input_of(mesh, F, units);
  RationalizeSettings settings;
  settings.tolerance = tolerance_text;
  settings.mode = mode;
  settings.types = types;
  settings.max_types = max_types.value_or(0);
  settings.min_types = min_types;
  settings.no_merge = !merge_types;
  settings.no_design_classes = !design_classes;
  settings.merge_budget = merge_budget;
  settings.no_mirror = !allow_mirror;
  settings.custom_share = custom_share;
  settings.fairness = fairness;
  settings.alpha = alpha;
  settings.beta = beta;
  settings.max_iterations = max_iterations;
  settings.stall_iterations = stall_iterations;
  settings.weights = weights;
  settings.surface_tolerance = surface_text;
  settings.crease_angle = crease_angle;
  settings.accel = accelerate;
  settings.fair = fair;
  settings.remesh = remesh.value_or("");
  settings.remesh_direction = remesh_direction_deg;
  settings.compare_layouts = compare_layouts;
  ProgressBridge bridge;
  bridge.callback = on_iteration;
  auto run = std::make_unique<RationalizeRun>();
  RationalizedRun composed;
  {
    py::gil_scoped_release release;
    ThreadLimit limit(threads);
    // The composition of `tessella rationalize` (package/rationalize_run.h), remesh and fair included.
    composed = rationalize_input(input, settings, input_label(input), 5'000'000,
                                 {.on_iteration = [&bridge](const IterationStats& stats) { bridge(stats); },
                                  .stop_requested = [&bridge] { return bridge.stop; }});
  }
  if (bridge.error) throw *bridge.error;
  run->result = std::move(composed.result);
  run->run = std::make_shared<RunFolder>();
  run->run->info = std::move(composed.record);
  run->joints = joint_deviations(run->result.panels, composed.topology);
  run->edges = composed.topology.edges;
  run->run->panelization = std::move(run->result.panels);
  return run;
}

struct ClusterRun {
  std::shared_ptr<RunFolder> run;
  double summed_distance = 0.0;
  CornerDeviations corners;
  JointDeviations joints;
  Eigen::MatrixX2i edges;
  double seconds = 0.0;
};

std::unique_ptr<ClusterRun> cluster_binding(const py::handle& mesh, const py::object& F, int types,
                                            bool allow_mirror, const std::string& tolerance_text,
                                            const std::optional<std::string>& units, int threads) {
  const InputMesh input = input_of(mesh, F, units);
  parse_tolerance_option("--tolerance", tolerance_text, input.units);
  auto result = std::make_unique<ClusterRun>();
  ClusteredRun run;
  {
    // The composition of `tessella cluster` (package/cluster_run.h).
    py::gil_scoped_release release;
    ThreadLimit limit(threads);
    run = cluster_input(input, types, allow_mirror, tolerance_text, input_label(input));
  }
  result->run = std::make_shared<RunFolder>(RunFolder{std::move(run.panels), std::move(run.record)});
  result->summed_distance = run.summed_distance;
  result->joints = std::move(run.joints);
  result->corners = run.corners;
  result->edges = input.topology.edges;
  result->seconds = run.seconds;
  return result;
}

struct FairRun {
  FairSkewResult result;
  LengthUnit units = LengthUnit::m;
};

std::unique_ptr<FairRun> fair_binding(const py::handle& mesh, const py::object& F, const std::string& mapping,
                                      double alpha, double beta, const py::object& pin, double pin_angle_deg,
                                      bool on_surface, int iterations, const std::string& surface_tolerance,
                                      const std::optional<std::string>& units, int threads) {
  check_pin_angle(pin_angle_deg);
  const InputMesh input = input_of(mesh, F, units);
  const Tolerance bound = parse_surface_tolerance(surface_tolerance, input.units);
  const Topology topology = topology_of(input);
  FairSkewOptions options{.mapping = parse_skew_mapping(mapping), .alpha = alpha, .beta = beta};
  if (py::isinstance<py::str>(pin)) {
    if (pin.cast<std::string>() != "corners") throw py::value_error("pin must be None, 'corners' or vertex indices");
    options.pin_corners = true;
  } else if (!pin.is_none()) {
    const py::array_t<long long, py::array::c_style | py::array::forcecast> indices =
        py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(pin);
    if (!indices || indices.ndim() != 1) throw py::value_error("pin must be None, 'corners' or a 1-d sequence of vertex indices");
    for (py::ssize_t i = 0; i < indices.size(); ++i) {
      const long long v = indices.data()[i];
      if (v < 0 || v >= input.mesh.V.rows())
        throw py::value_error("pin[" + std::to_string(i) + "] = " + std::to_string(v) + " is out of range: V has " +
                              std::to_string(input.mesh.V.rows()) + " vertices");
      options.pinned_vertices.push_back(static_cast<int>(v));
    }
  }
  options.corner_angle_deg = pin_angle_deg;
  options.on_surface = on_surface;
  options.max_iterations = iterations;
  // As `tessella fair`: a relative bound is of the bounding box of all vertices.
  options.surface_tolerance = bound.absolute(bounding_box_diagonal(input.mesh));
  auto run = std::make_unique<FairRun>();
  run->units = input.units;
  py::gil_scoped_release release;
  ThreadLimit limit(threads);
  run->result = fair_skew(input.mesh, topology, options);
  return run;
}

py::array types_array(const std::vector<CanonicalTriangle>& types) {
  py::array_t<double> a({static_cast<py::ssize_t>(types.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (size_t k = 0; k < types.size(); ++k) {
    w(k, 0) = types[k].x1;
    w(k, 1) = types[k].x2;
    w(k, 2) = types[k].y2;
  }
  return a;
}

py::list history_dicts(const std::vector<IterationRecord>& history) {
  py::list list;
  for (const IterationRecord& r : history) {
    py::dict d;
    d["iteration"] = r.iteration;
    d["types"] = r.types;
    d["max_joint_dev"] = r.max_joint_dev;
    d["mean_joint_dev"] = r.mean_joint_dev;
    d["energy"] = r.energy;
    d["seconds"] = r.seconds;
    list.append(d);
  }
  return list;
}

py::object tolist(const py::array& a) { return a.attr("tolist")(); }

// The panelization's arrays, as properties of any class whose holder reaches a RunFolder.
template <class Class, class Get>
void panel_properties(Class& c, Get folder) {
  c.def_property_readonly(
       "V", [folder](py::object self) { return matrix_view(folder(self).panelization.surface.V, self); },
       "(n, 3) float64 optimized vertex positions, model units (same vertex order as the input)")
      .def_property_readonly(
          "F", [folder](py::object self) { return matrix_view(folder(self).panelization.surface.F, self); },
          "(m, 3) int32 faces, as the input's")
      .def_property_readonly(
          "type_of_face", [folder](py::object self) { return vector_view(folder(self).panelization.type_of_face, self); },
          "(m,) int32: the panel type of each face, an index into types")
      .def_property_readonly(
          "types", [folder](py::object self) { return types_array(folder(self).panelization.types); },
          "(k, 3) float64: each type's canonical triangle (x1, x2, y2), corners (0,0), (x1,0), (x2,y2), model units")
      .def_property_readonly(
          "panel_corners",
          [folder](py::object self) { return corners_view(folder(self).panelization.panel_corners, self); },
          "(m, 3, 3) float64 [face, corner, xyz]: each placed panel's corners, model units; corner k stands for "
          "vertex F[face, k]")
      .def_property_readonly(
          "is_back",
          [folder](py::object self) {
            const std::vector<char>& b = folder(self).panelization.is_back;
            return view<bool>(reinterpret_cast<const bool*>(b.data()), {static_cast<py::ssize_t>(b.size())}, {1}, self);
          },
          "(m,) bool: the panel is its type turned over (front face inward)");
}

py::dict run_info_dict(const RunRecord& info) {
  py::dict d;
  d["input_path"] = info.input_path;
  d["input_sha256"] = info.input_sha256;
  d["input_faces"] = info.input_faces;
  d["diagonal"] = info.input_diagonal;
  d["units"] = unit_name(info.units);
  d["tolerance_absolute"] = info.tolerance.absolute(info.input_diagonal);
  d["surface_tolerance_absolute"] =
      info.surface_tolerance.value > 0 ? info.surface_tolerance.absolute(info.input_diagonal) : 0.0;
  d["met_tolerance"] = info.met_tolerance;
  d["met_joint_tolerance"] = info.met_joint_tolerance;
  d["met_surface_tolerance"] = info.met_surface_tolerance;
  d["iterations"] = info.iterations;
  d["seconds"] = info.seconds_total;
  d["result_iteration"] = info.result_iteration;
  d["max_joint_dev"] = info.max_joint_dev;
  d["mean_joint_dev"] = info.mean_joint_dev;
  d["surface_dev_max"] = info.surface_dev_max;
  d["surface_dev_mean"] = info.surface_dev_mean;
  d["boundary_dev_max"] = info.boundary_dev_max;
  d["welded_vertices"] = info.welded_vertices;
  d["unreferenced_vertices"] = info.unreferenced_vertices;
  d["open_seam_edges"] = info.open_seam_edges;
  d["open_seam_gap"] = info.open_seam_gap;
  d["input_warnings"] = info.input_warnings;
  d["options"] = py::module_::import("json").attr("loads")(info.options_json);
  d["history"] = history_dicts(info.history);
  return d;
}

}  // namespace

py::dict panelization_dict(const Panelization& p);

static void bind_stats_and_run(py::module_& m) {
  py::class_<IterationStats>(m, "IterationStats", "One iteration of the rationalize loop, as on_iteration receives it.")
      .def_readonly("iteration", &IterationStats::iteration, "1-based")
      .def_readonly("types", &IterationStats::types, "panel types at this iteration")
      .def_readonly("max_joint_dev", &IterationStats::max_joint_dev, "largest joint deviation, model units")
      .def_readonly("mean_joint_dev", &IterationStats::mean_joint_dev, "mean joint deviation, model units")
      .def_readonly("energy", &IterationStats::energy, "the loop's energy, unit-diagonal frame")
      .def_readonly("seconds", &IterationStats::seconds, "this iteration's wall time, s")
      .def_readonly("solver_iterations", &IterationStats::solver_iterations, "CG steps of the global solve")
      .def_readonly("merging", &IterationStats::merging, "an attempt with one class fewer")
      .def_readonly("surface_dev_max", &IterationStats::surface_dev_max,
                    "largest vertex distance to the input, model units")
      .def_readonly("accelerated", &IterationStats::accelerated, "the iterate came from Anderson acceleration")
      .def_readonly("polishing", &IterationStats::polishing,
                    "a stalled merge attempt: this iteration's step had Lawson's minimax weights")
      .def("to_dict", &stats_dict)
      .def("__repr__", [](const IterationStats& s) {
        return "<IterationStats " + std::to_string(s.iteration) + ": " + std::to_string(s.types) +
               " types, max joint dev " + py::repr(py::float_(s.max_joint_dev)).cast<std::string>() + ">";
      });

  py::class_<RunFolder, std::shared_ptr<RunFolder>> run(
      m, "Run",
      "A run folder in memory (docs/design.md §4): the panelization and rationalization.json's facts. "
      "fabricate() and write_run_folder() take it; read_run_folder() returns one.");
  panel_properties(run, [](py::object self) -> RunFolder& { return self.cast<RunFolder&>(); });
  run.def_property_readonly("info", [](const RunFolder& r) { return run_info_dict(r.info); },
                            "rationalization.json's facts as a dict (lengths in model units)")
      .def_property_readonly("units", [](const RunFolder& r) { return unit_name(r.info.units); })
      .def_property_readonly("met_tolerance", [](const RunFolder& r) { return r.info.met_tolerance; })
      .def_property_readonly("max_joint_dev", [](const RunFolder& r) { return r.info.max_joint_dev; },
                             "model units")
      .def_property_readonly(
          "vertex_surface_dev", [](py::object self) { return vector_view(self.cast<RunFolder&>().info.vertex_surface_dev, self); },
          "(n,) float64: each vertex's distance to the input surface, model units (empty: unknown)")
      .def("to_dict", [](const RunFolder& r) {
        py::dict d = run_info_dict(r.info);
        d["panelization"] = panelization_dict(r.panelization);
        return d;
      }, "Plain Python values (lists, not arrays): json.dump()-able.")
      .def("__repr__", [](const RunFolder& r) {
        return "<tessella.Run " + std::to_string(r.panelization.type_of_face.size()) + " panels, " +
               std::to_string(r.panelization.types.size()) + " types, " +
               (r.info.met_tolerance ? "tolerance met" : "tolerance NOT met") + ">";
      });

}

// RationalizeResult.to_dict(): the run's record and the loop's figures as plain Python values.
static py::dict rationalize_result_dict(py::object self) {
  const RationalizeRun& r = self.cast<const RationalizeRun&>();
  py::dict d = run_info_dict(r.run->info);
  d["types"] = r.result.class_types + r.result.custom_panels;
  d["class_types"] = r.result.class_types;
  d["custom_panels"] = r.result.custom_panels;
  d["corner_dev"] = py::dict(py::arg("max") = r.result.corner_dev.max, py::arg("mean") = r.result.corner_dev.mean,
                             py::arg("rms") = r.result.corner_dev.rms);
  d = attributes_dict(self, {"stopped", "design_classes", "start_classes", "max_types", "max_iterations",
                             "folded_faces", "warnings"}, d);
  py::list history;
  for (const IterationStats& s : r.result.history) history.append(stats_dict(s));
  d["history"] = history;
  d["panelization"] = panelization_dict(r.run->panelization);
  d["joint_dev"] = tolist(vector_view(r.joints.of_edge, self));
  d["vertex_surface_dev"] = tolist(vector_view(r.result.vertex_surface_dev, self));
  return d;
}

// The run's figures as read-only properties of RationalizeResult, one line each.
static void bind_result_figures(py::class_<RationalizeRun>& result) {
  const auto field = [&result](const char* name, auto get, const char* doc) {
    result.def_property_readonly(name, [get](const RationalizeRun& r) { return get(r.result); }, doc);
  };
  field("met_tolerance", [](const RationalizeResult& r) { return r.met_tolerance; },
        "every joint within ε and, with a surface tolerance, the surface within it");
  field("met_joint_tolerance", [](const RationalizeResult& r) { return r.met_joint_tolerance; }, "every joint within ε");
  field("met_surface_tolerance", [](const RationalizeResult& r) { return r.met_surface_tolerance; },
        "the surface within its tolerance (True when there is none)");
  field("tolerance_absolute", [](const RationalizeResult& r) { return r.tolerance_absolute; }, "ε, model units");
  field("surface_tolerance_absolute", [](const RationalizeResult& r) { return r.surface_tolerance_absolute; },
        "model units; 0: none");
  field("diagonal", [](const RationalizeResult& r) { return r.diagonal; }, "input bounding-box diagonal, model units");
  field("max_joint_dev", [](const RationalizeResult& r) { return r.max_joint_dev; }, "model units");
  field("mean_joint_dev", [](const RationalizeResult& r) { return r.mean_joint_dev; }, "model units, interior edges");
  field("corner_dev_max", [](const RationalizeResult& r) { return r.corner_dev.max; },
        "placed corner to its vertex, model units");
  field("corner_dev_mean", [](const RationalizeResult& r) { return r.corner_dev.mean; }, "model units");
  field("corner_dev_rms", [](const RationalizeResult& r) { return r.corner_dev.rms; }, "model units");
  field("surface_dev_max", [](const RationalizeResult& r) { return r.surface_dev_max; },
        "vertices and panel corners to the input surface, model units");
  field("surface_dev_mean", [](const RationalizeResult& r) { return r.surface_dev_mean; }, "model units");
  field("boundary_dev_max", [](const RationalizeResult& r) { return r.boundary_dev_max; },
        "boundary vertices to the input boundary curve, model units");
  field("folded_faces", [](const RationalizeResult& r) { return r.folded_faces; },
        "with a surface tolerance: faces turned over against their input orientation by more than ε (any makes "
        "met_surface_tolerance False)");
  field("class_types", [](const RationalizeResult& r) { return r.class_types; }, "types that are congruence classes");
  field("custom_panels", [](const RationalizeResult& r) { return r.custom_panels; }, "panels that stay unique");
  field("iterations", [](const RationalizeResult& r) { return r.iterations; }, "iterations run");
  field("result_iteration", [](const RationalizeResult& r) { return r.result_iteration; },
        "the history entry whose panels these are");
  field("seconds", [](const RationalizeResult& r) { return r.seconds_total; }, "wall time, s");
  field("design_classes", [](const RationalizeResult& r) { return r.design_classes; },
        "the class count at which the unmoved input already met ε, when the result merged from those classes (0: "
        "grown from one class)");
  field("start_classes", [](const RationalizeResult& r) { return r.start_classes; },
        "the k-means start (classes of the unmoved input) the result grew from, when a start below the design's own "
        "count won (0: none)");
  field("max_types", [](const RationalizeResult& r) { return r.max_types; },
        "the class cap the run had: when ε is not met and class_types reached it, more types would give room");
  field("max_iterations", [](const RationalizeResult& r) { return r.max_iterations; },
        "the iteration cap the run had: when ε is not met and iterations reached it, the cap ended the run");
  field("stopped", [](const RationalizeResult& r) { return r.stopped; },
        "the run was interrupted (KeyboardInterrupt from on_iteration or Ctrl-C): the best iterate so far");
  field("warnings", [](const RationalizeResult& r) { return r.warnings; }, "soft problems, one line each");
  field("history", [](const RationalizeResult& r) { return r.history; }, "list of IterationStats, one per iteration");
}

static void bind_rationalize(py::module_& m) {
  py::class_<RationalizeRun> result(
      m, "RationalizeResult",
      "The best iterate of a rationalize run and its figures; lengths in model units. met_tolerance False "
      "is a result, not an error: the CLI would exit 1.");
  panel_properties(result, [](py::object self) -> RunFolder& { return *self.cast<RationalizeRun&>().run; });
  bind_result_figures(result);
  result
      .def_property_readonly("joint_dev", [](py::object self) { return vector_view(self.cast<RationalizeRun&>().joints.of_edge, self); },
                             "(e,) float64: each edge's joint deviation, model units (0 on the boundary)")
      .def_property_readonly("edges", [](py::object self) { return matrix_view(self.cast<RationalizeRun&>().edges, self); },
                             "(e, 2) int32: the edges' vertices, u < v")
      .def_property_readonly("vertex_surface_dev",
                             [](py::object self) { return vector_view(self.cast<RationalizeRun&>().result.vertex_surface_dev, self); },
                             "(n,) float64: each vertex's distance to the input surface, model units")
      .def_property_readonly("open_seam_edges", [](const RationalizeRun& r) { return r.run->info.open_seam_edges; },
                             "the input's boundary edges on open seams: joints across them are in no audit")
      .def_property_readonly("open_seam_gap", [](const RationalizeRun& r) { return r.run->info.open_seam_gap; },
                             "the widest open-seam gap of the input, model units")
      .def_property_readonly("run", [](const RationalizeRun& r) { return r.run; },
                             "the Run (run folder in memory) for fabricate() and write_run_folder()")
      .def("to_dict", &rationalize_result_dict, "Plain Python values (lists, not arrays): json.dump()-able.")
      .def("__repr__", [](const RationalizeRun& r) {
        return "<tessella.RationalizeResult " + std::to_string(r.result.class_types) + " types + " +
               std::to_string(r.result.custom_panels) + " custom, max joint dev " +
               py::repr(py::float_(r.result.max_joint_dev)).cast<std::string>() + ", " +
               (r.result.met_tolerance ? "tolerance met" : "tolerance NOT met") + (r.result.stopped ? ", stopped" : "") + ">";
      });

  // The defaults are the CLI's: one RationalizeSettings (package/rationalize_settings.h); the stubs
  // are checked against this signature (python/tests/test_stubs.py).
  const RationalizeSettings d;
  m.def("rationalize", &rationalize_binding, py::arg("mesh"), py::arg("F") = py::none(), py::kw_only(),
        py::arg("tolerance") = d.tolerance, py::arg("surface_tolerance") = d.surface_tolerance, py::arg("types") = d.types,
        py::arg("max_types") = py::none(), py::arg("mode") = d.mode, py::arg("min_types") = d.min_types,
        py::arg("merge_types") = !d.no_merge, py::arg("design_classes") = !d.no_design_classes,
        py::arg("merge_budget") = d.merge_budget, py::arg("allow_mirror") = !d.no_mirror,
        py::arg("custom_share") = d.custom_share, py::arg("fairness") = d.fairness, py::arg("alpha") = d.alpha,
        py::arg("beta") = d.beta, py::arg("max_iterations") = d.max_iterations,
        py::arg("stall_iterations") = d.stall_iterations, py::arg("weights") = d.weights,
        py::arg("crease_angle") = d.crease_angle, py::arg("accelerate") = d.accel, py::arg("fair") = d.fair,
        py::arg("remesh") = py::none(), py::arg("remesh_direction_deg") = py::none(),
        py::arg("compare_layouts") = d.compare_layouts, py::arg("units") = py::none(), py::arg("threads") = 0,
        py::arg("on_iteration") = py::none(),
        "Few congruent panel types within ε on every joint (`tessella rationalize`, same defaults). mesh: a Mesh, "
        "or V (n, 3) with F (m, 3). tolerance: ε on every joint, \"3mm\" (absolute, converted to the model units) "
        "or \"0.05%\" (of the bounding-box diagonal). surface_tolerance: every vertex and panel corner within this "
        "of the input (\"50mm\", \"0.1%\"), or None. crease_angle: degrees; with a surface tolerance, interior "
        "edges where the surface folds by more are creases, held like the boundary (180: none). design_classes: "
        "when the input's own triangles repeat (symmetry, repeated bays), start from the classes the unmoved input "
        "needs and merge from there (False: always grow from one class). max_types None: a quarter of the panels, at least 64. "
        "remesh: rationalize a new layout of the surface built for repetition, at this edge (\"1.5m\", \"2%\", \"mean\"; "
        "`tessella rationalize --remesh`), its surface deviation measured against the design, and with compare_layouts "
        "the architect's layout rationalized too for the side by side (result.run's layout record). "
        "units: the model units (None: the Mesh's, or m). on_iteration(stats) is called once per iteration with "
        "the GIL held; raising KeyboardInterrupt in it (or pressing Ctrl-C) stops the run with the best iterate "
        "(result.stopped), any other exception stops it and propagates. The GIL is released while computing. "
        "Raises ValueError for bad input or options.");

}

static void bind_cluster(py::module_& m) {
  py::class_<ClusterRun> cluster(m, "ClusterResult",
                                 "Congruence classes of the faces, surface unchanged (`tessella cluster`); model units.");
  panel_properties(cluster, [](py::object self) -> RunFolder& { return *self.cast<ClusterRun&>().run; });
  cluster.def_readonly("summed_distance", &ClusterRun::summed_distance, "Σ_f D(face, canonical), model units²")
      .def_property_readonly("max_joint_dev", [](const ClusterRun& c) { return c.joints.max; }, "model units")
      .def_property_readonly("mean_joint_dev", [](const ClusterRun& c) { return c.joints.mean; }, "model units")
      .def_property_readonly("corner_dev_max", [](const ClusterRun& c) { return c.corners.max; }, "model units")
      .def_property_readonly("corner_dev_mean", [](const ClusterRun& c) { return c.corners.mean; }, "model units")
      .def_property_readonly("corner_dev_rms", [](const ClusterRun& c) { return c.corners.rms; }, "model units")
      .def_property_readonly("met_tolerance", [](const ClusterRun& c) { return c.run->info.met_tolerance; },
                             "every joint within the stated ε")
      .def_property_readonly("joint_dev", [](py::object self) { return vector_view(self.cast<ClusterRun&>().joints.of_edge, self); },
                             "(e,) float64 per edge, model units")
      .def_property_readonly("edges", [](py::object self) { return matrix_view(self.cast<ClusterRun&>().edges, self); },
                             "(e, 2) int32")
      .def_readonly("seconds", &ClusterRun::seconds)
      .def_property_readonly("run", [](const ClusterRun& c) { return c.run; }, "the Run for fabricate()")
      .def("to_dict", [](const ClusterRun& c) {
        py::dict d = run_info_dict(c.run->info);
        d["summed_distance"] = c.summed_distance;
        d["corner_dev"] = py::dict(py::arg("max") = c.corners.max, py::arg("mean") = c.corners.mean,
                                   py::arg("rms") = c.corners.rms);
        d["panelization"] = panelization_dict(c.run->panelization);
        return d;
      })
      .def("__repr__", [](const ClusterRun& c) {
        return "<tessella.ClusterResult " + std::to_string(c.run->panelization.types.size()) +
               " types, max joint dev " + py::repr(py::float_(c.joints.max)).cast<std::string>() + ">";
      });
  m.def("cluster", &cluster_binding, py::arg("mesh"), py::arg("F") = py::none(), py::kw_only(), py::arg("types") = 8,
        py::arg("allow_mirror") = true, py::arg("tolerance") = "0.05%", py::arg("units") = py::none(),
        py::arg("threads") = 0,
        "Clusters the faces into `types` congruence classes without moving them (`tessella cluster`). tolerance "
        "is only recorded for the audit (\"0.05%\" or \"3mm\"). Raises ValueError when types is not in [1, #F].");

}

// V and F as read-only views of the surface a result holds (no copy), and mesh, a Mesh copy in
// the result's units: what every result that makes a new surface offers.
template <class Holder, class SurfaceOf>
void surface_properties(py::class_<Holder>& cls, SurfaceOf surface_of, const std::string& vertices,
                        const char* mesh_name, const char* mesh_doc) {
  cls.def_property_readonly("V", [surface_of](py::object self) { return matrix_view(surface_of(self.cast<Holder&>()).V, self); },
                            ("(n, 3) float64 " + vertices).c_str())
      .def_property_readonly("F", [surface_of](py::object self) { return matrix_view(surface_of(self.cast<Holder&>()).F, self); })
      .def_property_readonly("mesh", [surface_of, mesh_name](const Holder& h) { return mesh_copy(surface_of(h), h.units, mesh_name); },
                             mesh_doc);
}

static void bind_fair(py::module_& m) {
  py::class_<FairRun> fair(m, "FairResult", "Skew fairing's result (`tessella fair`); lengths in model units.");
  surface_properties(fair, [](const FairRun& r) -> const Mesh& { return r.result.surface; }, "faired vertices",
                     "faired mesh", "the faired surface as a Mesh (a copy), to pass on to rationalize");
  fair.def_property_readonly("surface_tolerance", [](const FairRun& r) { return r.result.surface_tolerance; },
                             "the bound every vertex was held within, model units (0: none)")
      .def_property_readonly("met_surface_tolerance", [](const FairRun& r) { return r.result.met_surface_tolerance; },
                             "every vertex within surface_tolerance (True when there is none)")
      .def_property_readonly("energy_before", [](const FairRun& r) { return r.result.energy_before; }, "skew energy of the input")
      .def_property_readonly("energy_after", [](const FairRun& r) { return r.result.energy_after; })
      .def_property_readonly("ratio", [](const FairRun& r) { return r.result.ratio; }, "energy_after / energy_before")
      .def_property_readonly("max_surface_deviation", [](const FairRun& r) { return r.result.max_surface_deviation; },
                             "largest vertex distance to the input, model units")
      .def_property_readonly("mean_surface_deviation", [](const FairRun& r) { return r.result.mean_surface_deviation; },
                             "model units")
      .def_property_readonly("diagonal", [](const FairRun& r) { return r.result.diagonal; }, "model units")
      .def_property_readonly("iterations", [](const FairRun& r) { return r.result.iterations; })
      .def_property_readonly("solves", [](const FairRun& r) { return r.result.solves; })
      .def_property_readonly("seconds", [](const FairRun& r) { return r.result.seconds; })
      .def_property_readonly("face_error_before", [](py::object self) { return matrix_view(self.cast<FairRun&>().result.face_error_before, self); },
                             "(m,) float64 per-face skew error of the input")
      .def_property_readonly("face_error_after", [](py::object self) { return matrix_view(self.cast<FairRun&>().result.face_error_after, self); })
      .def_property_readonly("pinned_vertices", [](py::object self) { return vector_view(self.cast<FairRun&>().result.pinned_vertices, self); })
      .def_property_readonly("warnings", [](const FairRun& r) { return r.result.warnings; })
      .def_property_readonly("units", [](const FairRun& r) { return unit_name(r.units); })
      .def("to_dict", [](py::object self) {
        return attributes_dict(self, {"energy_before", "energy_after", "ratio", "max_surface_deviation",
                                      "mean_surface_deviation", "diagonal", "units", "iterations", "solves", "seconds",
                                      "pinned_vertices", "surface_tolerance", "met_surface_tolerance", "warnings"});
      }, "Plain Python values (lists, not arrays): json.dump()-able.")
      .def("__repr__", [](const FairRun& r) {
        return "<tessella.FairResult skew energy " + py::repr(py::float_(r.result.energy_before)).cast<std::string>() +
               " -> " + py::repr(py::float_(r.result.energy_after)).cast<std::string>() + ">";
      });
  m.def("fair", &fair_binding, py::arg("mesh"), py::arg("F") = py::none(), py::kw_only(), py::arg("mapping") = "min",
        py::arg("alpha") = 50.0, py::arg("beta") = 50.0, py::arg("pin") = py::none(), py::arg("pin_angle_deg") = 30.0,
        py::arg("on_surface") = false, py::arg("iterations") = 50, py::arg("surface_tolerance") = "2%",
        py::arg("units") = py::none(),
        py::arg("threads") = 0,
        "Skew fairing, seed eq. 4.10 (`tessella fair`): makes neighbouring triangles alike. alpha, beta: surface "
        "and boundary proximity weights (offsets in mean edge lengths). pin: None, 'corners' (boundary vertices "
        "turning by more than pin_angle_deg) or vertex indices. on_surface: keep vertices on the input. "
        "iterations: Levenberg–Marquardt iterations in total. surface_tolerance: every vertex ends within this of "
        "the input surface, \"2%\" (of the bounding-box diagonal) or \"50mm\", or \"none\"; not met is a result "
        "(met_surface_tolerance False; the CLI exits 1), not an error.");
}

struct RemeshRun {
  RemeshResult result;
  LayoutQuality input_quality;
  double edge_length = 0.0;
  LengthUnit units = LengthUnit::m;
  std::string note;
};

std::unique_ptr<RemeshRun> remesh_binding(const py::handle& mesh, const py::object& F, const std::string& edge,
                                          const std::optional<double>& direction_deg, int directions, int offsets,
                                          const std::string& tolerance, double crease_angle,
                                          const std::optional<std::string>& units, int threads) {
  const InputMesh input = input_of(mesh, F, units);
  const Topology topology = topology_of(input);
  const Tolerance epsilon = parse_tolerance_option("--tolerance", tolerance, input.units);
  const RemeshSettings settings{.edge = edge, .direction_deg = direction_deg, .directions = directions, .offsets = offsets,
                                .crease_angle = crease_angle};
  auto run = std::make_unique<RemeshRun>();
  const RemeshOptions options = remesh_options(settings, input.mesh, topology, input.units,
                                               epsilon.absolute(bounding_box_diagonal(input.mesh)), 5'000'000);
  {
    py::gil_scoped_release release;
    ThreadLimit limit(threads);
    run->result = remesh_surface(input.mesh, topology, options);
  }
  run->input_quality = layout_quality(input.mesh, topology, input.mesh, topology);
  run->edge_length = options.edge_length;
  run->units = input.units;
  run->note = remeshed_layout_note(options.edge_length, input.units, input_label(input));
  return run;
}

py::dict quality_dict(const LayoutQuality& q) {
  py::dict d;
  d["faces"] = q.faces, d["vertices"] = q.vertices, d["strip_faces"] = q.strip_faces;
  d["min_angle_inside_deg"] = q.min_angle_inside_deg, d["min_angle_strip_deg"] = q.min_angle_strip_deg;
  d["max_angle_deg"] = q.max_angle_deg;
  d["edge_min"] = q.edge_min, d["edge_mean"] = q.edge_mean, d["edge_max"] = q.edge_max;
  d["area_min"] = q.area_min, d["area_max"] = q.area_max;
  d["surface_dev_max"] = q.surface_dev_max, d["boundary_dev_max"] = q.boundary_dev_max;
  return d;
}

static void bind_remesh(py::module_& m) {
  py::class_<RemeshRun> remesh(m, "RemeshResult", "A new layout of the design surface (`tessella remesh`); lengths in model units.");
  surface_properties(remesh, [](const RemeshRun& r) -> const Mesh& { return r.result.mesh; },
                     "nodes, on the design surface", "remeshed layout",
                     "the layout as a Mesh (a copy), to pass on to rationalize");
  remesh.def_property_readonly("note", [](const RemeshRun& r) { return r.note; }, "\"layout: remeshed at 1.5 m from INPUT\"")
      .def_property_readonly("edge_length", [](const RemeshRun& r) { return r.edge_length; }, "the target edge, model units")
      .def_property_readonly("direction_deg", [](const RemeshRun& r) { return r.result.direction_deg; })
      .def_property_readonly("symmetry_order", [](const RemeshRun& r) { return r.result.symmetry_order; },
                             "the wedges the layout was turned round from (1: laid out whole)")
      .def_property_readonly("mirror_symmetric", [](const RemeshRun& r) { return r.result.mirror_symmetric; },
                             "each wedge was also halved at a mirror plane and reflected")
      .def_property_readonly("bays", [](const RemeshRun& r) { return r.result.bays; },
                             "the equal bays the layout was laid on one of and moved on over (0: none)")
      .def_property_readonly("flattening", [](const RemeshRun& r) { return r.result.flattening; })
      .def_property_readonly("offset", [](const RemeshRun& r) { return r.result.offset; })
      .def_property_readonly("estimated_classes", [](const RemeshRun& r) { return r.result.estimated_classes; },
                             "distinct shapes at the tolerance: the estimate the lattice was chosen by")
      .def_property_readonly("is_strip_face", [](py::object self) { return vector_view(self.cast<RemeshRun&>().result.is_strip_face, self); },
                             "(m,) int8: 1 for faces of the strip along the boundary and creases")
      .def_property_readonly("quality", [](const RemeshRun& r) { return quality_dict(r.result.quality); })
      .def_property_readonly("input_quality", [](const RemeshRun& r) { return quality_dict(r.input_quality); },
                             "the architect's layout, measured the same way")
      .def_property_readonly("seconds", [](const RemeshRun& r) { return r.result.seconds; })
      .def_property_readonly("warnings", [](const RemeshRun& r) { return r.result.warnings; })
      .def("__repr__", [](const RemeshRun& r) {
        return "<tessella.RemeshResult " + std::to_string(r.result.mesh.F.rows()) + " panels, " + r.note + ">";
      });
  m.def("remesh", &remesh_binding, py::arg("mesh"), py::arg("F") = py::none(), py::kw_only(), py::arg("edge") = "mean",
        py::arg("direction_deg") = py::none(), py::arg("directions") = 6, py::arg("offsets") = 3,
        py::arg("tolerance") = "3mm", py::arg("crease_angle") = 30.0, py::arg("units") = py::none(), py::arg("threads") = 0,
        "A new triangulation of the design surface built for repetition (`tessella remesh`): a regular lattice in "
        "its least-distorted flattening, nodes on the surface, boundary and creases kept. edge: \"1.5m\", \"2%\" "
        "or \"mean\" (the input's mean edge). direction_deg: the lattice direction (None: searched over "
        "`directions` × `offsets` lattices scored at `tolerance`). Raises ValueError for a surface that does not "
        "flatten or an edge the shape refuses.");
}

void bind_optimize(py::module_& m) {
  bind_stats_and_run(m);
  bind_rationalize(m);
  bind_cluster(m);
  bind_fair(m);
  bind_remesh(m);
}

}  // namespace tessella::python
