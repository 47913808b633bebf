// SPDX-License-Identifier: GPL-3.0-or-later
// Sufficient statistics for re-estimating a model set: per pooled state the occupancy and the
// occupancy-weighted sums of x and x^2, per transition matrix the expected transition counts,
// per model the number of examples. Accumulators add up across utterances, threads and jobs
// (HERest's -p N writes them; -p 0 merges and updates).
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

// Kept flat (a few large arrays rather than two small vectors per state): an accumulator of
// a triphone system is then a handful of allocations that go back to the system when freed.
struct Accumulators {
  std::size_t dim = 0;                     // vector size
  std::vector<double> occ;                 // per pooled state (parallel to ModelSet::states)
  std::vector<double> sum, sq;             // state s, dimension d at s * dim + d
  std::vector<std::vector<double>> trans;  // parallel to ModelSet::transitions, n x n
  std::vector<double> examples;            // parallel to ModelSet::models
  double log_likelihood = 0;
  long long frames = 0;
  long long utterances = 0;
  long long failed = 0;

  explicit Accumulators(const ModelSet& set);
  Accumulators() = default;
  std::size_t states() const { return occ.size(); }
  double* sum_of(std::size_t s) { return sum.data() + s * dim; }
  double* sq_of(std::size_t s) { return sq.data() + s * dim; }
  const double* sum_of(std::size_t s) const { return sum.data() + s * dim; }
  const double* sq_of(std::size_t s) const { return sq.data() + s * dim; }
  // Throws glossa::Error if the shapes differ.
  void add(const Accumulators& other);
  void clear();  // all sums back to zero, shapes kept
};

// Binary accumulator files (native byte order, a shape header checked on read).
void write_accumulators(const std::string& path, const Accumulators& acc);  // atomic
// Several chunks' accumulators, one after the other, in order (hmmrest -p N --chunk-size).
void write_accumulators(const std::string& path, const std::vector<const Accumulators*>& chunks);
// A file of one chunk; read_accumulator_chunks reads every chunk of a file, in order.
Accumulators read_accumulators(const std::string& path, const ModelSet& set);
std::vector<Accumulators> read_accumulator_chunks(const std::string& path, const ModelSet& set);

}  // namespace glossa::hmm
