// tessella.Mesh, read_mesh, write_mesh, example and examples.
#include <filesystem>

#include "binding.h"
#include "core/errors.h"
#include "examples/examples.h"
#include "core/weld_vertices.h"
#include "package/load_input.h"
#include "formats/write_mesh.h"

namespace tessella::python {
namespace {

// The CLI's load_input (package/load_input.h): the same reading, welding, validation and open-seam
// search, so that a run from Python records what `tessella rationalize` records.
InputMesh read_input(const std::string& path, const std::string& units, bool triangulate, const std::string& weld,
                     double seam_gap_mm, long long max_faces) {
  unit_from(units);
  py::gil_scoped_release release;
  return load_input(path, {.units = units,
                           .triangulate = triangulate,
                           .weld = weld,
                           .seam_gap_mm = seam_gap_mm,
                           .max_faces = max_faces});
}

// Arrays go through the same preparation as a file; welding is off by default, since arrays
// built in a script are meant as given and welding would renumber their vertices.
InputMesh mesh_from_arrays(const py::handle& V, const py::handle& F, const std::string& units,
                           const std::string& weld, double seam_gap_mm) {
  unit_from(units);
  Mesh mesh;
  mesh.V = vertices_from_array(V);
  mesh.F = faces_from_array(F, mesh.V.rows());
  InputMesh input = prepare_input(mesh, "mesh", {.units = units, .weld = weld, .seam_gap_mm = seam_gap_mm});
  input.path.clear();
  return input;
}

// A Mesh, or V and F arrays, written by the extension of path.
void write_mesh_or_arrays(const std::string& path, const py::handle& mesh_or_V, const py::object& F) {
  Mesh mesh;
  if (py::isinstance<InputMesh>(mesh_or_V)) {
    mesh = mesh_or_V.cast<const InputMesh&>().mesh;
  } else {
    mesh.V = vertices_from_array(mesh_or_V);
    mesh.F = faces_from_array(F, mesh.V.rows());
  }
  py::gil_scoped_release release;
  write_mesh(path, mesh);
}

InputMesh example_mesh(const std::string& name) {
  InputMesh input = prepare_input(make_example(name), name, {.weld = "off"});
  input.path.clear();
  return input;
}

py::dict example_descriptions() {
  py::dict shapes;
  for (const ExampleShape& shape : example_shapes()) shapes[py::str(shape.name)] = shape.description;
  return shapes;
}

void bind_mesh_class(py::module_& m) {
  py::class_<InputMesh>(m, "Mesh",
                        "A triangle mesh: V (n, 3) float64 vertex positions in model units, F (m, 3) int32 "
                        "0-based vertex indices, counter-clockwise seen from outside. Validated on construction "
                        "(finite coordinates, indices in range, no degenerate or duplicate faces, manifold, "
                        "consistently oriented); V and F are writable views of the mesh's own storage.")
      .def(py::init(&mesh_from_arrays), py::arg("V"), py::arg("F"), py::arg("units") = "m", py::kw_only(),
           py::arg("weld") = "off", py::arg("seam_gap_mm") = 36.0,
           "Builds a mesh from arrays (copied once). units: the model units of V (m, mm, cm, in, ft), in which "
           "absolute tolerances such as \"3mm\" are converted. weld: merge vertices closer than this (a length "
           "such as \"0.1mm\", or a share of the diagonal such as \"0.0001%\"), or \"off\" (the default for "
           "arrays: welding renumbers vertices). seam_gap_mm: boundary edges closer than this many millimetres to "
           "another boundary edge are an open seam (open_seam_edges, warned). Raises ValueError for a bad shape, "
           "dtype, index or geometry.")
      .def_property(
          "V", [](InputMesh& self) -> Eigen::MatrixX3d& { return self.mesh.V; },
          [](InputMesh& self, const py::handle& V) {
            Eigen::MatrixX3d vertices = vertices_from_array(V);
            if (vertices.rows() != self.mesh.V.rows())
              throw py::value_error("V must keep the mesh's " + std::to_string(self.mesh.V.rows()) + " vertices");
            self.mesh.V = std::move(vertices);
          },
          py::return_value_policy::reference_internal, "(n, 3) float64 vertex positions, model units (a view)")
      .def_property_readonly(
          "F", [](InputMesh& self) -> const Eigen::MatrixX3i& { return self.mesh.F; },
          py::return_value_policy::reference_internal, "(m, 3) int32 vertex indices (a read-only view)")
      .def_readonly("path", &InputMesh::path, "the file it was read from ('' for arrays)")
      .def_readonly("sha256", &InputMesh::sha256, "SHA-256 of that file ('' for arrays)")
      .def_property_readonly("units", [](const InputMesh& self) { return unit_name(self.units); },
                             "model units of V: m, mm, cm, in or ft")
      .def_readonly("warnings", &InputMesh::warnings,
                    "what reading found, one line each (\"warning: …\" or a note), as the CLI prints it after the path")
      .def_readonly("welded_vertices", &InputMesh::welded_vertices, "file vertices merged into another (weld)")
      .def_readonly("unreferenced_vertices", &InputMesh::unreferenced_vertices,
                    "file vertices no face uses (dropped)")
      .def_readonly("open_seam_edges", &InputMesh::open_seam_edges,
                    "boundary edges along another boundary edge within seam_gap_mm: an open seam, whose joints "
                    "no audit checks")
      .def_readonly("open_seam_gap", &InputMesh::open_seam_gap, "the widest open-seam gap, model units")
      .def_property_readonly(
          "vertex_of_file_vertex",
          [](py::object self) { return vector_view(self.cast<InputMesh&>().vertex_of_file_vertex, self); },
          "(n_file,) int32: the mesh vertex each file (or array) vertex became after welding (-1: dropped)")
      .def_property_readonly("diagonal", [](const InputMesh& self) { return used_bounding_box_diagonal(self.mesh); },
                             "bounding-box diagonal, model units")
      .def("__repr__", [](const InputMesh& self) {
        return "<tessella.Mesh " + std::to_string(self.mesh.V.rows()) + " vertices, " +
               std::to_string(self.mesh.F.rows()) + " faces, " + unit_name(self.units) +
               (self.path.empty() ? "" : ", from " + self.path) + ">";
      });
}

void bind_mesh_files(py::module_& m) {
  m.def("read_mesh", &read_input, py::arg("path"), py::arg("units") = "m", py::arg("triangulate") = false,
        py::kw_only(), py::arg("weld") = "0.0001%", py::arg("seam_gap_mm") = 36.0,
        py::arg("max_faces") = 5'000'000LL,
        "Reads, welds and validates OBJ, PLY, OFF, STL, glTF or GLB (by extension), as `tessella` commands do. "
        "units: the file's model units (glTF is always m). triangulate: accept polygons (ear clipping in each "
        "polygon's best-fit plane) instead of refusing them. weld: merge vertices closer than this, a length "
        "(\"0.1mm\") or a share of the bounding-box diagonal (default \"0.0001%\", 1e-6 of it), or \"off\"; "
        "vertices no face uses are dropped. seam_gap_mm: boundary edges closer than this many millimetres to "
        "another boundary edge are an open seam (open_seam_edges, warned; `tessella run` uses three joint "
        "widths). Raises OSError for a missing or unreadable file and ValueError (the CLI's one-line message, "
        "starting with the path) for a malformed or invalid mesh.");
  m.def("write_mesh", &write_mesh_or_arrays, py::arg("path"), py::arg("mesh"), py::arg("F") = py::none(),
        "Writes a Mesh (or V, F arrays) as OBJ (exact doubles) or PLY, by the extension of path.");
}

void bind_example_shapes(py::module_& m) {
  m.def("example", &example_mesh, py::arg("name"),
        "A built-in example shape (metres, Z up), as `tessella example NAME` writes it.");
  m.def("examples", &example_descriptions, "The built-in example shapes: name → one-line description.");
}

}  // namespace

void bind_mesh(py::module_& m) {
  bind_mesh_class(m);
  bind_mesh_files(m);
  bind_example_shapes(m);
}

}  // namespace tessella::python
