// SPDX-License-Identifier: GPL-3.0-or-later
// Reading an EMA track in any supported format, chosen by name or by the file's extension.
//
//   est   EST track, ASCII or binary (.ema, .est; MOCHA-TIMIT, mngu0)
//   txy   XRMB text (.txy)
//   csv   comma-separated with a header row (.csv)
//   tsv   tab-separated with a header row (.tsv, .txt)
//   mat   Haskins/MVIEW MATLAB (.mat)
//   htk   HTK parameter file (.htk, .user, .feat); channels named by index
//   raw   float32, native order; needs the number of channels and the rate
#pragma once

#include <string>

#include "glossa/io/byte_order.h"
#include "glossa/io/track.h"

namespace glossa::io {

enum class TrackFormat { est, txy, csv, tsv, mat, htk, raw };

struct TrackReadOptions {
  int raw_channels = 0;    // raw: values per frame
  double source_rate = 0;  // raw, tables without time: frames per second; > 0 overrides the file
  ByteOrder htk_order = ByteOrder::big;
};

// Throws glossa::Error for an unknown name.
TrackFormat track_format_from_name(const std::string& name);
// Throws glossa::Error naming the file if the extension is not one of the above.
TrackFormat track_format_from_path(const std::string& path);
const char* track_format_name(TrackFormat f);

Track read_track(const std::string& path, TrackFormat format, const TrackReadOptions& options = {});

}  // namespace glossa::io
