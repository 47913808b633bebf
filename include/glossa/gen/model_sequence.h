// SPDX-License-Identifier: GPL-3.0-or-later
// From a label sequence to the per-frame Gaussians that mlpg solves for.
//
// Each label names a model: directly in the MMF, through a tied HMM list (logical ->
// physical), or through decision trees (a leaf per state, the transitions of a model with
// the same centre phone), in that order. State durations come from a state-level label
// (HSMMAlign's "name[k]" lines); else, with state-duration models (hmm/state_durations.h), as
// hts_engine gives them: a timed phone's frames go to its states as d_i = mu_i + rho sigma_i^2
// with the one rho that makes them sum to the phone, and untimed phones take the means (or, at
// another speaking rate, mu_i + rho sigma_i^2 with one rho for the sentence); else the
// phone's frames are shared in proportion to the expected durations 1/(1 - a_ii) (largest
// remainders, so the phone keeps its frame count), or an untimed phone takes those.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "glossa/gen/mlpg.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/label.h"
#include "glossa/tree/decision_tree.h"

namespace glossa::gen {

class ModelResolver {
 public:
  ModelResolver(const hmm::ModelSet& set, const std::vector<hmm::HmmListEntry>* list, const tree::TreeSet* trees);

  struct Resolved {
    std::vector<int> states;  // pool indices, emitting states in order
    int trans = -1;
  };
  // Throws glossa::Error (without a place; the caller adds the label's) if nothing serves it.
  Resolved resolve(const std::string& name) const;

 private:
  const hmm::ModelSet& set_;
  const std::vector<hmm::HmmListEntry>* list_;
  const tree::TreeSet* trees_;
};

// Expected state durations 1/(1 - a_ii), in frames.
std::vector<double> expected_durations(const hmm::Transitions& t);
// `frames` shared in proportion to `weights` by largest remainders; every share at least 1
// when frames allows it.
std::vector<int> split_frames(int frames, const std::vector<double>& weights);

// hts_engine's state durations (HTS_sstream.c), rule for rule, so that a voice gives the same
// frames here and there. Default: each state its mean rounded, at least 1 frame. Specified: a
// span of `frame_length` frames (not yet rounded) shared as d_i = mu_i + rho sigma_i^2, rho =
// (target - sum mu) / sum sigma^2, each rounded and at least 1, then one frame at a time added
// to (or taken from) the state whose (d_i +- 1 - mu_i) / sigma_i^2 lies nearest rho until they
// sum to the target; a span shorter than its states gives each one frame. Returns the frames
// given.
int hts_default_durations(std::span<const double> mean, int* out);
int hts_specified_durations(std::span<const double> mean, std::span<const double> var, double frame_length, int* out);

// State-duration models and how to find a label's: by name, a tied list, or their own trees.
// rate: the speaking rate for untimed phones (hts_engine's -r): the sentence lasts sum(mu) /
// rate frames, each state d_i = mu_i + rho sigma_i^2 with the one rho that makes them sum to
// that, rounded by largest remainders over the sentence (so its total is exact).
struct DurationModels {
  const hmm::ModelSet* set = nullptr;
  const ModelResolver* resolver = nullptr;
  double rate = 1.0;
};

struct StateSpan {
  std::size_t label = 0;  // index of the label (phone) it belongs to
  int state = 2;          // HTK state number
  int pool = 0;           // pooled state in the model set
  int frames = 0;
};

// period: frame period in 100 ns. Throws glossa::Error naming `source` and the label.
std::vector<StateSpan> assign_states(const io::Labels& labels, const ModelResolver& resolver, const hmm::ModelSet& set, long long period,
                                     const std::string& source, const DurationModels& durations = {});

// The pdf sequence of the spans: windows x static_dim must be the set's vector size.
PdfSequence pdfs_of(const std::vector<StateSpan>& spans, const hmm::ModelSet& set, int windows);

}  // namespace glossa::gen
