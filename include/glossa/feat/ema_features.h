// SPDX-License-Identifier: GPL-3.0-or-later
// EMA recordings to articulatory features: what ema2feat does to one file. The steps: pick
// and scale the six channels T1x T1y T2x T2y T3x T3y (channel_map.h) -> bridge short gaps ->
// resample to the output rate -> optional zero-phase low-pass -> (normalisation, normalise.h,
// is the caller's: it needs statistics over many files) -> windows: statics, deltas and
// delta-deltas (eq. 1-3).
//
//   feat::EmaFeatures conv({.corpus = "mocha"});
//   io::ParamFile f = conv.features(conv.statics("fsew0_001.ema"));  // USER_D_A, 18 a frame, 200 Hz
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "glossa/feat/channel_map.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/track.h"
#include "glossa/io/track_format.h"
#include "glossa/io/window.h"

namespace glossa::feat {

struct EmaFeatureOptions {
  std::string format;                   // est txy csv tsv mat htk raw (empty: from the file's extension)
  std::string corpus;                   // a preset: mocha xrmb haskins glossa (channel_map.h)
  std::string channels;                 // six source channels (names or indices; overrides the preset's)
  std::optional<double> scale;          // to mm (overrides the preset's)
  bool flip_x = false, flip_y = false;  // toggle the preset's flips
  io::TrackReadOptions read;            // raw input's channels, a rate override, HTK byte order
  double rate = 200;                    // output frames per second
  double max_gap = 0.05;                // longest run of missing samples bridged, seconds
  double lowpass = 0;                   // zero-phase low-pass cut-off, Hz (0: none)
  std::vector<io::Window> windows;      // static first (empty: eq. 1-2)
};

class EmaFeatures {
 public:
  // Throws glossa::Error for an unknown preset or channel list, or when neither names the
  // channels.
  explicit EmaFeatures(EmaFeatureOptions options);

  // The six statics at the output rate (mm), from a file, or from a track already in memory
  // (its channels named or numbered as the options say; `source` names it in errors).
  io::Track statics(const std::string& path) const;
  io::Track statics(const io::Track& track, const std::string& source) const;

  // Statics, then each window's block: an HTK parameter file at the statics' rate (USER, with
  // _D and _A for two and three windows; plain USER for more).
  io::ParamFile features(const io::Track& statics) const;

  const std::vector<io::Window>& windows() const { return options_.windows; }
  const EmaFeatureOptions& options() const { return options_; }

 private:
  EmaFeatureOptions options_;
  ChannelMap map_;
};

}  // namespace glossa::feat
