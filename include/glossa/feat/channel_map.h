// SPDX-License-Identifier: GPL-3.0-or-later
// From a recording's channels to the paper's six: T1x T1y T2x T2y T3x T3y in the glossa frame
// (millimetres, x anterior +, y up +).
//
// Each of the six sources is a channel name or a 0-based index; "a|b" tries a, then b, so
// one list serves files with and without channel names. value_mm = scale * value, then the
// x channels are negated with flip_x and the y channels with flip_y.
#pragma once

#include <string>
#include <vector>

#include "glossa/io/track.h"

namespace glossa::feat {

struct ChannelMap {
  std::vector<std::string> sources;  // 6 entries
  double scale = 1.0;
  bool flip_x = false;
  bool flip_y = false;
};

// The settings of the corpora we know (documented with their evidence in docs/corpora.md).
struct CorpusPreset {
  const char* name;
  const char* channels;  // comma-separated, as --channels takes them
  double scale;
  bool flip_x, flip_y;
};
const std::vector<CorpusPreset>& corpus_presets();
// Throws glossa::Error listing the known names.
const CorpusPreset& find_corpus_preset(const std::string& name);

// "a,b|c,d,..." -> six sources; throws glossa::Error unless there are exactly six.
std::vector<std::string> parse_channel_list(const std::string& list);

extern const std::vector<std::string> kGlossaChannels;  // T1x T1y T2x T2y T3x T3y

// Throws glossa::Error naming the file and the channel that is not in the track.
io::Track map_channels(const io::Track& in, const ChannelMap& map, const std::string& name);

}  // namespace glossa::feat
