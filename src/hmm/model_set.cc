// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/model_set.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {

double Gaussian::gconst() const {
  double g = static_cast<double>(mean.size()) * std::log(2.0 * std::numbers::pi);
  for (double v : var) g += std::log(v);
  return g;
}

double Gaussian::log_density(const float* x) const {
  double q = 0;
  for (std::size_t d = 0; d < mean.size(); ++d) {
    const double e = x[d] - mean[d];
    q += e * e / var[d];
  }
  return -0.5 * (gconst() + q);
}

State State::of_gaussian(std::vector<double> mean, std::vector<double> var, std::string macro) {
  State s;
  s.streams.resize(1);
  s.streams[0].components.resize(1);
  s.streams[0].components[0].pdf.mean = std::move(mean);
  s.streams[0].components[0].pdf.var = std::move(var);
  s.macro = std::move(macro);
  return s;
}

namespace {
[[noreturn]] void not_single(const State& s) {
  throw Error("model set: state" + (s.macro.empty() ? std::string() : " ~s \"" + s.macro + "\"") + " has " +
              std::to_string(s.streams.size()) + " streams and " + std::to_string(s.streams.empty() ? 0 : s.streams[0].components.size()) +
              " mixture components where one Gaussian was expected");
}
}  // namespace

Gaussian& State::gaussian() {
  if (!is_single_gaussian()) not_single(*this);
  return streams[0].components[0].pdf;
}

const Gaussian& State::gaussian() const {
  if (!is_single_gaussian()) not_single(*this);
  return streams[0].components[0].pdf;
}

int GlobalOptions::stream_offset(int s) const {
  int o = 0;
  for (int k = 0; k < s; ++k) o += stream_width(k);
  return o;
}

bool GlobalOptions::any_msd() const {
  for (bool m : msd)
    if (m) return true;
  return false;
}

namespace {
double log_add(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == -std::numeric_limits<double>::infinity()) return a;
  return a + std::log1p(std::exp(b - a));
}
}  // namespace

double log_output(const State& s, const GlobalOptions& o, const float* x) {
  double total = 0;
  const int S = o.num_streams();
  for (int k = 0, offset = 0; k < S; offset += o.stream_width(k), ++k) {
    const float* xs = x + offset;
    const Stream& st = s.streams[static_cast<std::size_t>(k)];
    double b;
    if (!o.is_msd(k) && st.components.size() == 1) {
      b = st.components[0].pdf.log_density(xs);
    } else {
      const int space = o.is_msd(k) ? msd_space(xs, o.stream_width(k)) : o.stream_width(k);
      b = -std::numeric_limits<double>::infinity();
      for (const Component& c : st.components) {
        if (!(c.weight > kMinMix) || (o.is_msd(k) && c.pdf.size() != space)) continue;
        b = log_add(b, std::log(c.weight) + (c.pdf.size() == 0 ? 0.0 : c.pdf.log_density(xs)));
      }
    }
    total += s.stream_weights.empty() ? b : s.stream_weights[static_cast<std::size_t>(k)] * b;
  }
  return total;
}

const Model* ModelSet::find(const std::string& name) const {
  for (const Model& m : models)
    if (m.name == name) return &m;
  return nullptr;
}

Model* ModelSet::find(const std::string& name) {
  for (Model& m : models)
    if (m.name == name) return &m;
  return nullptr;
}

const std::vector<double>* ModelSet::variance_floor(int s) const {
  auto it = variance_floors.find("varFloor" + std::to_string(s + 1));
  return it == variance_floors.end() ? nullptr : &it->second;
}

void ModelSet::require_positive_variances(const std::string& who) const {
  for (const Model& m : models)
    for (std::size_t j = 0; j < m.states.size(); ++j)
      for (const Stream& st : states[static_cast<std::size_t>(m.states[j])].streams)
        for (const Component& c : st.components)
          for (double v : c.pdf.var)
            if (!(v > 0))
              throw Error("model \"" + m.name + "\" state " + std::to_string(j + 2) + " has a variance of " + std::to_string(v) + ": " +
                          who + " needs positive variances");
}

