// tessella.Mesh, read_mesh, write_mesh, example and examples.
#include <filesystem>

#include "binding.h"
#include "core/errors.h"
#include "core/validate_mesh.h"
#include "examples/examples.h"
#include "formats/file_sha256.h"
#include "formats/read_mesh.h"
#include "formats/write_mesh.h"

namespace tessella::python {
namespace {

// The checks of the CLI's load_input (cli/common.cpp) for a file: glTF is metres by definition.
InputMesh read_input(const std::string& path, const std::string& units, bool triangulate, long long max_faces) {
  InputMesh input;
  input.path = path;
  input.units = unit_from(units);
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if ((extension == ".gltf" || extension == ".glb") && input.units != LengthUnit::m)
    throw InvalidInput(path + ": glTF is in metres by definition; --units " + units +
                       " does not apply (omit --units, or convert the file)");
  {
    py::gil_scoped_release release;
    input.mesh = read_mesh(path, {.triangulate = triangulate, .max_faces = max_faces});
    try {
      input.warnings = validate_mesh(input.mesh, {.max_faces = max_faces}).warnings;
    } catch (const InvalidInput& error) {
      throw InvalidInput(path + ": " + error.what());
    }
    input.sha256 = file_sha256(path);
  }
  return input;
}

InputMesh mesh_from_arrays(const py::handle& V, const py::handle& F, const std::string& units) {
  InputMesh input;
  input.units = unit_from(units);
  input.mesh.V = vertices_from_array(V);
  input.mesh.F = faces_from_array(F, input.mesh.V.rows());
  try {
    input.warnings = validate_mesh(input.mesh).warnings;
  } catch (const InvalidInput& error) {
    throw InvalidInput(std::string("mesh: ") + error.what());
  }
  return input;
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<InputMesh>(m, "Mesh",
                        "A triangle mesh: V (n, 3) float64 vertex positions in model units, F (m, 3) int32 "
                        "0-based vertex indices, counter-clockwise seen from outside. Validated on construction "
                        "(finite coordinates, indices in range, no degenerate or duplicate faces, manifold, "
                        "consistently oriented); V and F are writable views of the mesh's own storage.")
      .def(py::init(&mesh_from_arrays), py::arg("V"), py::arg("F"), py::arg("units") = "m",
           "Builds a mesh from arrays (copied once). units: the model units of V (m, mm, cm, in, ft), in which "
           "absolute tolerances such as \"3mm\" are converted. Raises ValueError for a bad shape, dtype, "
           "index or geometry.")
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
      .def_readonly("warnings", &InputMesh::warnings, "accepted-with-warning findings of validation")
      .def_property_readonly("diagonal", [](const InputMesh& self) { return bounding_box_diagonal(self.mesh); },
                             "bounding-box diagonal, model units")
      .def("__repr__", [](const InputMesh& self) {
        return "<tessella.Mesh " + std::to_string(self.mesh.V.rows()) + " vertices, " +
               std::to_string(self.mesh.F.rows()) + " faces, " + unit_name(self.units) +
               (self.path.empty() ? "" : ", from " + self.path) + ">";
      });

  m.def("read_mesh", &read_input, py::arg("path"), py::arg("units") = "m", py::arg("triangulate") = false,
        py::arg("max_faces") = 5'000'000LL,
        "Reads and validates OBJ, PLY, OFF, STL, glTF or GLB (by extension), as `tessella` commands do. units: "
        "the file's model units (glTF is always m). triangulate: fan-triangulate polygons instead of refusing "
        "them. Raises OSError for a missing or unreadable file and ValueError (the CLI's one-line message, "
        "starting with the path) for a malformed or invalid mesh.");
  m.def(
      "write_mesh",
      [](const std::string& path, const py::handle& mesh_or_V, const py::object& F) {
        Mesh mesh;
        if (py::isinstance<InputMesh>(mesh_or_V)) {
          mesh = mesh_or_V.cast<const InputMesh&>().mesh;
        } else {
          mesh.V = vertices_from_array(mesh_or_V);
          mesh.F = faces_from_array(F, mesh.V.rows());
        }
        py::gil_scoped_release release;
        write_mesh(path, mesh);
      },
      py::arg("path"), py::arg("mesh"), py::arg("F") = py::none(),
      "Writes a Mesh (or V, F arrays) as OBJ (exact doubles) or PLY, by the extension of path.");
  m.def(
      "example",
      [](const std::string& name) {
        InputMesh input;
        input.mesh = make_example(name);
        input.warnings = validate_mesh(input.mesh).warnings;
        return input;
      },
      py::arg("name"), "A built-in example shape (metres, Z up), as `tessella example NAME` writes it.");
  m.def(
      "examples",
      [] {
        py::dict shapes;
        for (const ExampleShape& shape : example_shapes()) shapes[py::str(shape.name)] = shape.description;
        return shapes;
      },
      "The built-in example shapes: name → one-line description.");
}

}  // namespace tessella::python
