// SPDX-License-Identifier: GPL-3.0-or-later
// Initial estimates for HMMs.
//
// segmental_kmeans — HInit: a phone's segments are cut uniformly among the emitting states
// (means and variances; the prototype's transitions stay for the first alignment), then
// re-aligned by Viterbi and re-estimated — means, variances, transitions — until the average
// log likelihood per segment changes by less than -e as HInit decides it (convergence.h; the
// converged pass updates nothing, as in HInit) or max_iterations pass. Segments shorter than the
// model's emitting states are skipped. The variance floor is the set's varFloor1 if it has
// one, else min_variance (HTK's SetVFloor).
//
// flat_start — HCompV: every state of every model gets the global mean and variance of the
// data, and the set gets a ~v "varFloor1" macro at floor_fraction times the global variance.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/convergence.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/segments.h"

namespace glossa::hmm {

struct InitOptions {
  int max_iterations = 20;  // HInit -i
  Convergence convergence;  // HInit -e
  int min_examples = 3;     // HInit -m
  double min_variance = 0;  // -v, when the set has no varFloor1
};

struct InitReport {
  int iterations = 0;  // Viterbi passes
  int updates = 0;     // re-estimations: the passes before the one that converged, or all of them
  double log_likelihood_per_frame = 0;
  long long frames = 0;
  int segments = 0;
  std::vector<double> history;        // log likelihood per frame of each Viterbi pass
  std::vector<double> per_segment;    // its average log likelihood per segment, as HInit prints it
  std::vector<std::string> warnings;  // skipped segments
};

// Re-estimates model `model` (its states and transitions must be its own). Segments too short
// for the model are skipped with a warning; fewer than min_examples usable ones is an error.
InitReport segmental_kmeans(ModelSet& set, int model, const std::vector<Segment>& segments, const InitOptions& options);

struct GlobalStats {
  std::vector<double> mean, var;
  long long frames = 0;
};

GlobalStats global_stats(const std::vector<const io::ParamFile*>& data);
void flat_start(ModelSet& set, const GlobalStats& stats, double floor_fraction);

}  // namespace glossa::hmm
