// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/text_labels.h"

#include "glossa/util/error.h"

namespace glossa::gen {

io::Labels pinyin_labels(const std::string& sentence, const io::Lexicon& lexicon, const std::string& source, const std::string& sil,
                         const std::string& sp) {
  auto untimed = [](const std::string& name) { return io::Label{-1, -1, name, std::nullopt, {}}; };
  io::Labels out{untimed(sil)};
  bool pause = false;
  int syllables = 0;
  for (const std::string& tok : io::pinyin_tokens(sentence)) {
    if (io::is_pinyin_pause(tok)) {
      pause = syllables > 0;
      continue;
    }
    const io::PinyinSyllable syl = io::split_tone(tok);
    const auto* phones = lexicon.find(syl.base);
    if (!phones) throw Error(source, "syllable " + std::to_string(syllables + 1), "'" + tok + "' is not in the lexicon");
    if (pause && !sp.empty()) out.push_back(untimed(sp));
    pause = false;
    for (const auto& p : *phones) out.push_back(untimed(p));
    ++syllables;
  }
  if (syllables == 0) throw Error(source, "", "no syllables in '" + sentence + "'");
  out.push_back(untimed(sil));
  return out;
}

}  // namespace glossa::gen
