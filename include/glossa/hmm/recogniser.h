// SPDX-License-Identifier: GPL-3.0-or-later
// HVite's recogniser (HRec): Viterbi token passing over a word network expanded by a
// dictionary into HMMs (recognition_network.h), with HVite's pruning and scores.
//
// Each frame, as HRec does it: tokens move inside every active model (a state whose best
// predecessor falls below the last frame's beam is not scored); the frame's best token sets
// the beam (-t) and the best word end the word-end beam (-v); then, in the network's order,
// models below the beam are dropped and tokens leave the models and the word ends: a word end
// adds the insertion penalty (-p) and its pronunciation's log probability (scaled by -r) and
// records the word, and an arc adds its log probability scaled by -s. The answer is the best
// token at the network's end after the last frame; each word's score is the log likelihood
// gained from the word before it to its end (acoustic, language model and penalty), as HVite
// writes it. With states or models, each word also keeps its alignment: the
// states and models it went through, with the scores HVite -f and -m write.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "glossa/hmm/dictionary.h"
#include "glossa/hmm/hvite_output.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/phone_contexts.h"
#include "glossa/hmm/recognition_network.h"
#include "glossa/hmm/training_data.h"
#include "glossa/hmm/word_lattice.h"
#include "glossa/hmm/word_network.h"
#include "glossa/io/htk_param.h"

namespace glossa::hmm {

struct RecogniserOptions {
  double beam = 0;                      // -t: log likelihood below the frame's best token (0: none)
  double beam_inc = 0, beam_limit = 0;  // -t f i l: when no token reaches the end, widen by i up to l
  double word_beam = 0;                 // -v: below the frame's best word end (0: none)
  int max_models = 0;                   // -u: at most this many active models (0: no limit)
  double penalty = 0;                   // -p: log insertion penalty per word
  double lm_scale = 1;                  // -s: grammar scale
  double pron_scale = 1;                // -r: pronunciation probability scale
  bool states = false;                  // -f: keep each word's state alignment
  bool models = false;                  // -m: keep each word's model alignment
  int tokens = 0;                       // -n: tokens per state, one per word history (N-best; 0 or 1: one)
};

// A stretch of a recognised word's alignment (HRec's LAlign): one emitting state of a model
// or, with state -1, a whole model.
struct AlignedSegment {
  std::string model;   // the model's name
  int state;           // HTK's state number (2 .. N-1), or -1: the model
  std::size_t frames;  // its duration
  double score;        // log likelihood gained over it, without the language model
};

struct RecognisedWord {
  std::string word;
  std::optional<std::string> output;     // what the dictionary says to write (nullopt: nothing)
  std::size_t start = 0, end = 0;        // frames [start, end)
  double score = 0;                      // log likelihood from the word before to its end
  double lm = 0;                         // of it, the scaled language model and the penalty
  std::vector<AlignedSegment> segments;  // with states or models: in time order (none: no phones)
};

struct Recognition {
  std::vector<RecognisedWord> words;   // every word of the best path, the null-output ones too
  double log_likelihood = 0;           // the best token's
  double lm = 0;                       // of it, the language model's (unscaled)
  double active = 0;                   // models active per frame, on average
  double beam = 0;                     // the beam that reached the end
  std::optional<WordLattice> lattice;  // with tokens > 1: the lattice of the word ends the tokens passed
};

class Recogniser {
 public:
  // Throws glossa::Error (`where` naming the network) for a network a recogniser cannot use
  // (check_recognition_network), a word the dictionary lacks, or a phone the list lacks (in
  // the contexts of the expansion: expand_network).
  Recogniser(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict, const std::string& where,
             ContextExpansion expansion = ContextExpansion::none, const PhoneContexts* contexts = nullptr);
  // nullopt if no token reaches the network's end, at any beam -t allows.
  std::optional<Recognition> recognise(const io::ParamFile& feats, const RecogniserOptions& o) const;
  std::size_t nodes() const { return net_.nodes.size(); }
  std::size_t links() const;

  using Link = RecognitionNetwork::Link;
  using Node = RecognitionNetwork::Node;

 private:
  std::optional<Recognition> pass(const io::ParamFile& feats, const RecogniserOptions& o, double beam) const;

  const ModelSet& set_;
  RecognitionNetwork net_;
  std::vector<int> tr0_;                    // word ends and tee models, in an order that follows their arcs
  std::vector<int> offset_;                 // a model node's first token slot
  std::vector<std::vector<double>> log_a_;  // each model's transitions, log
  HviteOutput output_;                      // each state's output probability, as HVite computes it
};

}  // namespace glossa::hmm
