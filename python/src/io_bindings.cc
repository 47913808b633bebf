// SPDX-License-Identifier: GPL-3.0-or-later
// HTK parameter files, labels, MLFs, HTS windows.
#include "bindings.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/label.h"
#include "glossa/io/mlf.h"
#include "glossa/io/window.h"

namespace glossa::python {

namespace {

io::ByteOrder order_of(bool natural) { return natural ? io::native_order() : io::ByteOrder::big; }

}  // namespace

std::vector<io::Window> windows_from(const py::object& windows) {
  if (windows.is_none()) return io::default_windows();
  std::vector<io::Window> out;
  for (const py::handle w : windows) {
    if (is_path(w)) {
      out.push_back(io::read_window(fspath(w)));
      continue;
    }
    const Doubles c = py::cast<Doubles>(w);
    check_shape(c, {-1}, "a window");
    if (c.size() % 2 == 0) throw py::value_error("a window needs an odd number of coefficients, got " + std::to_string(c.size()));
    out.push_back(io::Window{to_vector(c)});
  }
  if (out.empty()) throw py::value_error("windows: give at least the static window, or None for eq. 1-2");
  return out;
}

py::array_t<float> param_data(const io::ParamFile& p) {
  return to_array(p.data, {static_cast<py::ssize_t>(p.frames()), static_cast<py::ssize_t>(p.dim)});
}

void bind_io(py::module_& m) {
  py::class_<io::ParamFile>(m, "HtkFile",
                            "An HTK parameter file: data (frames x dim, float32), sample_period (100 ns units), kind "
                            "(e.g. 'USER_D_A'; the storage qualifiers _C and _K are the writer's choice).")
      .def(py::init([](const Floats& data, std::int32_t sample_period, const std::string& kind) {
             check_shape(data, {-1, -1}, "data");
             io::ParamFile p;
             p.dim = static_cast<int>(data.shape(1));
             p.data = to_vector(data);
             p.sample_period = sample_period;
             p.kind = io::ParamKind::parse(kind);
             return p;
           }),
           py::arg("data"), py::arg("sample_period") = 50000, py::arg("kind") = "USER")
      .def_property_readonly("data", &param_data, "frames x dim, float32 (a copy)")
      .def_readwrite("sample_period", &io::ParamFile::sample_period, "frame period in 100 ns units (50000: 200 Hz)")
      .def_property(
          "kind", [](const io::ParamFile& p) { return p.kind.to_string(); },
          [](io::ParamFile& p, const std::string& k) { p.kind = io::ParamKind::parse(k); }, "parameter kind, e.g. 'USER_D_A', 'MFCC_E_D_A'")
      .def_property_readonly("frame_rate", &io::ParamFile::rate_hz, "frames per second")
      .def_property_readonly("frames", &io::ParamFile::frames)
      .def_readonly("dim", &io::ParamFile::dim)
      .def("__repr__", [](const io::ParamFile& p) {
        return "HtkFile(" + std::to_string(p.frames()) + " frames x " + std::to_string(p.dim) + ", " + p.kind.to_string() + ", " +
               std::to_string(p.sample_period) + " x 100 ns)";
      });

  m.def(
      "read_htk", [](const std::filesystem::path& path, bool natural) { return io::read_param_file(path.string(), {order_of(natural)}); },
      py::arg("path"), py::kw_only(), py::arg("natural") = false,
      "Read an HTK parameter file (big-endian unless natural=True, HTK's NATURALREADORDER); compressed (_C) and "
      "checksummed (_K) files are decoded. Returns an HtkFile.");
  m.def(
      "write_htk",
      [](const std::filesystem::path& path, const io::ParamFile& f, bool natural, bool crc) {
        io::write_param_file(path.string(), f, {order_of(natural), crc});
      },
      py::arg("path"), py::arg("file"), py::kw_only(), py::arg("natural") = false, py::arg("crc") = false,
      "Write an HtkFile (big-endian unless natural=True; crc=True appends HTK's _K checksum), whole or not at all.");

  py::class_<io::Label>(m, "Label", "One HTK label: start and end in 100 ns units (-1: untimed), name, score, auxiliary labels.")
      .def(py::init([](long long start, long long end, const std::string& name, std::optional<double> score,
                       const std::vector<std::pair<std::string, std::optional<double>>>& aux) {
             io::Label l{start, end, name, score, {}};
             for (const auto& [n, s] : aux) l.aux.push_back({n, s});
             return l;
           }),
           py::arg("start"), py::arg("end"), py::arg("name"), py::arg("score") = py::none(),
           py::arg("aux") = std::vector<std::pair<std::string, std::optional<double>>>{})
      .def_readwrite("start", &io::Label::start)
      .def_readwrite("end", &io::Label::end)
      .def_readwrite("name", &io::Label::name)
      .def_readwrite("score", &io::Label::score)
      .def_property(
          "aux",
          [](const io::Label& l) {
            std::vector<std::pair<std::string, std::optional<double>>> a;
            for (const auto& x : l.aux) a.emplace_back(x.name, x.score);
            return a;
          },
          [](io::Label& l, const std::vector<std::pair<std::string, std::optional<double>>>& a) {
            l.aux.clear();
            for (const auto& [n, s] : a) l.aux.push_back({n, s});
          },
          "auxiliary labels: (name, score or None)")
      .def("__eq__",
           [](const io::Label& a, const io::Label& b) {
             if (a.start != b.start || a.end != b.end || a.name != b.name || a.score != b.score || a.aux.size() != b.aux.size())
               return false;
             for (std::size_t i = 0; i < a.aux.size(); ++i)
               if (a.aux[i].name != b.aux[i].name || a.aux[i].score != b.aux[i].score) return false;
             return true;
           })
      .def("__repr__",
           [](const io::Label& l) { return "Label(" + std::to_string(l.start) + ", " + std::to_string(l.end) + ", '" + l.name + "')"; });

  m.def(
      "read_labels", [](const std::filesystem::path& p) { return io::read_htk_labels(p.string()); }, py::arg("path"),
      "Read an HTK label file: a list of Label (times in 100 ns).");
  m.def(
      "write_labels", [](const std::filesystem::path& p, const io::Labels& l) { io::write_htk_labels(p.string(), l); }, py::arg("path"),
      py::arg("labels"), "Write a list of Label as an HTK label file.");
  m.def(
      "read_mlf",
      [](const std::filesystem::path& p) {
        py::dict out;
        for (const auto& e : io::read_mlf(p.string()).entries) out[py::str(e.pattern)] = py::cast(e.labels);
        return out;
      },
      py::arg("path"), "Read an HTK master label file: {pattern: [Label, ...]} in file order.");
  m.def(
      "write_mlf",
      [](const std::filesystem::path& p, const py::dict& entries) {
        io::Mlf mlf;
        for (const auto& [k, v] : entries) mlf.entries.push_back({py::cast<std::string>(k), py::cast<io::Labels>(v)});
        io::write_mlf(p.string(), mlf);
      },
      py::arg("path"), py::arg("entries"), "Write {pattern: [Label, ...]} as an HTK master label file.");

  m.def(
      "read_window",
      [](const std::filesystem::path& p) {
        const auto c = io::read_window(p.string()).coef;
        return to_array(c, {static_cast<py::ssize_t>(c.size())});
      },
      py::arg("path"), "Read an HTS window file ('3 -0.5 0.0 0.5'): its coefficients.");
  m.def(
      "write_window",
      [](const std::filesystem::path& p, const Doubles& c) {
        check_shape(c, {-1}, "coefficients");
        io::write_window(p.string(), io::Window{to_vector(c)});
      },
      py::arg("path"), py::arg("coefficients"), "Write an HTS window file.");
  m.def(
      "default_windows",
      [] {
        std::vector<py::array_t<double>> out;
        for (const auto& w : io::default_windows()) out.push_back(to_array(w.coef, {static_cast<py::ssize_t>(w.coef.size())}));
        return out;
      },
      "The paper's windows (eq. 1-2): [1], [-0.5, 0, 0.5], [1, -2, 1].");
}

}  // namespace glossa::python
