// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/model_set.h"

#include <cmath>
#include <numbers>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {

double State::gconst() const {
  double g = static_cast<double>(mean.size()) * std::log(2.0 * std::numbers::pi);
  for (double v : var) g += std::log(v);
  return g;
}

double State::log_density(const float* x) const {
  double q = 0;
  for (std::size_t d = 0; d < mean.size(); ++d) {
    const double e = x[d] - mean[d];
    q += e * e / var[d];
  }
  return -0.5 * (gconst() + q);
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

const std::vector<double>* ModelSet::variance_floor() const {
  auto it = variance_floors.find("varFloor1");
  return it == variance_floors.end() ? nullptr : &it->second;
}

void ModelSet::check() const {
  const std::size_t D = static_cast<std::size_t>(options.vecsize);
  if (D == 0) throw Error("model set: vector size is not set (~o <VECSIZE>)");
  for (std::size_t i = 0; i < states.size(); ++i) {
    const State& s = states[i];
    if (s.mean.size() != D || s.var.size() != D)
      throw Error("model set: state " + (s.macro.empty() ? std::to_string(i) : "~s \"" + s.macro + "\"") + " has " +
                  std::to_string(s.mean.size()) + " means and " + std::to_string(s.var.size()) + " variances, vector size is " +
                  std::to_string(D));
    for (double v : s.var)
      if (!(v > 0) || !std::isfinite(v)) throw Error("model set: state " + std::to_string(i) + " has a non-positive variance");
    for (double m : s.mean)
      if (!std::isfinite(m)) throw Error("model set: state " + std::to_string(i) + " has a non-finite mean");
  }
  for (const auto& [name, v] : variance_floors)
    if (v.size() != D)
      throw Error("model set: ~v \"" + name + "\" has " + std::to_string(v.size()) + " values, vector size is " + std::to_string(D));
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
    set.states.push_back(
        {std::vector<double>(static_cast<std::size_t>(vecsize), 0.0), std::vector<double>(static_cast<std::size_t>(vecsize), 1.0), ""});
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
