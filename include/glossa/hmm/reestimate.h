// SPDX-License-Identifier: GPL-3.0-or-later
// Baum-Welch re-estimation drivers.
//
// accumulate_embedded — HERest: statistics over whole utterances from their label sequences,
// in eight contiguous chunks accumulated by the threads and merged in order (so the result
// depends neither on scheduling nor on the number of threads; more than eight threads idle). An utterance with no path within the beam is
// retried with a wider beam (HERest's -t f i l) and skipped with a warning if none works.
//
// isolated_reestimate — HRest: one model re-estimated on its own segments (those with at least
// a frame per emitting state) until the average log likelihood per segment changes by less
// than -e as HRest decides it (convergence.h), or max_iterations pass.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/convergence.h"
#include "glossa/hmm/forward_backward.h"
#include "glossa/hmm/model_update.h"
#include "glossa/hmm/segments.h"
#include "glossa/hmm/training_data.h"

namespace glossa::hmm {

struct Beam {
  double width = 0;                    // log units; 0 = no pruning
  double inc = 0;                      // widen by this on failure ...
  double limit = 0;                    // ... up to this
  BeamKind kind = BeamKind::backward;  // HERest's, or glossa's forward beam (forward_backward.h)
};

// per_utterance, if given, receives each utterance's log likelihood (NaN if skipped).
Accumulators accumulate_embedded(const ModelSet& set, const std::vector<Utterance>& data, const Beam& beam, int threads,
                                 std::vector<std::string>& warnings, std::vector<double>* per_utterance = nullptr);
// The same with chunks of chunk_size utterances (0: the eight chunks above); keep_chunks returns
// each chunk's accumulators in order instead of their sum (what a -p job writes, so that the
// merge sums the chunks of all jobs in the order one job would: the same bytes).
std::vector<Accumulators> accumulate_embedded_chunks(const ModelSet& set, const std::vector<Utterance>& data, const Beam& beam, int threads,
                                                     std::size_t chunk_size, bool keep_chunks, std::vector<std::string>& warnings,
                                                     std::vector<double>* per_utterance = nullptr);

struct IsolatedReport {
  int iterations = 0;  // each one an update, the one that converged too (HRest's)
  bool converged = false;
  double log_likelihood_per_frame = 0;
  long long frames = 0;
  std::vector<double> history;      // log likelihood per frame after each iteration
  std::vector<double> per_segment;  // its average log likelihood per segment, as HRest prints it
  std::vector<std::string> warnings;
};

IsolatedReport isolated_reestimate(ModelSet& set, int model, const std::vector<Segment>& segments, const UpdateOptions& update,
                                   int max_iterations, const Convergence& convergence, const Beam& beam);

}  // namespace glossa::hmm
