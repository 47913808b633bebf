// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/track_format.h"

#include "glossa/io/est_track.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/mview_track.h"
#include "glossa/io/raw_float.h"
#include "glossa/io/table_track.h"
#include "glossa/io/txy_track.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

TrackFormat track_format_from_name(const std::string& name) {
  const std::string n = lower(name);
  if (n == "est") return TrackFormat::est;
  if (n == "txy") return TrackFormat::txy;
  if (n == "csv") return TrackFormat::csv;
  if (n == "tsv") return TrackFormat::tsv;
  if (n == "mat") return TrackFormat::mat;
  if (n == "htk") return TrackFormat::htk;
  if (n == "raw") return TrackFormat::raw;
  throw Error("unknown track format '" + name + "' (est, txy, csv, tsv, mat, htk, raw)");
}

TrackFormat track_format_from_path(const std::string& path) {
  const std::string e = extension_of(path);
  if (e == "ema" || e == "est") return TrackFormat::est;
  if (e == "txy") return TrackFormat::txy;
  if (e == "csv") return TrackFormat::csv;
  if (e == "tsv" || e == "txt") return TrackFormat::tsv;
  if (e == "mat") return TrackFormat::mat;
  if (e == "htk" || e == "user" || e == "feat" || e == "cmp") return TrackFormat::htk;
  if (e == "raw" || e == "f32" || e == "float") return TrackFormat::raw;
  throw Error(path, "", "cannot tell the track format from the extension '." + e + "'; use --format");
}

const char* track_format_name(TrackFormat f) {
  switch (f) {
    case TrackFormat::est: return "est";
    case TrackFormat::txy: return "txy";
    case TrackFormat::csv: return "csv";
    case TrackFormat::tsv: return "tsv";
    case TrackFormat::mat: return "mat";
    case TrackFormat::htk: return "htk";
    case TrackFormat::raw: return "raw";
  }
  return "?";
}

Track read_track(const std::string& path, TrackFormat format, const TrackReadOptions& options) {
  Track track;
  switch (format) {
    case TrackFormat::est: track = read_est_track(path); break;
    case TrackFormat::txy: track = read_txy_track(path); break;
    case TrackFormat::csv: track = read_table_track(path, ',', options.source_rate); break;
    case TrackFormat::tsv: track = read_table_track(path, '\t', options.source_rate); break;
    case TrackFormat::mat: track = read_mview_track(path); break;
    case TrackFormat::htk: {
      ParamFile p = read_param_file(path, {options.htk_order});
      track.rate = p.rate_hz();
      for (int c = 0; c < p.dim; ++c) track.names.push_back(std::to_string(c));
      track.data.assign(p.data.begin(), p.data.end());
      break;
    }
    case TrackFormat::raw: {
      if (options.raw_channels <= 0) throw Error(path, "", "raw input needs the number of channels (--dim)");
      if (!(options.source_rate > 0)) throw Error(path, "", "raw input needs the sample rate (--source-rate)");
      auto v = read_raw_floats(path, options.raw_channels);
      if (v.empty()) throw Error(path, at_byte(0), "empty stream, expected float32 frames");
      for (int c = 0; c < options.raw_channels; ++c) track.names.push_back(std::to_string(c));
      track.data.assign(v.begin(), v.end());
      break;
    }
  }
  if (options.source_rate > 0) track.rate = options.source_rate;
  if (track.frames() == 0) throw Error(path, "", "no frames");
  return track;
}

}  // namespace glossa::io
