// SPDX-License-Identifier: GPL-3.0-or-later
// Viterbi forced alignment (HVite -a): the best state path through a fixed sequence of models.
//
// The sequence is a chain of model instances; an instance marked optional (an sp the aligner
// may insert between syllables) and a tee model (a_{1,N} > 0, HTK's sp) can be passed over.
// Frame-synchronous token passing in the log domain with a beam (-t): states more than
// `beam` below the frame's best are dropped. Every instance that is not skipped gets at least
// one frame per emitting state.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/io/htk_param.h"

namespace glossa::hmm {

struct AlignItem {
  int model = -1;         // index into ModelSet::models
  std::string name;       // the label to write (the logical name)
  bool optional = false;  // may be skipped at no cost
};

struct AlignedState {
  std::size_t first = 0, last = 0;  // frames [first, last)
  double log_likelihood = 0;        // of those frames in this state
};

struct AlignedItem {
  std::size_t item = 0;             // index into the input sequence
  std::size_t first = 0, last = 0;  // frames
  double log_likelihood = 0;
  std::vector<AlignedState> states;  // one per emitting state, in order
};

struct Alignment {
  std::vector<AlignedItem> items;  // the instances the best path goes through, in order
  double log_likelihood = 0;
};

// Throws glossa::Error naming `name` when no path fits (too few frames for the sequence, or
// everything pruned away: try a wider beam).
Alignment viterbi_align(const ModelSet& set, const std::vector<AlignItem>& sequence, const io::ParamFile& feats, double beam,
                        const std::string& name);

}  // namespace glossa::hmm
