// SPDX-License-Identifier: GPL-3.0-or-later
// State-duration models, as HTS keeps them: per model one Gaussian of each emitting state's
// duration in frames, estimated from state-level alignments of the training data (hmmalign -f,
// HSMMAlign). They are written as an MMF whose models have one emitting state with a
// vector of N durations (N = the model's emitting states), so hhed-cluster clusters them with
// trees of their own (TB on state 2) and AU gives unseen contexts durations too.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/hmm/training_data.h"
#include "glossa/io/label.h"

namespace glossa::hmm {

struct DurationCounts {
  double examples = 0;
  std::vector<double> sum, sum_sq;  // per emitting state, frames
};

using DurationTable = std::map<std::string, DurationCounts>;

// Adds one state-level transcription: lines "start end model[k]" (the first state of a phone
// may carry the model name as its auxiliary label, as hmmalign -f writes). A phone is a run of
// lines of one model with rising k; a state it skips counts 0 frames. Times become frames at
// `period` (100 ns) as HTK rounds them. Throws glossa::Error naming `source` and the line.
void add_state_durations(const io::Labels& states, long long period, DurationTable& table, const std::string& source);

// Aligns each labelled phone of the utterance to its own model inside the phone's frames
// (Viterbi; the phone boundaries are the labels', as generation from timed labels has them)
// and adds its state durations under the label's name. A phone with fewer frames than its
// model's states is passed over; returns how many were.
std::size_t add_aligned_durations(const ModelSet& set, const Utterance& u, DurationTable& table);

// One model per entry: <NUMSTATES> 3, its state's mean and variance the duration mean and
// variance of each emitting state (variances floored at var_floor frames^2), kind USER.
ModelSet duration_models(const DurationTable& table, double var_floor = 0.01);

// HERest's statistics file for the duration models (index "name" examples occupancy), the
// occupancy being the number of examples: what HHEd's RO and TB read.
void write_duration_stats(const std::string& path, const DurationTable& table);

}  // namespace glossa::hmm
