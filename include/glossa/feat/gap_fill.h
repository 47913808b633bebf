// SPDX-License-Identifier: GPL-3.0-or-later
// Missing samples (NaN): short gaps are bridged by linear interpolation, gaps at either end
// by holding the nearest real sample; a gap longer than max_gap seconds is an error naming
// the channel and its time span.
#pragma once

#include <string>

#include "glossa/io/track.h"

namespace glossa::feat {

// Returns the number of samples filled. Throws glossa::Error (file, channel, span) on a gap
// longer than max_gap_seconds or a channel with no real sample at all.
std::size_t fill_gaps(io::Track& track, double max_gap_seconds, const std::string& name);

}  // namespace glossa::feat
