// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module glossa._glossa: glossa's libraries with numpy arrays in and out. Errors
// glossa reports (a bad file, a place in it, what was expected) are glossa.Error, a
// RuntimeError with the message the programs print; arrays of the wrong shape are ValueError.
#include "bindings.h"

#include <sstream>

#include "glossa/util/error.h"
#include "glossa/util/version.h"

namespace glossa::python {

bool is_path(const py::handle& p) { return py::isinstance<py::str>(p) || py::hasattr(p, "__fspath__"); }

std::string fspath(const py::handle& p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

std::string path_or_empty(const py::object& p) { return p.is_none() ? "" : fspath(p); }

std::vector<std::string> paths_of(const py::object& p) {
  if (is_path(p)) return {fspath(p)};
  std::vector<std::string> out;
  for (const py::handle h : p) out.push_back(fspath(h));
  return out;
}

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::ostringstream s;
  s << "(";
  const char* names[] = {"T", "N", "K", "L"};
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s << ", ";
    if (shape[i] < 0)
      s << names[i % 4];
    else
      s << shape[i];
  }
  if (shape.size() == 1) s << ",";
  s << ")";
  return s.str();
}

void check_shape(const py::array& a, const std::vector<py::ssize_t>& shape, const char* what) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t i = 0; ok && i < shape.size(); ++i)
    if (shape[i] >= 0 && a.shape(static_cast<py::ssize_t>(i)) != shape[i]) ok = false;
  if (!ok) {
    std::vector<py::ssize_t> got(a.shape(), a.shape() + a.ndim());
    throw py::value_error(std::string(what) + ": expected an array of shape " + shape_text(shape) + ", got " + shape_text(got));
  }
}

py::array_t<double> points_to_array(const std::vector<std::array<double, 3>>& p) {
  py::array_t<double> out({static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(3)});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) d[3 * i + c] = p[i][c];
  return out;
}

std::vector<std::array<double, 3>> array_to_points(const Doubles& a, const char* what) {
  check_shape(a, {-1, 3}, what);
  std::vector<std::array<double, 3>> p(static_cast<std::size_t>(a.shape(0)));
  const double* d = a.data();
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return p;
}

}  // namespace glossa::python

PYBIND11_MODULE(_glossa, m) {
  namespace gp = glossa::python;
  m.doc() = "glossa: HTK/HTS-compatible speech-driven 3-D tongue animation (HMMs, MLPG, the volume-preserving tongue).";
  m.attr("__version__") = glossa::version();
  m.attr("revision") = glossa::revision();
  static gp::py::exception<glossa::Error> error(m, "Error", PyExc_RuntimeError);
  gp::py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const glossa::Error& e) {
      error(e.what());
    }
  });
  gp::bind_io(m);
  gp::bind_feat(m);
  gp::bind_hmm(m);
  gp::bind_gen(m);
  gp::bind_audio(m);
#ifdef GLOSSA_PYTHON_MESH
  gp::bind_mesh(m);
  m.attr("has_mesh") = true;
#else
  m.attr("has_mesh") = false;
#endif
}
