// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/ema_features.h"

#include <cmath>

#include "glossa/feat/delta.h"
#include "glossa/feat/gap_fill.h"
#include "glossa/feat/lowpass.h"
#include "glossa/feat/resample.h"
#include "glossa/util/error.h"

namespace glossa::feat {

EmaFeatures::EmaFeatures(EmaFeatureOptions o) : options_(std::move(o)) {
  if (!options_.corpus.empty()) {
    const auto& p = find_corpus_preset(options_.corpus);
    map_.sources = parse_channel_list(p.channels);
    map_.scale = p.scale;
    map_.flip_x = p.flip_x;
    map_.flip_y = p.flip_y;
  }
  if (!options_.channels.empty()) map_.sources = parse_channel_list(options_.channels);
  if (map_.sources.empty()) throw Error("the channels are not named: give a corpus preset or a channel list");
  if (options_.scale) map_.scale = *options_.scale;
  map_.flip_x = map_.flip_x != options_.flip_x;  // an explicit flip toggles the preset's
  map_.flip_y = map_.flip_y != options_.flip_y;
  if (!(options_.rate > 0)) throw Error("the output rate must be positive");
  if (options_.windows.empty()) options_.windows = io::default_windows();
}

io::Track EmaFeatures::statics(const std::string& path) const {
  const io::TrackFormat fmt = options_.format.empty() ? io::track_format_from_path(path) : io::track_format_from_name(options_.format);
  return statics(io::read_track(path, fmt, options_.read), path);
}

io::Track EmaFeatures::statics(const io::Track& in, const std::string& source) const {
  io::Track track = map_channels(in, map_, source);
  fill_gaps(track, options_.max_gap, source);
  if (!same_rate(track.rate, options_.rate)) track = resample(track, options_.rate);
  if (options_.lowpass > 0) {
    try {
      lowpass_zero_phase(track, options_.lowpass);
    } catch (const Error& e) {
      throw Error(source, "", e.what());
    }
  }
  return track;
}

io::ParamFile EmaFeatures::features(const io::Track& statics) const {
  std::vector<float> x(statics.data.begin(), statics.data.end());
  io::ParamFile p;
  p.sample_period = static_cast<std::int32_t>(std::lround(1e7 / options_.rate));
  // HTK has names for up to two dynamic blocks; more windows are plain USER.
  const std::size_t w = options_.windows.size();
  p.kind = io::ParamKind{static_cast<std::uint16_t>(io::BaseKind::user)};
  if (w == 2) p.kind = p.kind.with(io::qual::D);
  if (w == 3) p.kind = p.kind.with(io::qual::D).with(io::qual::A);
  p.dim = static_cast<int>(statics.channels() * w);
  p.data = apply_windows(x, static_cast<int>(statics.channels()), options_.windows);
  return p;
}

}  // namespace glossa::feat
