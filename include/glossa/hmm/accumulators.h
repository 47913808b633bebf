// Sufficient statistics for re-estimating a model set: per pooled state the occupancy and the
// occupancy-weighted sums of x and x^2, per transition matrix the expected transition counts,
// per model the number of examples. Accumulators add up across utterances, threads and jobs
// (HERest's -p N writes them; -p 0 merges and updates).
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

struct StateAcc {
  double occ = 0;
  std::vector<double> sum, sq;  // vecsize each
};

struct Accumulators {
  std::vector<StateAcc> states;              // parallel to ModelSet::states
  std::vector<std::vector<double>> trans;    // parallel to ModelSet::transitions, n x n
  std::vector<double> examples;              // parallel to ModelSet::models
  double log_likelihood = 0;
  long long frames = 0;
  long long utterances = 0;
  long long failed = 0;

  explicit Accumulators(const ModelSet& set);
  Accumulators() = default;
  // Throws glossa::Error if the shapes differ.
  void add(const Accumulators& other);
};

// Binary accumulator files (native byte order, a shape header checked on read).
void write_accumulators(const std::string& path, const Accumulators& acc);  // atomic
Accumulators read_accumulators(const std::string& path, const ModelSet& set);

}  // namespace glossa::hmm