void ModelSet::require_single_gaussian(const std::string& who) const {
  require_positive_variances(who);
  for (const Model& m : models)
    for (std::size_t j = 0; j < m.states.size(); ++j) {
      const State& s = states[static_cast<std::size_t>(m.states[j])];
      if (!s.is_single_gaussian())
        throw Error(
            "model \"" + m.name + "\" state " + std::to_string(j + 2) + " has " + std::to_string(s.streams.size()) +
            (s.streams.size() == 1 ? " stream of " + std::to_string(s.streams[0].components.size()) + " mixture components" : " streams") +
            ": " + who + " takes one Gaussian per state");
    }
}

bool operator==(const Gaussian& a, const Gaussian& b) {
  return a.mean == b.mean && a.var == b.var && a.mean_macro == b.mean_macro && a.var_macro == b.var_macro && a.macro == b.macro;
}
bool operator==(const Component& a, const Component& b) { return a.weight == b.weight && a.pdf == b.pdf; }
bool operator==(const Stream& a, const Stream& b) { return a.components == b.components && a.macro == b.macro; }

namespace {

std::string state_name(const State& s, std::size_t i) { return s.macro.empty() ? "state " + std::to_string(i) : "~s \"" + s.macro + "\""; }

// The copies of each tied item hold the same values: the MMF is written with the first.
class TyingCheck {
 public:
  template <class T>
  void same(std::map<std::string, const T*>& seen, const std::string& name, const T& item, const char* kind) {
    if (name.empty()) return;
    auto [it, fresh] = seen.try_emplace(name, &item);
    if (!fresh && !(*it->second == item)) throw Error(std::string("model set: the copies of ") + kind + " \"" + name + "\" differ");
  }
  std::map<std::string, const Stream*> streams;
  std::map<std::string, const Gaussian*> pdfs;
  std::map<std::string, const std::vector<double>*> means, weights;
};

}  // namespace

void ModelSet::check() const {
  const int D = options.vecsize;
  if (D == 0) throw Error("model set: vector size is not set (~o <VECSIZE>)");
  const int S = options.num_streams();
  if (!options.stream_widths.empty()) {
    int sum = 0;
    for (int w : options.stream_widths) {
      if (w < 1) throw Error("model set: a stream of width " + std::to_string(w));
      sum += w;
    }
    if (sum != D) throw Error("model set: streams of " + std::to_string(sum) + " dimensions in all, vector size is " + std::to_string(D));
  }
  if (!options.msd.empty() && static_cast<int>(options.msd.size()) != S)
    throw Error("model set: <MSDINFO> for " + std::to_string(options.msd.size()) + " streams, the set has " + std::to_string(S));
  TyingCheck tied;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const State& s = states[i];
    const std::string who = "model set: " + state_name(s, i);
    if (static_cast<int>(s.streams.size()) != S)
      throw Error(who + " has " + std::to_string(s.streams.size()) + " streams, the set " + std::to_string(S));
    if (!s.stream_weights.empty() && static_cast<int>(s.stream_weights.size()) != S)
      throw Error(who + " has " + std::to_string(s.stream_weights.size()) + " stream weights for " + std::to_string(S) + " streams");
    for (double w : s.stream_weights)
      if (!std::isfinite(w)) throw Error(who + " has a stream weight that is not finite");
    tied.same(tied.weights, s.weights_macro, s.stream_weights, "~w");
    for (int k = 0; k < S; ++k) {
      const Stream& st = s.streams[static_cast<std::size_t>(k)];
      const int W = options.stream_width(k);
      if (st.components.empty()) throw Error(who + " stream " + std::to_string(k + 1) + " has no mixture components");
      tied.same(tied.streams, st.macro, st, "~p");
      for (const Component& c : st.components) {
        const Gaussian& g = c.pdf;
        if (!(c.weight >= 0) || !std::isfinite(c.weight)) throw Error(who + " has a mixture weight that is not a probability");
        const bool fits = g.size() == W || (options.is_msd(k) && g.size() < W);
        if (!fits || g.var.size() != g.mean.size())
          throw Error(who + " has " + std::to_string(g.mean.size()) + " means and " + std::to_string(g.var.size()) + " variances, " +
                      (S == 1 ? "vector size is " : "stream " + std::to_string(k + 1) + " is of width ") + std::to_string(W));
        for (double v : g.var)
          if (!std::isfinite(v)) throw Error(who + " has a variance that is not finite");
        for (double m : g.mean)
          if (!std::isfinite(m)) throw Error(who + " has a non-finite mean");
        tied.same(tied.pdfs, g.macro, g, "~m");
        tied.same(tied.means, g.mean_macro, g.mean, "~u");
        if (!g.var_macro.empty()) {
          auto v = variance_floors.find(g.var_macro);
          if (v == variance_floors.end() || v->second != g.var)
            throw Error(who + " refers to ~v \"" + g.var_macro + "\" but holds other variances");
        }
      }
    }
  }
  for (const auto& [name, v] : variance_floors) {
    const auto k = name.rfind("varFloor", 0) == 0 ? parse_int(std::string_view(name).substr(8)).value_or(0) : 0;
    if (k >= 1 && k <= S && static_cast<int>(v.size()) != options.stream_width(static_cast<int>(k) - 1))
      throw Error("model set: ~v \"" + name + "\" has " + std::to_string(v.size()) + " values, " +
                  (S == 1 ? "vector size is " : "stream " + std::to_string(k) + " is of width ") +
                  std::to_string(options.stream_width(static_cast<int>(k) - 1)));
  }
  for (const Model& m : models) {
    if (m.states.empty()) throw Error("model set: model " + m.name + " has no emitting states");
    for (int s : m.states)
      if (s < 0 || static_cast<std::size_t>(s) >= states.size()) throw Error("model set: model " + m.name + " points at a missing state");
    if (m.trans < 0 || static_cast<std::size_t>(m.trans) >= transitions.size())
      throw Error("model set: model " + m.name + " has no transition matrix");
    if (transitions[m.trans].n != m.num_states())
      throw Error("model set: model " + m.name + " has " + std::to_string(m.num_states()) + " states but a " +
                  std::to_string(transitions[m.trans].n) + "-state transition matrix");
  }
}

