// SPDX-License-Identifier: GPL-3.0-or-later
// Maximum-likelihood update of a model set from accumulated statistics, with HTK's safeguards:
// variance floors (the ~v "varFloor<stream>" macros and/or an absolute floor, -v), a mixture
// weight floor (-w) applied as HERest's FloorMixes applies it, a transition floor,
// a minimum number of examples per model (-m) and a minimum state occupancy. Whatever has too
// little data keeps its previous parameters, and the report says so.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

struct UpdateOptions {
  bool means = true, variances = true, transitions = true;  // HERest's -u m v t
  bool weights = true;                                      // and w: mixture weights
  double weight_floor = 0;                                  // HERest's -w f: f x 1e-5; weights below it are raised to it
  double min_variance = 0;                                  // -v: the floor where the set has no varFloor1 macro (HTK)
  double trans_floor = 0;                                   // non-zero transition probabilities are kept at least this
  int min_examples = 3;                                     // -m: models with fewer examples are not updated
  double min_occupancy = 0;                                 // states with less occupancy keep their parameters
};

struct UpdateReport {
  int states_updated = 0;
  int floored = 0;                // variance components raised to a floor
  std::vector<std::string> kept;  // one line per model or state left as it was
};

UpdateReport update_models(ModelSet& set, const Accumulators& acc, const UpdateOptions& options);

}  // namespace glossa::hmm
