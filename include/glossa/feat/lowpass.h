// SPDX-License-Identifier: GPL-3.0-or-later
// Zero-phase low-pass smoothing: a 2nd-order Butterworth section run forwards and backwards
// (4th-order magnitude, no delay), with the ends extended by odd reflection so they do not
// droop. Cut-off in Hz, below the Nyquist frequency of the track.
#pragma once

#include "glossa/io/track.h"

namespace glossa::feat {

void lowpass_zero_phase(io::Track& track, double cutoff_hz);

}  // namespace glossa::feat
