// SPDX-License-Identifier: GPL-3.0-or-later
// What the binding files share: numpy conversions that check shapes (a wrong shape is a
// ValueError naming the argument and the shape expected), and one declaration per file.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <string>
#include <vector>

#include "glossa/io/htk_param.h"
#include "glossa/io/label.h"
#include "glossa/io/window.h"

namespace glossa::python {

namespace py = pybind11;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;

// Paths as Python gives them: str or os.PathLike (is_path), one or a list (paths_of); None
// is "" (path_or_empty).
bool is_path(const py::handle& p);
std::string fspath(const py::handle& p);
std::string path_or_empty(const py::object& p);
std::vector<std::string> paths_of(const py::object& p);

// "(T, 6)" for {-1, 6}: -1 is any size.
std::string shape_text(const std::vector<py::ssize_t>& shape);
// Throws py::value_error unless `a` has ndim == shape.size() and every fixed size matches.
void check_shape(const py::array& a, const std::vector<py::ssize_t>& shape, const char* what);

// Row-major copies in and out.
template <typename T>
std::vector<T> to_vector(const py::array_t<T, py::array::c_style | py::array::forcecast>& a) {
  return std::vector<T>(a.data(), a.data() + a.size());
}
template <typename T>
py::array_t<T> to_array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}
py::array_t<double> points_to_array(const std::vector<std::array<double, 3>>& p);
std::vector<std::array<double, 3>> array_to_points(const Doubles& a, const char* what);

// None: the paper's windows (eq. 1-2); else each a window file's path or its coefficients.
std::vector<io::Window> windows_from(const py::object& windows);
// A list of Label or of (start, end, name[, score]) tuples; a TypeError naming `what` and the
// item otherwise.
io::Labels labels_from(const py::handle& labels, const char* what);
// An HtkFile's data as a (frames, dim) float32 array.
py::array_t<float> param_data(const io::ParamFile& p);

void bind_io(py::module_& m);
void bind_feat(py::module_& m);
void bind_hmm(py::module_& m);
void bind_gen(py::module_& m);
void bind_audio(py::module_& m);
#ifdef GLOSSA_PYTHON_MESH
void bind_mesh(py::module_& m);
#endif

}  // namespace glossa::python
