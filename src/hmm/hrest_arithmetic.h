// SPDX-License-Identifier: GPL-3.0-or-later
// HRest's isolated re-estimation in HRest's own arithmetic (HRest.c): the model in floats with
// log transitions and HTK's log zero, output probabilities in float, alpha and beta in double
// with HTK's log-add, each segment's probability rounded to float before the occupancies are
// taken from it, and accumulators and updates in float. The model enters as HTK's programs hand
// models to each other: every value as HTK writes it (%e, 7 significant digits) and reads it
// back into a float, the file's gConst included. Only then does a default run stop at HRest's
// pass: the change HRest tests against -e is a few float roundings of the average.
#pragma once

#include <vector>

#include "glossa/hmm/reestimate.h"

namespace glossa::hmm {

// `usable`: the segments with at least a frame per emitting state.
IsolatedReport hrest_reestimate(ModelSet& set, int model, const std::vector<Segment>& usable, const UpdateOptions& update,
                                int max_iterations, const Convergence& convergence);

}  // namespace glossa::hmm
