// SPDX-License-Identifier: GPL-3.0-or-later
// HMM sets as HTK holds them: models with non-emitting entry and exit states, one diagonal
// Gaussian per emitting state, transition matrices, and sharing by macro.
//
// A model with N states (HTK's <NUMSTATES> N) has emitting states 2..N-1; state 1 is the
// entry and N the exit. The paper's 5-state models are N = 7. States and transition
// matrices live in pools; a model points into them, so tied states and transitions are
// simply the same index. A pooled item with a macro name is written as ~s / ~t.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glossa::hmm {

struct State {
  std::vector<double> mean, var;  // vecsize each
  std::string macro;              // "" unless shared by name (~s)
  // The <GCONST> its MMF gave, or NaN: HTK computes with the file's value until it re-estimates
  // the state, so HTK's arithmetic (HRest's) starts from it where it still fits the variances.
  double written_gconst = std::numeric_limits<double>::quiet_NaN();
  double gconst() const;  // D ln(2 pi) + sum ln var
  // log N(x; mean, diag(var)), x of vecsize floats.
  double log_density(const float* x) const;
};

struct Transitions {
  int n = 0;              // states including entry and exit
  std::vector<double> a;  // n x n, row-major, probabilities
  std::string macro;      // "" unless shared by name (~t)
  double& at(int i, int j) { return a[i * n + j]; }
  double at(int i, int j) const { return a[i * n + j]; }
};

struct Model {
  std::string name;
  std::vector<int> states;  // pool indices of emitting states 2..N-1, in order
  int trans = -1;           // pool index
  int num_states() const { return static_cast<int>(states.size()) + 2; }
};

struct GlobalOptions {
  int vecsize = 0;
  std::string kind = "USER";  // parameter kind as written in <...>
  std::string covkind = "DIAGC";
  std::string durkind = "NULLD";
};

struct ModelSet {
  GlobalOptions options;
  std::vector<State> states;
  std::vector<Transitions> transitions;
  std::vector<Model> models;
  std::map<std::string, std::vector<double>> variance_floors;  // ~v macros, e.g. "varFloor1"

  const Model* find(const std::string& name) const;
  Model* find(const std::string& name);
  int vecsize() const { return options.vecsize; }
  // The floor for dimension d: the first ~v macro "varFloor1" if present, else nullptr.
  const std::vector<double>* variance_floor() const;
  // Throws glossa::Error if sizes disagree anywhere (vecsize, matrix sizes, indices).
  void check() const;
  // Drops pooled states and matrices no model uses, keeping the order of the rest.
  void compact();
  // Pool index of the state or matrix with this macro name, or -1.
  int state_macro(const std::string& macro) const;
  int transitions_macro(const std::string& macro) const;
};

// A left-to-right prototype without skips: emitting states 2..N-1 with the given mean and
// variance, a_{1,2} = 1, a_{i,i} = self_loop, a_{i,i+1} = 1 - self_loop.
ModelSet make_prototype(const std::string& name, int emitting_states, int vecsize, const std::string& kind, double self_loop = 0.6);

// HTK HMM lists: one model name per line (a second field, HHEd's "physical" name, is allowed).
struct HmmListEntry {
  std::string logical, physical;
};
std::vector<HmmListEntry> read_hmm_list(const std::string& path);

}  // namespace glossa::hmm
