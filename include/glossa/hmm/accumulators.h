// SPDX-License-Identifier: GPL-3.0-or-later
// Sufficient statistics for re-estimating a model set: per pooled state the occupancy, per
// Gaussian (mixture component) its occupancy and the occupancy-weighted sums of x and x^2 over
// its dimensions, per transition matrix the expected transition counts, per model the number of
// examples. With one Gaussian per state the Gaussians are the states, and their occupancy the
// state's. Accumulators add up across utterances, threads and jobs
// (HERest's -p N writes them; -p 0 merges and updates).
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

// Kept flat (a few large arrays rather than two small vectors per state): an accumulator of
// a triphone system is then a handful of allocations that go back to the system when freed.
struct Accumulators {
  std::size_t dim = 0;      // vector size
  std::vector<double> occ;  // per pooled state (parallel to ModelSet::states)
  // The Gaussians of state s are [first[s], first[s + 1]), stream by stream; Gaussian g's sums
  // are sum[at[g] .. at[g + 1]). One Gaussian per state: g = s and at[g] = s * dim.
  std::vector<std::size_t> first, at;
  std::vector<double> gaussian_occ;  // per Gaussian; empty with one Gaussian per state (occ is it)
  std::vector<double> sum, sq;
  std::vector<std::vector<double>> trans;  // parallel to ModelSet::transitions, n x n
  std::vector<double> examples;            // parallel to ModelSet::models
  double log_likelihood = 0;
  long long frames = 0;
  long long utterances = 0;
  long long failed = 0;

  explicit Accumulators(const ModelSet& set);
  Accumulators() = default;
  std::size_t states() const { return occ.size(); }
  bool single_gaussians() const { return gaussian_occ.empty(); }
  // a state's first (with one Gaussian per state, its only) Gaussian's sums
  double* sum_of(std::size_t s) { return sum.data() + at[first[s]]; }
  double* sq_of(std::size_t s) { return sq.data() + at[first[s]]; }
  const double* sum_of(std::size_t s) const { return sum.data() + at[first[s]]; }
  const double* sq_of(std::size_t s) const { return sq.data() + at[first[s]]; }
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
