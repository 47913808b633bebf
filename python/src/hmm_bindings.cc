// SPDX-License-Identifier: GPL-3.0-or-later
// Text MMFs: load, save, inspect and change models, their states' means and variances, and
// their transition matrices.
#include "bindings.h"
#include "glossa/hmm/mmf.h"
#include "glossa/util/error.h"

namespace glossa::python {

namespace {

const hmm::Model& model_of(const hmm::ModelSet& set, const std::string& name) {
  const hmm::Model* m = set.find(name);
  if (!m) throw py::key_error("no model '" + name + "'");
  return *m;
}

// The pooled state of HTK state number `state` (2 .. N-1) of a model.
int pool_of(const hmm::ModelSet& set, const std::string& name, int state) {
  const hmm::Model& m = model_of(set, name);
  if (state < 2 || state >= m.num_states())
    throw py::index_error("model '" + name + "' has emitting states 2 to " + std::to_string(m.num_states() - 1) + ", not " +
                          std::to_string(state));
  return m.states[static_cast<std::size_t>(state - 2)];
}

py::array_t<double> rows(const hmm::ModelSet& set, const hmm::Model& m, bool variances) {
  const auto d = static_cast<std::size_t>(set.vecsize());
  std::vector<double> v;
  for (int s : m.states) {
    const auto& x =
        variances ? set.states[static_cast<std::size_t>(s)].gaussian().var : set.states[static_cast<std::size_t>(s)].gaussian().mean;
    v.insert(v.end(), x.begin(), x.end());
  }
  return to_array(v, {static_cast<py::ssize_t>(m.states.size()), static_cast<py::ssize_t>(d)});
}

void set_vector(hmm::ModelSet& set, const std::string& name, int state, const Doubles& a, bool variance) {
  check_shape(a, {set.vecsize()}, variance ? "variance" : "mean");
  std::vector<double> v = to_vector(a);
  if (variance)
    for (double x : v)
      if (!(x > 0)) throw py::value_error("variances must be positive");
  auto& st = set.states[static_cast<std::size_t>(pool_of(set, name, state))].gaussian();
  (variance ? st.var : st.mean) = std::move(v);
}

}  // namespace

void bind_hmm(py::module_& m) {
  py::class_<hmm::ModelSet>(m, "Models",
                            "An HMM set as HTK holds it: models with entry and exit states, one diagonal Gaussian per emitting "
                            "state (HTK numbers them 2 .. N-1), transition matrices; tied states are shared.")
      .def_property_readonly("names",
                             [](const hmm::ModelSet& s) {
                               std::vector<std::string> n;
                               for (const auto& x : s.models) n.push_back(x.name);
                               return n;
                             })
      .def_property_readonly("vector_size", &hmm::ModelSet::vecsize)
      .def_property_readonly(
          "kind", [](const hmm::ModelSet& s) { return s.options.kind; }, "parameter kind, e.g. 'USER_D_A'")
      .def("__len__", [](const hmm::ModelSet& s) { return s.models.size(); })
      .def("__contains__", [](const hmm::ModelSet& s, const std::string& n) { return s.find(n) != nullptr; })
      .def(
          "num_states", [](const hmm::ModelSet& s, const std::string& n) { return model_of(s, n).num_states(); }, py::arg("model"),
          "HTK's <NUMSTATES>: emitting states + 2 (the paper's 5-state models: 7)")
      .def(
          "means", [](const hmm::ModelSet& s, const std::string& n) { return rows(s, model_of(s, n), false); }, py::arg("model"),
          "the emitting states' means, shape (states, vector_size)")
      .def(
          "variances", [](const hmm::ModelSet& s, const std::string& n) { return rows(s, model_of(s, n), true); }, py::arg("model"),
          "the emitting states' variances, shape (states, vector_size)")
      .def(
          "mean",
          [](const hmm::ModelSet& s, const std::string& n, int state) {
            const auto& v = s.states[static_cast<std::size_t>(pool_of(s, n, state))].gaussian().mean;
            return to_array(v, {static_cast<py::ssize_t>(v.size())});
          },
          py::arg("model"), py::arg("state"), "the mean of HTK state `state` (2 .. N-1)")
      .def(
          "variance",
          [](const hmm::ModelSet& s, const std::string& n, int state) {
            const auto& v = s.states[static_cast<std::size_t>(pool_of(s, n, state))].gaussian().var;
            return to_array(v, {static_cast<py::ssize_t>(v.size())});
          },
          py::arg("model"), py::arg("state"), "the variance of HTK state `state` (2 .. N-1)")
      .def(
          "set_mean", [](hmm::ModelSet& s, const std::string& n, int st, const Doubles& a) { set_vector(s, n, st, a, false); },
          py::arg("model"), py::arg("state"), py::arg("mean"), "change a state's mean (a tied state changes for every model sharing it)")
      .def(
          "set_variance", [](hmm::ModelSet& s, const std::string& n, int st, const Doubles& a) { set_vector(s, n, st, a, true); },
          py::arg("model"), py::arg("state"), py::arg("variance"), "change a state's variance (positive values)")
      .def(
          "state_macro",
          [](const hmm::ModelSet& s, const std::string& n, int state) -> std::optional<std::string> {
            const auto& mac = s.states[static_cast<std::size_t>(pool_of(s, n, state))].macro;
            return mac.empty() ? std::nullopt : std::optional<std::string>(mac);
          },
          py::arg("model"), py::arg("state"), "the ~s macro name of a tied state, or None")
      .def(
          "transitions",
          [](const hmm::ModelSet& s, const std::string& n) {
            const auto& t = s.transitions[static_cast<std::size_t>(model_of(s, n).trans)];
            return to_array(t.a, {t.n, t.n});
          },
          py::arg("model"), "the transition matrix, shape (N, N), entry state first")
      .def(
          "save", [](const hmm::ModelSet& s, const std::filesystem::path& p) { hmm::write_mmf(p.string(), s); }, py::arg("path"),
          "write a text MMF (as hmmrest writes them), whole or not at all")
      .def("__repr__", [](const hmm::ModelSet& s) {
        return "Models(" + std::to_string(s.models.size()) + " models, " + std::to_string(s.states.size()) + " states, vector size " +
               std::to_string(s.vecsize()) + ", " + s.options.kind + ")";
      });
  m.def(
      "read_mmf", [](const py::object& paths) { return hmm::read_mmfs(paths_of(paths)); }, py::arg("paths"),
      "Load a text MMF (or a list of them, as repeated -H: one set) into Models.");
}

}  // namespace glossa::python
