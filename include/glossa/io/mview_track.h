// SPDX-License-Identifier: GPL-3.0-or-later
// Haskins/MVIEW MATLAB files (.mat, v5/v7.3 through matio).
//
// The file holds one struct array; each element is a signal with NAME, SRATE and SIGNAL
// (frames x columns). Sensor signals (2 or more columns) at a common rate and length become
// channels NAME_x, NAME_y, NAME_z (further columns NAME_c4, NAME_c5, ...); the audio signal
// and anything at another rate are left out.
#pragma once

#include <string>

#include "glossa/io/track.h"

namespace glossa::io {

Track read_mview_track(const std::string& path);

}  // namespace glossa::io
