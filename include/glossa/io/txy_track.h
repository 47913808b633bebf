// SPDX-License-Identifier: GPL-3.0-or-later
// University of Wisconsin X-ray Microbeam (XRMB) ".txy" text tracks.
//
// One row per frame: time in microseconds, then x and y of 8 pellets in micrometres, in the
// XRMB order UL, LL, T1, T2, T3, T4, MI, MM. 1000000 marks a missing value (read as NaN).
// Channels are named UL_x, UL_y, ..., MM_y.
#pragma once

#include <string>
#include <string_view>

#include "glossa/io/track.h"

namespace glossa::io {

Track parse_txy_track(std::string_view text, const std::string& name);
Track read_txy_track(const std::string& path);

}  // namespace glossa::io
