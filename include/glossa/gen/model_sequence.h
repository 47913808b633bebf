// From a label sequence to the per-frame Gaussians that mlpg solves for.
//
// Each label names a model: directly in the MMF, through a tied HMM list (logical ->
// physical), or through decision trees (a leaf per state, the transitions of a model with
// the same centre phone), in that order. State durations come from a state-level label
// (HSMMAlign's "name[k]" lines), else from the phone's own duration shared among its states in
// proportion to their expected durations 1/(1 - a_ii) (largest remainders, so the phone keeps
// its frame count), else the expected durations alone.
#pragma once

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

struct StateSpan {
  std::size_t label = 0;  // index of the label (phone) it belongs to
  int state = 2;          // HTK state number
  int pool = 0;           // pooled state in the model set
  int frames = 0;
};

// period: frame period in 100 ns. Throws glossa::Error naming `source` and the label.
std::vector<StateSpan> assign_states(const io::Labels& labels, const ModelResolver& resolver, const hmm::ModelSet& set,
                                     long long period, const std::string& source);

// The pdf sequence of the spans: windows x static_dim must be the set's vector size.
PdfSequence pdfs_of(const std::vector<StateSpan>& spans, const hmm::ModelSet& set, int windows);

}  // namespace glossa::gen
