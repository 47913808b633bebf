// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/channel_map.h"

#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::feat {

const std::vector<std::string> kGlossaChannels = {"T1x", "T1y", "T2x", "T2y", "T3x", "T3y"};

const std::vector<CorpusPreset>& corpus_presets() {
  static const std::vector<CorpusPreset> presets = {
      // MOCHA-TIMIT: 1/100 mm, x grows towards the back of the mouth (see docs/corpora.md).
      {"mocha", "tt_x|4,tt_y|9,tb_x|10,tb_y|15,td_x|11,td_y|16", 0.01, true, false},
      // XRMB: micrometres, already x anterior +, y up +; T1..T3 of the four tongue pellets.
      {"xrmb", "T1_x,T1_y,T2_x,T2_y,T3_x,T3_y", 0.001, false, false},
      // Haskins (NDI Wave): mm, x anterior +, z up +; TT, TB, TR are tip, body, rear.
      {"haskins", "TT_x,TT_z,TB_x,TB_z,TR_x,TR_z", 1.0, false, false},
      // glossa's own layout (docs/corpus.md): emasynth's tracks, and what a user corpus gives.
      {"glossa", "T1x,T1y,T2x,T2y,T3x,T3y", 1.0, false, false},
  };
  return presets;
}

const CorpusPreset& find_corpus_preset(const std::string& name) {
  std::string known;
  for (const auto& p : corpus_presets()) {
    if (lower(name) == p.name) return p;
    known += known.empty() ? p.name : std::string(", ") + p.name;
  }
  throw Error("unknown corpus '" + name + "' (known: " + known + ")");
}

std::vector<std::string> parse_channel_list(const std::string& list) {
  std::vector<std::string> out;
  for (auto f : split_on(list, ',')) out.emplace_back(f);
  if (out.size() != 6)
    throw Error("--channels needs six channels (T1x,T1y,T2x,T2y,T3x,T3y), got " + std::to_string(out.size()) + " in '" + list + "'");
  for (const auto& s : out)
    if (s.empty()) throw Error("--channels has an empty entry in '" + list + "'");
  return out;
}

io::Track map_channels(const io::Track& in, const ChannelMap& map, const std::string& name) {
  if (map.sources.size() != 6) throw Error("channel map needs six sources");
  std::vector<std::size_t> index;
  for (const std::string& src : map.sources) {
    std::optional<std::size_t> found;
    for (auto alt : split_on(src, '|')) {
      std::string a(alt);
      found = in.find(a);
      if (!found)
        if (auto i = parse_int(a); i && *i >= 0 && static_cast<std::size_t>(*i) < in.channels()) found = static_cast<std::size_t>(*i);
      if (found) break;
    }
    if (!found) {
      std::string have;
      for (std::size_t i = 0; i < in.names.size() && i < 24; ++i) have += (i ? " " : "") + in.names[i];
      if (in.names.size() > 24) have += " ...";
      throw Error(name, "", "no channel '" + src + "' (the file has " + std::to_string(in.channels()) + " channels: " + have + ")");
    }
    index.push_back(*found);
  }
  io::Track out;
  out.rate = in.rate;
  out.start_time = in.start_time;
  out.names = kGlossaChannels;
  const std::size_t T = in.frames();
  out.data.resize(T * 6);
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t c = 0; c < 6; ++c) {
      double v = in.at(t, index[c]) * map.scale;
      const bool is_x = c % 2 == 0;
      if ((is_x && map.flip_x) || (!is_x && map.flip_y)) v = -v;
      out.at(t, c) = v;
    }
  return out;
}

}  // namespace glossa::feat
