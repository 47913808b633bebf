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

// What a Label is made of, as a tuple: its hash and its pickled state.
py::tuple label_state(const io::Label& l) {
  py::list aux;
  for (const auto& a : l.aux) aux.append(py::make_tuple(a.name, a.score));
  return py::make_tuple(l.start, l.end, l.name, l.score, py::tuple(aux));
}

}  // namespace

std::vector<io::Window> windows_from(const py::object& windows) {
  if (windows.is_none()) return io::default_windows();
  std::vector<io::Window> out;
  for (const py::handle w : windows) {
    if (is_path(w)) {
      out.push_back(io::read_window(fspath(w)));
      continue;
    }
    if (py::isinstance<py::tuple>(w) && py::len(w) == 3) {
      // nnmnkwii's (l, u, coefficients): frames t-l .. t+u; centred here with zeros on the short side
      const py::tuple t = py::reinterpret_borrow<py::tuple>(w);
      const long l = t[0].cast<long>(), u = t[1].cast<long>();
      const Doubles c = py::cast<Doubles>(t[2]);
      check_shape(c, {-1}, "a window's coefficients");
      if (l < 0 || u < 0 || c.size() != l + u + 1)
        throw py::value_error("a window (l, u, coefficients) needs l, u >= 0 and l + u + 1 coefficients, got (" + std::to_string(l) + ", " +
                              std::to_string(u) + ") and " + std::to_string(c.size()));
      const long h = std::max(l, u);
      std::vector<double> coef(static_cast<std::size_t>(2 * h + 1), 0.0);
      for (long k = 0; k <= l + u; ++k) coef[static_cast<std::size_t>(h - l + k)] = c.data()[k];
      out.push_back(io::Window{std::move(coef)});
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

io::Labels labels_from(const py::handle& labels, const char* what) {
  if (py::isinstance<py::str>(labels) || py::isinstance<py::bytes>(labels))
    throw py::type_error(std::string(what) + ": expected a list of Label or of (start, end, name) tuples, got a string");
  io::Labels out;
  std::size_t i = 0;
  for (const py::handle h : py::iterable(py::reinterpret_borrow<py::object>(labels))) {
    if (py::isinstance<io::Label>(h)) {
      out.push_back(py::cast<io::Label>(h));
    } else if (py::isinstance<py::tuple>(h) || py::isinstance<py::list>(h)) {
      const py::sequence t = py::reinterpret_borrow<py::sequence>(h);
      if (t.size() < 3 || t.size() > 4)
        throw py::type_error(std::string(what) + ": item " + std::to_string(i) + " has " + std::to_string(t.size()) +
                             " values; expected (start, end, name) or (start, end, name, score)");
      try {
        io::Label l{t[0].cast<long long>(), t[1].cast<long long>(), t[2].cast<std::string>(), std::nullopt, {}};
        if (t.size() == 4 && !t[3].is_none()) l.score = t[3].cast<double>();
        out.push_back(std::move(l));
      } catch (const py::cast_error&) {
        throw py::type_error(std::string(what) + ": item " + std::to_string(i) +
                             " is not (start, end, name[, score]) with integer times (100 ns) and a str name");
      }
    } else {
      throw py::type_error(std::string(what) + ": item " + std::to_string(i) + " is a " +
                           py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>() +
                           "; expected a Label or a (start, end, name) tuple");
    }
    ++i;
  }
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
      .def("__repr__",
           [](const io::ParamFile& p) {
             return "HtkFile(" + std::to_string(p.frames()) + " frames x " + std::to_string(p.dim) + ", " + p.kind.to_string() + ", " +
                    std::to_string(p.sample_period) + " x 100 ns)";
           })
      .def(py::pickle([](const io::ParamFile& p) { return py::make_tuple(param_data(p), p.sample_period, p.kind.to_string()); },
                      [](const py::tuple& t) {
                        if (t.size() != 3) throw py::value_error("HtkFile: a pickled state is (data, sample_period, kind)");
                        const Floats data = t[0].cast<Floats>();
                        check_shape(data, {-1, -1}, "data");
                        io::ParamFile p;
                        p.dim = static_cast<int>(data.shape(1));
                        p.data = to_vector(data);
                        p.sample_period = t[1].cast<std::int32_t>();
                        p.kind = io::ParamKind::parse(t[2].cast<std::string>());
                        return p;
                      }));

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
           [](const io::Label& a, const py::object& other) {
             if (!py::isinstance<io::Label>(other)) return false;
             const io::Label& b = other.cast<const io::Label&>();
             if (a.start != b.start || a.end != b.end || a.name != b.name || a.score != b.score || a.aux.size() != b.aux.size())
               return false;
             for (std::size_t i = 0; i < a.aux.size(); ++i)
               if (a.aux[i].name != b.aux[i].name || a.aux[i].score != b.aux[i].score) return false;
             return true;
           })
      .def("__hash__", [](const io::Label& l) { return py::hash(label_state(l)); })
      .def(py::pickle(
          [](const io::Label& l) { return label_state(l); },
          [](const py::tuple& t) {
            if (t.size() != 5) throw py::value_error("Label: a pickled state is (start, end, name, score, aux)");
            io::Label l{t[0].cast<long long>(), t[1].cast<long long>(), t[2].cast<std::string>(), t[3].cast<std::optional<double>>(), {}};
            for (const py::handle a : t[4]) {
              const auto x = a.cast<std::pair<std::string, std::optional<double>>>();
              l.aux.push_back({x.first, x.second});
            }
            return l;
          }))
      .def("__repr__",
           [](const io::Label& l) { return "Label(" + std::to_string(l.start) + ", " + std::to_string(l.end) + ", '" + l.name + "')"; });

  m.def(
      "read_labels", [](const std::filesystem::path& p) { return io::read_htk_labels(p.string()); }, py::arg("path"),
      "Read an HTK label file: a list of Label (times in 100 ns).");
  m.def(
      "write_labels",
      [](const std::filesystem::path& p, const py::object& l) { io::write_htk_labels(p.string(), labels_from(l, "labels")); },
      py::arg("path"), py::arg("labels"), "Write a list of Label (or of (start, end, name) tuples) as an HTK label file.");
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
        for (const auto& [k, v] : entries) {
          const std::string pattern = py::cast<std::string>(k);
          mlf.entries.push_back({pattern, labels_from(v, ("entries['" + pattern + "']").c_str()), {}});
        }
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
