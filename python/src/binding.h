// Shared pieces of the Python binding (python/src): the holder types the module's classes wrap,
// and the conversions between NumPy arrays and the library's Eigen matrices.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "fabricate/package.h"
#include "package/fabrication_settings.h"
#include "package/load_input.h"
#include "package/run_folder.h"
#include "package/write_package.h"
#include "optimize/rationalize.h"
#include "optimize/thread_limit.h"

namespace py = pybind11;

namespace tessella::python {

/// An input mesh as Python holds it: the CLI's loaded input (package/load_input.h), with its
/// topology and what reading found (welded vertices, open seams, warnings); path empty for arrays.
using InputMesh = LoadedInput;

/// The name an input goes by in messages and in rationalization.json.
std::string input_label(const InputMesh& input);

/// A rationalize run: the result, and the run folder it makes (panels and RunRecord) shared with
/// the Run object that fabricate and write_run_folder take.
struct RationalizeRun {
  RationalizeResult result;  ///< result.panels moved into run->panelization
  std::shared_ptr<RunFolder> run;
  JointDeviations joints;    ///< per edge of `edges`
  Eigen::MatrixX2i edges;
};

/// A package as fabricate builds it (or read_package reads it), with the run it was made from and,
/// when its options are known (fabricate, or a folder with fabrication.json), the record and the
/// sheet layouts write_package needs.
struct PackageHolder {
  Package package;  ///< package.run: the run it was made from
  std::optional<FabricationRecord> record;
  PackageLayouts layouts;
};

/// V from any array-like of shape (n, 3) and a real or integer dtype; throws ValueError naming
/// the shape or dtype. Copies once into the library's column-major storage.
Eigen::MatrixX3d vertices_from_array(const py::handle& array);
/// F from an integer array-like of shape (m, 3) with indices in [0, vertex_count); ValueError else.
Eigen::MatrixX3i faces_from_array(const py::handle& array, long long vertex_count);

/// A read-only NumPy view of `data` (no copy) that keeps `owner` alive.
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}
/// Views of a column-major Eigen matrix (an Eigen vector: 1-d) and of a std::vector, owned by `owner`.
template <class Derived>
py::array matrix_view(const Eigen::PlainObjectBase<Derived>& m, py::handle owner) {
  using T = typename Derived::Scalar;
  const auto s = static_cast<py::ssize_t>(sizeof(T));
  if constexpr (Derived::ColsAtCompileTime == 1) {
    return view<T>(m.data(), {m.rows()}, {s}, owner);  // a vector: 1-d
  } else {
    const py::ssize_t row = Derived::IsRowMajor ? s * m.cols() : s, column = Derived::IsRowMajor ? s : s * m.rows();
    return view<T>(m.data(), {m.rows(), m.cols()}, {row, column}, owner);
  }
}
template <class T>
py::array vector_view(const std::vector<T>& v, py::handle owner) {
  return view<T>(v.data(), {static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))}, owner);
}
/// A #F × 9 corner matrix (corner k in columns 3k..3k+2) as an (m, 3, 3) view: [f, k, xyz].
py::array corners_view(const Eigen::MatrixXd& corners, py::handle owner);

/// Parses a length unit name ("m", "mm", …), ValueError otherwise.
LengthUnit unit_from(const std::string& name);


/// to_dict() from a bound object's own attributes, so that a dict and the attributes it mirrors are
/// one list, not two copies, arrays as lists. attributes_dict sets the named ones in `d`;
/// properties_dict adds every read-only property the class itself binds, in the order bound,
/// keeping the keys `d` already has (a dict key that differs from its attribute, as `pass`).
py::dict attributes_dict(py::handle self, std::initializer_list<const char*> names, py::dict d = {});
py::dict properties_dict(py::handle self, py::dict d = {});
py::dict stats_dict(const IterationStats& s);
py::dict audit_dict(const AuditSummary& a);

void bind_mesh(py::module_& m);
void bind_optimize(py::module_& m);
void bind_package(py::module_& m);
void bind_sweep(py::module_& m);

}  // namespace tessella::python