void ModelSet::compact() {
  std::vector<int> smap(states.size(), -1), tmap(transitions.size(), -1);
  for (const Model& m : models) {
    for (int s : m.states) smap[s] = 0;
    tmap[m.trans] = 0;
  }
  std::vector<State> ns;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (smap[i] == 0) {
      smap[i] = static_cast<int>(ns.size());
      ns.push_back(std::move(states[i]));
    }
  std::vector<Transitions> nt;
  for (std::size_t i = 0; i < transitions.size(); ++i)
    if (tmap[i] == 0) {
      tmap[i] = static_cast<int>(nt.size());
      nt.push_back(std::move(transitions[i]));
    }
  for (Model& m : models) {
    for (int& s : m.states) s = smap[s];
    m.trans = tmap[m.trans];
  }
  states = std::move(ns);
  transitions = std::move(nt);
}

int ModelSet::state_macro(const std::string& macro) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].macro == macro) return static_cast<int>(i);
  return -1;
}

int ModelSet::transitions_macro(const std::string& macro) const {
  for (std::size_t i = 0; i < transitions.size(); ++i)
    if (transitions[i].macro == macro) return static_cast<int>(i);
  return -1;
}

ModelSet make_prototype(const std::string& name, int emitting_states, int vecsize, const std::string& kind, double self_loop) {
  if (emitting_states < 1) throw Error("prototype needs at least one emitting state");
  if (vecsize < 1) throw Error("prototype needs a positive vector size");
  ModelSet set;
  set.options.vecsize = vecsize;
  set.options.kind = kind;
  Model m;
  m.name = name;
  for (int i = 0; i < emitting_states; ++i) {
    set.states.push_back(State::of_gaussian(std::vector<double>(static_cast<std::size_t>(vecsize), 0.0),
                                            std::vector<double>(static_cast<std::size_t>(vecsize), 1.0)));
    m.states.push_back(i);
  }
  Transitions t;
  t.n = emitting_states + 2;
  t.a.assign(static_cast<std::size_t>(t.n * t.n), 0.0);
  t.at(0, 1) = 1.0;
  for (int i = 1; i <= emitting_states; ++i) {
    t.at(i, i) = self_loop;
    t.at(i, i + 1) = 1.0 - self_loop;
  }
  set.transitions.push_back(t);
  m.trans = 0;
  set.models.push_back(m);
  return set;
}

std::vector<HmmListEntry> read_hmm_list(const std::string& path) {
  std::vector<HmmListEntry> out;
  io::TextLines lines = io::TextLines::read(path);
  while (lines.next()) {
    if (lines.size() > 2) lines.fail("expected a model name (and optionally its physical name)");
    out.push_back({std::string(lines[0]), std::string(lines[lines.size() - 1])});
  }
  if (out.empty()) throw Error(path, "", "empty HMM list");
  return out;
}

}  // namespace glossa::hmm
