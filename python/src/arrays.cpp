#include <climits>
#include <cstdio>



#include "binding.h"

namespace tessella::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

py::array as_array(const py::handle& object, const char* name) {
  py::array a = py::array::ensure(object);
  if (!a) throw py::value_error(std::string(name) + " must be a NumPy array or a nested sequence of numbers");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (" + (name[0] == 'V' ? "n" : "m") +
                          ", 3); got shape " + shape_text(a));
  return a;
}

}  // namespace

std::string input_label(const InputMesh& input) { return input.path.empty() ? "mesh" : input.path; }

Eigen::MatrixX3d vertices_from_array(const py::handle& object) {
  const py::array a = as_array(object, "V");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error("V must hold real numbers (float64 coordinates); got dtype " +
                          py::str(a.dtype()).cast<std::string>());
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(d.data(), a.shape(0), 3);
}

Eigen::MatrixX3i faces_from_array(const py::handle& object, long long vertex_count) {
  const py::array a = as_array(object, "F");
  const char kind = a.dtype().kind();
  // A float array would be truncated silently; integers only.
  if (kind != 'i' && kind != 'u')
    throw py::value_error("F must hold integer vertex indices; got dtype " + py::str(a.dtype()).cast<std::string>());
  const auto d = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  const long long* index = d.data();
  Eigen::MatrixX3i F(a.shape(0), 3);
  for (py::ssize_t f = 0; f < a.shape(0); ++f)
    for (int k = 0; k < 3; ++k) {
      const long long v = index[3 * f + k];
      if (v < 0 || v >= vertex_count)
        throw py::value_error("F[" + std::to_string(f) + ", " + std::to_string(k) + "] = " + std::to_string(v) +
                              " is out of range: V has " + std::to_string(vertex_count) + " vertices");
      F(f, k) = static_cast<int>(v);
    }
  return F;
}

py::array corners_view(const Eigen::MatrixXd& corners, py::handle owner) {
  const auto s = static_cast<py::ssize_t>(sizeof(double));
  const py::ssize_t rows = corners.rows();
  return view<double>(corners.data(), {rows, 3, 3}, {s, 3 * s * rows, s * rows}, owner);
}

LengthUnit unit_from(const std::string& name) { return parse_length_unit(name); }


namespace {

// An attribute as plain Python (json.dump()-able): an array as a list.
py::object plain_attribute(py::handle self, const char* name) {
  py::object value = self.attr(name);
  return py::isinstance<py::array>(value) ? value.attr("tolist")() : value;
}

}  // namespace

py::dict attributes_dict(py::handle self, std::initializer_list<const char*> names, py::dict d) {
  for (const char* name : names) d[name] = plain_attribute(self, name);
  return d;
}

py::dict properties_dict(py::handle self, py::dict d) {
  const py::object property = py::module_::import("builtins").attr("property");
  for (const auto item : py::type::of(self).attr("__dict__").attr("items")()) {
    const py::tuple entry = py::reinterpret_borrow<py::tuple>(item);
    if (!py::isinstance(entry[1], property)) continue;
    const std::string name = entry[0].cast<std::string>();
    if (!d.contains(name)) d[name.c_str()] = plain_attribute(self, name.c_str());
  }
  return d;
}

py::dict stats_dict(const IterationStats& s) { return properties_dict(py::cast(s)); }

py::dict audit_dict(const AuditSummary& a) {
  py::dict d;
  d["pass"] = a.pass;  // the attribute is `passed`: `pass` is a Python keyword
  d = properties_dict(py::cast(a), d);
  d.attr("pop")("passed");
  py::list worst;
  for (const JointRef& j : a.worst) {
    py::dict w;
    w["joint"] = j.joint_id;
    w["panel_a"] = j.panel_a;
    w["panel_b"] = j.panel_b;
    w["dev"] = j.dev;
    worst.append(w);
  }
  d["worst"] = worst;
  return d;
}

}  // namespace tessella::python
