// SPDX-License-Identifier: GPL-3.0-or-later
// Edinburgh Speech Tools track files (mngu0, MOCHA-TIMIT .ema), ASCII or binary.
//
// Header: "EST_File Track", then "Key value" lines (DataType ascii|binary, ByteOrder 01|10,
// NumFrames, NumChannels, Channel_<i> <name>, ...) up to "EST_Header_End". Each frame is
// time, break flag (0 = no data), then the channels; binary frames are float32.
// Without a header (the MOCHAtools ASCII copies) the same rows are read and the channels are
// named by index: "0", "1", ...
#pragma once

#include <string>
#include <string_view>

#include "glossa/io/track.h"

namespace glossa::io {

Track parse_est_track(std::string_view bytes, const std::string& name);
Track read_est_track(const std::string& path);

}  // namespace glossa::io
