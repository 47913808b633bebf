// SPDX-License-Identifier: GPL-3.0-or-later
// MLPG: from pdfs (SPTK mlpg's pdf mode) or from a trained system and labels (mlpg -H).
#include <cmath>

#include "bindings.h"
#include "glossa/gen/mlpg.h"
#include "glossa/gen/model_system.h"
#include "glossa/gen/text_labels.h"
#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"
#include "glossa/tree/context.h"

namespace glossa::python {

namespace {

// Labels given as a list of Label or as a label file.
io::Labels labels_of(const py::object& labels, std::string& source) {
  if (is_path(labels)) {
    source = fspath(labels);
    return io::read_htk_labels(source);
  }
  source = "labels";
  return labels_from(labels, "labels");
}

tree::ContextOptions context_options(const std::vector<std::string>& independent, const std::vector<std::string>& skip) {
  tree::ContextOptions o;
  o.independent = {independent.begin(), independent.end()};
  o.skip = {skip.begin(), skip.end()};
  return o;
}

}  // namespace

void bind_gen(py::module_& m) {
  m.def(
      "mlpg",
      [](const py::array& mean_frames, const py::array& variance_frames, const py::object& windows) -> py::array {
        const std::vector<io::Window> w = windows_from(windows);
        const auto W = static_cast<py::ssize_t>(w.size());
        const bool single = mean_frames.dtype().is(py::dtype::of<float>());
        const Doubles means = Doubles::ensure(mean_frames);
        const Doubles variances = Doubles::ensure(variance_frames);
        if (!means || !variances) throw py::type_error("means and variances: expected arrays of numbers");
        check_shape(means, {-1, -1}, "means");
        const auto T = means.shape(0), width = means.shape(1);
        if (variances.ndim() == 1)
          check_shape(variances, {width}, "variances (global)");
        else
          check_shape(variances, {T, width}, "variances");
        if (width % W != 0)
          throw py::value_error("means: " + std::to_string(width) + " values a frame is not a multiple of the " + std::to_string(W) +
                                " windows");
        const auto M = width / W;
        const double* mu = means.data();
        for (py::ssize_t i = 0; i < means.size(); ++i)
          if (!std::isfinite(mu[i]))
            throw py::value_error("means: frame " + std::to_string(i / width) + ", element " + std::to_string(i % width) + " is " +
                                  std::to_string(mu[i]) + ", not a finite number");
        const double* v = variances.data();
        for (py::ssize_t i = 0; i < variances.size(); ++i)
          if (!(v[i] > 0))
            throw py::value_error("variances: element " + std::to_string(i) + " is " + std::to_string(v[i]) + ", not positive");
        // 1-D: global variances, the same every frame (nnmnkwii's call)
        std::vector<double> expanded;
        if (variances.ndim() == 1) {
          expanded.reserve(static_cast<std::size_t>(T * width));
          for (py::ssize_t t = 0; t < T; ++t) expanded.insert(expanded.end(), v, v + width);
          v = expanded.data();
        }
        // numpy's arrays as they are, in and out: no copies of 2-D float64 pdfs.
        py::array_t<double> c({T, M});
        const gen::PdfView p{static_cast<int>(T), static_cast<int>(M), static_cast<int>(W), mu, nullptr, v};
        double* out = c.mutable_data();
        {
          py::gil_scoped_release free;
          gen::mlpg(p, w, out);
        }
        if (single) return py::array_t<float>(c);
        return c;
      },
      py::arg("means"), py::arg("variances"), py::arg("windows") = py::none(),
      "Maximum-likelihood parameter generation (eq. 4), exactly (banded L D L'): per frame the means and variances of "
      "[statics, each window's dynamics], both of shape (T, W * M) (variances also (W * M,): the same every frame), -> the "
      "static trajectory, shape (T, M), float32 for float32 means, else float64. An infinite variance carries no "
      "information. SPTK's `mlpg -i 0` on the same pdfs. windows: None for eq. 1-2, window files, coefficient arrays, "
      "or nnmnkwii's (l, u, coefficients) triples; HTS's edge rule either way (a dynamic row whose window reaches past "
      "an end has no information).");

  py::class_<gen::ModelSystem>(m, "ModelSystem",
                               "A trained system ready to generate (mlpg -H): models, a tied list or decision trees to find "
                               "each label's model, windows, optional state-duration models, global variance and joint acoustic states.")
      .def(py::init([](const py::object& mmf, const py::object& tree, const py::object& list, const py::object& windows,
                       const py::object& dur_mmf, const py::object& dur_tree, const py::object& dur_list, const py::object& gv,
                       const py::object& joint) {
             gen::SystemFiles f;
             f.mmfs = paths_of(mmf);
             f.trees = path_or_empty(tree);
             f.list = path_or_empty(list);
             if (!windows.is_none()) f.windows = paths_of(windows);
             f.dur_mmf = path_or_empty(dur_mmf);
             f.dur_tree = path_or_empty(dur_tree);
             f.dur_list = path_or_empty(dur_list);
             f.gv = path_or_empty(gv);
             f.joint = path_or_empty(joint);
             return std::make_unique<gen::ModelSystem>(f);
           }),
           py::arg("mmf"), py::kw_only(), py::arg("tree") = py::none(), py::arg("list") = py::none(), py::arg("windows") = py::none(),
           py::arg("dur_mmf") = py::none(), py::arg("dur_tree") = py::none(), py::arg("dur_list") = py::none(), py::arg("gv") = py::none(),
           py::arg("joint") = py::none())
      .def(
          "generate",
          [](const gen::ModelSystem& s, const py::object& labels, bool triphones, long long period, bool proportional, bool gv,
             bool state_labels, const py::object& acoustic, double rate) -> py::object {
            std::string source;
            io::Labels l = labels_of(labels, source);
            if (triphones) l = tree::expand_triphones(l, tree::ContextOptions{});
            gen::GenerateOptions o;
            o.period = period;
            o.proportional = proportional;
            o.global_variance = gv;
            o.rate = rate;
            io::ParamFile speech;
            if (!acoustic.is_none()) {
              speech = is_path(acoustic) ? io::read_param_file(path_or_empty(acoustic)) : acoustic.cast<io::ParamFile>();
              o.acoustic = &speech;
            }
            gen::Trajectory t;
            {
              py::gil_scoped_release free;
              t = s.generate(l, source, o);
            }
            auto c = to_array(t.values, {static_cast<py::ssize_t>(t.frames()), static_cast<py::ssize_t>(t.static_dim)});
            if (!state_labels) return c;
            return py::make_tuple(c, gen::state_labels(l, t.spans, period));
          },
          py::arg("labels"), py::kw_only(), py::arg("triphones") = false, py::arg("period") = 50000, py::arg("proportional") = false,
          py::arg("gv") = true, py::arg("state_labels") = false, py::arg("acoustic") = py::none(), py::arg("rate") = 1.0,
          "The trajectory for timed (or untimed) phone labels, a label file or a list of Label: shape (T, M), in the "
          "units the models were trained in (mm, or normalised for models trained on ema2feat --norm-out features: "
          "denormalise() turns it back into mm). triphones=True expands monophone labels first (mono2tri's convention). With "
          "state_labels=True, also the state durations used, as labels. period: the frame period, 100 ns. With a "
          "joint system (joint=, from hmmjoint), acoustic= is the utterance's speech features (an HtkFile or its path), "
          "as mlpg --joint --acoustic. rate: the speaking rate of untimed labels with duration models (mlpg --rate).")
      .def_property_readonly("has_durations", &gen::ModelSystem::has_durations)
      .def_property_readonly("has_global_variance", &gen::ModelSystem::has_global_variance)
      .def_property_readonly("has_joint", &gen::ModelSystem::has_joint)
      .def_property_readonly("models", &gen::ModelSystem::models, py::return_value_policy::reference_internal);

  m.def(
      "pinyin_labels",
      [](const std::string& sentence, const py::object& lexicon) {
        const std::string path = path_or_empty(lexicon);
        return gen::pinyin_labels(sentence, io::read_lexicon(path), "pinyin");
      },
      py::arg("sentence"), py::arg("lexicon"),
      "A tone-numbered pinyin sentence as untimed phone labels (sil, phones, sp at inner pauses, sil) through an "
      "HTK-dictionary lexicon file, as mlpg --pinyin spells it.");
  m.def(
      "expand_triphones",
      [](const py::object& l, const std::vector<std::string>& independent, const std::vector<std::string>& skip) {
        return tree::expand_triphones(labels_from(l, "labels"), context_options(independent, skip));
      },
      py::arg("labels"), py::kw_only(), py::arg("independent") = std::vector<std::string>{"sil", "sp"},
      py::arg("skip") = std::vector<std::string>{"sp"},
      "Monophone labels to triphones l-c+r (mono2tri's convention): `independent` phones stay as they are, `skip` "
      "phones are looked through for context.");
}

}  // namespace glossa::python
