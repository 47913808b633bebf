// SPDX-License-Identifier: GPL-3.0-or-later
// HMM sets as HTK and HTS hold them: models with non-emitting entry and exit states, emitting
// states of one or more streams (<STREAMINFO>), each stream a weighted sum of diagonal Gaussians
// (<NUMMIXES>, <MIXTURE>), multi-space (MSD) streams whose components live in spaces of
// different dimension (<MSDINFO>; an unvoiced log F0 space has dimension 0), transition
// matrices, and sharing by macro at every level HHEd ties.
//
// A model with N states (HTK's <NUMSTATES> N) has emitting states 2..N-1; state 1 is the
// entry and N the exit. The paper's 5-state models are N = 7, each state one stream of one
// Gaussian: State::gaussian() is that special case. States and transition matrices live in
// pools; a model points into them, so tied states and transitions are simply the same index.
// Below the state, a tied stream (~p), component (~m), mean (~u), variance (~v) or stream
// weight vector (~w) is a copy carrying the macro's name: every copy of one name holds the
// same values (ModelSet::check says where not), and the MMF is written with the macro once.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glossa::hmm {

// One diagonal Gaussian, HTK's MixPDF (~m when named).
struct Gaussian {
  std::vector<double> mean, var;      // the same size: the stream's width, or a smaller MSD space's
  std::string macro;                  // ~m
  std::string mean_macro, var_macro;  // ~u, ~v
  // The <GCONST> its MMF gave, or NaN: HTK computes with the file's value until it re-estimates
  // the Gaussian, so HTK's arithmetic (HRest's, HVite's) starts from it where it still fits.
  double written_gconst = std::numeric_limits<double>::quiet_NaN();
  int size() const { return static_cast<int>(mean.size()); }
  double gconst() const;  // D ln(2 pi) + sum ln var; 0 for a space of dimension 0
  // log N(x; mean, diag(var)), x of size() floats.
  double log_density(const float* x) const;
};

bool operator==(const Gaussian& a, const Gaussian& b);  // values and macro names; not written_gconst

// A mixture component: its weight and its Gaussian (HTK's MixtureElem).
struct Component {
  double weight = 1.0;
  Gaussian pdf;
};

bool operator==(const Component& a, const Component& b);

// One stream of a state (HTK's StreamElem, HTS's ~p stream pdf when named).
struct Stream {
  std::vector<Component> components;
  std::string macro;  // ~p
};

bool operator==(const Stream& a, const Stream& b);

struct State {
  std::vector<Stream> streams;         // one per stream of the set
  std::vector<double> stream_weights;  // <SWEIGHTS>; empty when the MMF gave none (all 1)
  std::string weights_macro;           // ~w
  std::string macro;                   // ~s
  // A state of one stream holding one Gaussian of this mean and variance.
  static State of_gaussian(std::vector<double> mean, std::vector<double> var, std::string macro = "");
  bool is_single_gaussian() const { return streams.size() == 1 && streams[0].components.size() == 1; }
  // The state's only Gaussian; glossa::Error where the state has several streams or components.
  Gaussian& gaussian();
  const Gaussian& gaussian() const;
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
  std::vector<int> stream_widths;  // <STREAMINFO>; empty: one stream of vecsize
  std::vector<bool> msd;           // <MSDINFO>: which streams are multi-space; empty: none
  int num_streams() const { return stream_widths.empty() ? 1 : static_cast<int>(stream_widths.size()); }
  int stream_width(int s) const { return stream_widths.empty() ? vecsize : stream_widths[static_cast<std::size_t>(s)]; }
  int stream_offset(int s) const;  // the stream's first dimension in a frame
  bool is_msd(int s) const { return !msd.empty() && msd[static_cast<std::size_t>(s)]; }
  bool any_msd() const;
};

// HTS's value for "no observation here" in an MSD stream (an unvoiced frame's log F0): a
// frame's space in that stream (HTS's SpaceOrder) is the width less its trailing values equal to it.
constexpr float kMsdIgnoreValue = -1.0e10f;
inline int msd_space(const float* x, int width) {
  while (width > 0 && x[width - 1] == kMsdIgnoreValue) --width;
  return width;
}

// HTK's MINMIX: a mixture component of no more weight is defunct, no part of any sum.
constexpr double kMinMix = 1e-5;

// A state whose output probability is one Gaussian's density: one component in a stream that
// is not MSD (the paper's models; the fast paths of training and alignment).
inline bool is_plain_gaussian(const State& s, const GlobalOptions& o) { return s.is_single_gaussian() && !o.is_msd(0); }

// log b(x), the state's output probability of frame x (vecsize floats), as HTK's POutP and
// HTS's SOutP compute it: per stream the log of the weighted sum of its components (those of
// weight above HTK's MINMIX, and in an MSD stream those of the frame's space), the streams
// added with their weights. In double precision throughout.
double log_output(const State& s, const GlobalOptions& o, const float* x);

struct ModelSet {
  GlobalOptions options;
  std::vector<State> states;
  std::vector<Transitions> transitions;
  std::vector<Model> models;
  std::map<std::string, std::vector<double>> variance_floors;  // ~v macros, e.g. "varFloor1"

  const Model* find(const std::string& name) const;
  Model* find(const std::string& name);
  int vecsize() const { return options.vecsize; }
  // HTK's variance floor of stream s (0-based): the ~v macro "varFloor<s+1>" if present, else nullptr.
  const std::vector<double>* variance_floor(int s = 0) const;
  // Every variance of every model positive, or glossa::Error naming the first that is not and
  // `who` (what computes with it). HTK reads any number, and HERest without a floor writes
  // variances of 0 and below; check() lets them be read and written.
  void require_positive_variances(const std::string& who) const;
  // Every state one stream of one Gaussian (the paper's models) with positive variances, or
  // glossa::Error naming the first state that is not, and `who`.
  void require_single_gaussian(const std::string& who) const;
  // Throws glossa::Error if sizes disagree anywhere (vecsize, streams, matrix sizes, indices),
  // a number is not finite, or the copies of a tied item differ.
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
