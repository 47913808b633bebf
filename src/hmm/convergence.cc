// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/convergence.h"

#include <cmath>

namespace glossa::hmm {

void ConvergenceTest::add_segment(double log_likelihood) {
  sum_ += log_likelihood;
  // HInit's newP += ViterbiAlign(...), HRest's newP += segProb: float += float
  sum_float_ += static_cast<float>(log_likelihood);
}

bool ConvergenceTest::end_pass(long long segments, double per_frame) {
  double average, change;
  if (c_.exact) {
    average = sum_ / static_cast<double>(segments);
    change = average - average_;
  } else {
    // newP /= numSegs; delta = newP - oldP, all in float
    const float a = sum_float_ / static_cast<float>(segments);
    average = a;
    change = static_cast<float>(a - static_cast<float>(average_));
  }
  bool converged = false;
  if (passes_ > 0)
    converged = c_.relative_epsilon > 0 ? std::abs(per_frame - per_frame_) <= c_.relative_epsilon * std::abs(per_frame_)
                                        : std::abs(change) < (c_.exact ? c_.epsilon : static_cast<double>(static_cast<float>(c_.epsilon)));
  average_ = average;
  per_frame_ = per_frame;
  ++passes_;
  sum_ = 0;
  sum_float_ = 0;
  return converged;
}

}  // namespace glossa::hmm
