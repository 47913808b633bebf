// SPDX-License-Identifier: GPL-3.0-or-later
// HVite's transcription of a recognition, as its label file holds it: the words with their
// times and scores or, with -f and -m, the states and models each word went through (the word
// and its language model score, and the model and its score, as auxiliary labels on the first
// line of each), formatted by -o as HVite formats it.
//
// The levels follow HRec's TranscriptionFromLattice: a state alignment gives one line per
// state ("model[k]", or "sk" with -m too), a model alignment one line per model; if a word of
// the path has no phones (HBuild's !ENTER and !EXIT), there is no alignment to give, and the
// words are written as without -f and -m. The -o letters are HVite's:
//   N  each score divided by its frames (the model's too, not the language model's)
//   C  times at the frames' centres      S  no scores      T  no times
//   W  no word names (with -f or -m)     M  no model names (with -f and -m)
//   X  triphone contexts stripped from every name (a-b+c is b)
#pragma once

#include <string>

#include "glossa/hmm/recogniser.h"

namespace glossa::hmm {

struct TranscriptionOptions {
  bool states = false;  // -f (the recognition kept its states)
  bool models = false;  // -m (the recognition kept its models)
  std::string format;   // -o
};

// The letter of `format` that HVite's -o does not take, or 0.
char unknown_output_option(const std::string& format);

// The label file's text (lines of "start end name score aux..." as HLabel writes them), times
// in 100 ns from frames of sample_period.
std::string recognition_labels(const Recognition& r, long long sample_period, const TranscriptionOptions& o);

}  // namespace glossa::hmm
