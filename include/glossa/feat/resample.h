// SPDX-License-Identifier: GPL-3.0-or-later
// Sample-rate conversion of tracks with libsamplerate's best sinc converter (anti-aliased).
//
// T input frames at rate r_in become round(T * r_out / r_in) frames at r_out; output frame k
// is the signal at time k / r_out. Each channel's straight line from its first to its last
// sample is taken out before filtering and put back after, so the edges do not ring against
// the converter's implicit zeros.
#pragma once

#include "glossa/io/track.h"

namespace glossa::feat {

// Returns the track unchanged when the rates agree to 1e-9. Throws glossa::Error on failure.
io::Track resample(const io::Track& in, double out_rate);

// Rates equal to 1e-9 relative: no conversion needed.
bool same_rate(double a, double b);

std::size_t resampled_length(std::size_t frames, double in_rate, double out_rate);

}  // namespace glossa::feat
