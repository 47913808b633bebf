// SPDX-License-Identifier: GPL-3.0-or-later
// Baum-Welch statistics for an utterance aligned to a sequence of models (HERest's embedded
// re-estimation; with a one-model sequence, HRest's isolated re-estimation).
//
// The models are joined through their non-emitting states: model q's exit leads to model
// q+1's entry in no time, and a model with a_{1,N} > 0 (a "tee" model such as sp) can be
// skipped. Probabilities are kept per frame as scaled values with the log scale aside, so
// long utterances neither underflow nor pay for log-add; the beam (HERest's -t) drops states
// whose forward probability falls below the frame's best by more than `beam` in log units.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/htk_param.h"

namespace glossa::hmm {

class ForwardBackward {
 public:
  explicit ForwardBackward(const ModelSet& set);

  // Adds the statistics of frames [first, last) aligned to `models` (indices into the set)
  // to acc and returns the log likelihood; nullopt (acc untouched) if no path survives.
  // beam <= 0: no pruning.
  std::optional<double> accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last, const std::vector<int>& models,
                                   double beam, Accumulators& acc) const;
  // The same, and every occupancy it adds is also handed to `observe` (frame index in the
  // file, pooled state, occupancy): statistics of other features along the same posteriors.
  using OccupancyObserver = std::function<void(std::size_t frame, int state, double occupancy)>;
  std::optional<double> accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last, const std::vector<int>& models,
                                   double beam, Accumulators& acc, const OccupancyObserver& observe) const;

 private:
  const ModelSet& set_;
  std::vector<double> gconst_;
  std::vector<std::vector<double>> inv_var_;
};

}  // namespace glossa::hmm
