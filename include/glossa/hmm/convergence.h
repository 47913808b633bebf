// SPDX-License-Identifier: GPL-3.0-or-later
// When HInit and HRest stop: each pass's average log likelihood per segment, against the
// pass before, changes by less than epsilon (-e). HTK sums the segments' log likelihoods in
// single precision (a float LogFloat, each segment's value rounded to float), and that sum's
// rounding is as large as the default -e, so it decides at which pass a default run stops;
// `exact` sums in double precision instead. relative_epsilon > 0 stops instead when the log
// likelihood per frame changes by less than that fraction of itself. The first pass never
// converges.
#pragma once

namespace glossa::hmm {

struct Convergence {
  double epsilon = 1e-4;        // -e
  double relative_epsilon = 0;  // > 0: relative change of the log likelihood per frame instead
  bool exact = false;           // double-precision sum (glossa's), not HTK's float
};

class ConvergenceTest {
 public:
  explicit ConvergenceTest(const Convergence& c) : c_(c) {}

  void add_segment(double log_likelihood);
  // Ends a pass over `segments` segments (HInit: all it aligned; HRest: those used) with this
  // log likelihood per frame; true if it has converged. Starts the next pass.
  bool end_pass(long long segments, double log_likelihood_per_frame);
  // The last pass's average log likelihood per segment (as HTK prints it).
  double average() const { return average_; }

 private:
  Convergence c_;
  int passes_ = 0;
  double sum_ = 0;
  float sum_float_ = 0;
  double average_ = 0, per_frame_ = 0;
};

}  // namespace glossa::hmm
