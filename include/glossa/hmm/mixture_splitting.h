// SPDX-License-Identifier: GPL-3.0-or-later
// HHEd's MU: more Gaussians per stream by splitting the heaviest, in HTK's single precision.
//
// Each split halves a component's weight and puts a copy of it at the end of the stream; the
// original's mean moves by +0.2 standard deviations in every dimension and the copy's by -0.2.
// The component split next is the one of the highest weight less the number of times it was
// split in this command; one whose gConst lies more than 4 standard deviations below the set's
// mean gConst is passed over while any other is left. Components of weight at most 1e-5 (HTK's
// MINMIX: defunct) are replaced by splits first.
#pragma once

#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

struct StreamRef {
  int state = 0;   // pool index
  int stream = 0;  // 0-based
};

struct MixUpResult {
  int before = 0, after = 0;  // components over the streams split
  int restored = 0;           // defunct components replaced
};

// Grows each listed stream to `target` components (to its count plus `target` with
// `increment`), as HHEd's MU does; a stream that already has as many is left alone.
MixUpResult mix_up(ModelSet& set, const std::vector<StreamRef>& streams, int target, bool increment);

}  // namespace glossa::hmm
