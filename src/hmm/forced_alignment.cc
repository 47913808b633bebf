// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/forced_alignment.h"

#include "glossa/util/error.h"

namespace glossa::hmm {

std::vector<TranscriptPhone> label_transcript(const io::Labels& labels, const std::string& sp) {
  std::vector<TranscriptPhone> out;
  for (const io::Label& l : labels) out.push_back({l.name, !sp.empty() && l.name == sp});
  return out;
}

std::vector<TranscriptPhone> pinyin_transcript(const std::vector<std::string>& syllables, const io::Lexicon& lexicon,
                                               const std::string& sil, const std::string& sp, const std::string& source,
                                               const std::string& place) {
  std::vector<TranscriptPhone> out{{sil, false}};
  bool first = true;
  for (const std::string& tok : syllables) {
    if (io::is_pinyin_pause(tok)) continue;
    const io::PinyinSyllable syl = io::split_tone(tok);
    const auto* phones = lexicon.find(syl.base);
    if (!phones) throw Error(source, place, "syllable '" + tok + "' is not in the lexicon");
    if (!first && !sp.empty()) out.push_back({sp, true});
    first = false;
    for (const auto& p : *phones) out.push_back({p, false});
  }
  out.push_back({sil, false});
  return out;
}

std::vector<AlignItem> align_sequence(const std::vector<TranscriptPhone>& phones, const ModelList& list, const std::string& source) {
  std::vector<AlignItem> seq;
  for (const TranscriptPhone& p : phones) {
    const int m = list.find(p.name);
    if (m < 0) throw Error(source, "", "transcript phone '" + p.name + "' is not in the HMM list");
    seq.push_back({m, p.name, p.optional});
  }
  return seq;
}

io::Labels alignment_labels(const Alignment& a, const std::vector<AlignItem>& seq, long long period, const AlignmentLabelOptions& o) {
  io::Labels out;
  for (const AlignedItem& it : a.items) {
    const AlignItem& s = seq.at(it.item);
    if (!o.states) {
      io::Label l;
      l.start = static_cast<long long>(it.first) * period;
      l.end = static_cast<long long>(it.last) * period;
      l.name = s.name;
      if (o.scores) l.score = it.log_likelihood;
      out.push_back(std::move(l));
      continue;
    }
    for (std::size_t j = 0; j < it.states.size(); ++j) {
      io::Label l;
      l.start = static_cast<long long>(it.states[j].first) * period;
      l.end = static_cast<long long>(it.states[j].last) * period;
      l.name = s.name + "[" + std::to_string(j + 2) + "]";
      if (o.scores) l.score = it.states[j].log_likelihood;
      if (j == 0) l.aux.push_back({s.name, o.scores ? std::optional<double>(it.log_likelihood) : std::nullopt});
      out.push_back(std::move(l));
    }
  }
  return out;
}

}  // namespace glossa::hmm
