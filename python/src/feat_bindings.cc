// SPDX-License-Identifier: GPL-3.0-or-later
// ema2feat's conversion (EMA tracks -> statics -> statics + deltas) and deltas alone.
#include "bindings.h"
#include "glossa/feat/delta.h"
#include "glossa/feat/ema_features.h"
#include "glossa/feat/normalise.h"
#include "glossa/io/track.h"

namespace glossa::python {

namespace {

struct EmaArgs {
  std::optional<std::string> corpus, channels, format;
  std::optional<double> scale;
  bool flip_x, flip_y, natural_in;
  int dim;
  double source_rate, rate, max_gap, lowpass;
  py::object windows;
};

feat::EmaFeatures converter(const EmaArgs& a, bool array_input) {
  feat::EmaFeatureOptions o;
  o.corpus = a.corpus.value_or("");
  o.channels = a.channels.value_or(array_input && !a.corpus ? "0,1,2,3,4,5" : "");
  o.format = a.format.value_or("");
  o.scale = a.scale;
  o.flip_x = a.flip_x;
  o.flip_y = a.flip_y;
  o.read.raw_channels = a.dim;
  o.read.source_rate = a.source_rate;
  o.read.htk_order = a.natural_in ? io::native_order() : io::ByteOrder::big;
  o.rate = a.rate;
  o.max_gap = a.max_gap;
  o.lowpass = a.lowpass;
  o.windows = windows_from(a.windows);
  return feat::EmaFeatures(std::move(o));
}

io::Track statics_of(const feat::EmaFeatures& conv, const py::object& source, double source_rate) {
  if (is_path(source)) return conv.statics(fspath(source));
  const Doubles a = py::cast<Doubles>(source);
  check_shape(a, {-1, -1}, "tracks");
  if (!(source_rate > 0)) throw py::value_error("tracks given as an array need source_rate (Hz)");
  io::Track t;
  t.rate = source_rate;
  for (py::ssize_t c = 0; c < a.shape(1); ++c) t.names.push_back("channel " + std::to_string(c));
  t.data = to_vector(a);
  return conv.statics(t, "tracks");
}

py::array_t<double> track_array(const io::Track& t) {
  return to_array(t.data, {static_cast<py::ssize_t>(t.frames()), static_cast<py::ssize_t>(t.channels())});
}

// Statistics given as a statistics file's path or as read_stats() returned them.
feat::ChannelStats stats_of(const py::object& stats) {
  if (is_path(stats)) return feat::read_stats(fspath(stats));
  return stats.cast<feat::ChannelStats>();
}

// x * stddev + mean (or its inverse) per channel, float32 kept float32.
py::array scaled(const py::array& x, const py::object& stats, bool back) {
  const feat::ChannelStats s = stats_of(stats);
  const auto C = static_cast<py::ssize_t>(s.mean.size());
  auto run = [&](auto a) -> py::array {
    check_shape(a, {-1, C}, back ? "trajectory" : "x");
    auto out = decltype(a)({a.shape(0), C});
    const auto* in = a.data();
    auto* o = out.mutable_data();
    for (py::ssize_t i = 0; i < a.size(); ++i) {
      const auto c = static_cast<std::size_t>(i % C);
      o[i] =
          static_cast<std::remove_reference_t<decltype(o[i])>>(back ? in[i] * s.stddev[c] + s.mean[c] : (in[i] - s.mean[c]) / s.stddev[c]);
    }
    return out;
  };
  if (x.dtype().is(py::dtype::of<float>())) return run(Floats::ensure(x));
  const Doubles d = Doubles::ensure(x);
  if (!d) throw py::type_error("expected an array of numbers");
  return run(d);
}

#define GLOSSA_EMA_ARGS                                                                                                              \
  py::kw_only(), py::arg("corpus") = py::none(), py::arg("channels") = py::none(), py::arg("format") = py::none(),                   \
                 py::arg("scale") = py::none(), py::arg("flip_x") = false, py::arg("flip_y") = false, py::arg("natural_in") = false, \
                 py::arg("dim") = 0, py::arg("source_rate") = 0.0, py::arg("rate") = 200.0, py::arg("max_gap") = 0.05,               \
                 py::arg("lowpass") = 0.0

}  // namespace

void bind_feat(py::module_& m) {
  py::class_<feat::ChannelStats>(m, "ChannelStats",
                                 "Per-channel statistics (ema2feat --norm-out's file): names, mean and stddev per channel, and the "
                                 "frames they came from.")
      .def_readonly("names", &feat::ChannelStats::names)
      .def_property_readonly("mean",
                             [](const feat::ChannelStats& s) { return to_array(s.mean, {static_cast<py::ssize_t>(s.mean.size())}); })
      .def_property_readonly("stddev",
                             [](const feat::ChannelStats& s) { return to_array(s.stddev, {static_cast<py::ssize_t>(s.stddev.size())}); })
      .def_readonly("frames", &feat::ChannelStats::frames)
      .def(py::pickle([](const feat::ChannelStats& s) { return py::make_tuple(s.names, s.mean, s.stddev, s.frames); },
                      [](const py::tuple& t) {
                        if (t.size() != 4) throw py::value_error("ChannelStats: a pickled state is (names, mean, stddev, frames)");
                        return feat::ChannelStats{t[0].cast<std::vector<std::string>>(), t[1].cast<std::vector<double>>(),
                                                  t[2].cast<std::vector<double>>(), t[3].cast<long long>()};
                      }));
  m.def(
      "read_stats", [](const py::object& path) { return feat::read_stats(fspath(path)); }, py::arg("path"),
      "A statistics file (\"name mean stddev\" per channel, as ema2feat --norm-out writes it) -> ChannelStats.");
  m.def(
      "normalise", [](const py::array& x, const py::object& stats) { return scaled(x, stats, false); }, py::arg("x"), py::arg("stats"),
      "(x - mean) / stddev per channel, as ema2feat --norm-in applies it: x of shape (T, C) for the C channels of `stats` (a "
      "statistics file or ChannelStats), float32 or float64 as given.");
  m.def(
      "denormalise", [](const py::array& x, const py::object& stats) { return scaled(x, stats, true); }, py::arg("trajectory"),
      py::arg("stats"),
      "x * stddev + mean per channel: a trajectory generated by models trained on normalised features (ema2feat --norm-out, --norm-in) "
      "back "
      "in the recording's units (mm), as recipes/mandarin/local/denormalise.sh does.");
  m.def(
      "ema_statics",
      [](const py::object& source, std::optional<std::string> corpus, std::optional<std::string> channels,
         std::optional<std::string> format, std::optional<double> scale, bool flip_x, bool flip_y, bool natural_in, int dim,
         double source_rate, double rate, double max_gap, double lowpass) {
        const EmaArgs a{corpus, channels, format, scale, flip_x, flip_y, natural_in, dim, source_rate, rate, max_gap, lowpass, py::none()};
        const bool array = !is_path(source);
        return track_array(statics_of(converter(a, array), source, source_rate));
      },
      py::arg("source"), GLOSSA_EMA_ARGS,
      "The six statics T1x T1y T2x T2y T3x T3y (mm, x anterior +, y up +) at `rate` Hz, shape (T, 6): from an EMA file "
      "(EST/MOCHA .ema, XRMB .txy, Haskins .tsv/.csv, MVIEW .mat, HTK, raw; `format` or the extension says which) or "
      "from an array of shape (T, C) sampled at `source_rate` Hz (then `channels` picks columns by index, default "
      "'0,1,2,3,4,5'). The options are ema2feat's: a corpus preset, channels, scale to mm, flips, gap bridging "
      "(max_gap, s), resampling (rate, Hz), zero-phase low-pass (Hz; 0: none).");
  m.def(
      "ema2feat",
      [](const py::object& source, std::optional<std::string> corpus, std::optional<std::string> channels,
         std::optional<std::string> format, std::optional<double> scale, bool flip_x, bool flip_y, bool natural_in, int dim,
         double source_rate, double rate, double max_gap, double lowpass, const py::object& windows) {
        const EmaArgs a{corpus, channels, format, scale, flip_x, flip_y, natural_in, dim, source_rate, rate, max_gap, lowpass, windows};
        const bool array = !is_path(source);
        const feat::EmaFeatures conv = converter(a, array);
        return conv.features(statics_of(conv, source, source_rate));
      },
      py::arg("source"), GLOSSA_EMA_ARGS, py::arg("windows") = py::none(),
      "ema2feat's conversion: ema_statics(), then each window's block (statics, deltas, delta-deltas: eq. 1-3). "
      "Returns an HtkFile (USER_D_A, 18 values a frame, sample_period 1e7 / rate): write_htk(path, f) writes the "
      "bytes ema2feat writes. windows: None (eq. 1-2), or window files or coefficient arrays, static first.");
  m.def(
      "deltas",
      [](const py::array& x, const py::object& windows) -> py::array {
        const std::vector<io::Window> w = windows_from(windows);
        auto run = [&](const auto& a) {
          check_shape(a, {-1, -1}, "x");
          const int dim = static_cast<int>(a.shape(1));
          return py::array(to_array(feat::apply_windows(to_vector(a), dim, w),
                                    {a.shape(0), static_cast<py::ssize_t>(dim * static_cast<int>(w.size()))}));
        };
        if (x.dtype().is(py::dtype::of<float>())) return run(Floats::ensure(x));
        const Doubles d = Doubles::ensure(x);
        if (!d) throw py::type_error("x: expected an array of numbers");
        return run(d);
      },
      py::arg("x"), py::arg("windows") = py::none(),
      "Statics and their dynamic features: x of shape (T, D) -> (T, D * W), each window's block in turn (edge frames "
      "repeated, as ema2feat and HTS do); float32 for float32 x (summed in double, as ema2feat does), else float64. "
      "windows: None for eq. 1-2.");
}

}  // namespace glossa::python
