// SPDX-License-Identifier: GPL-3.0-or-later
// Pronunciation lexicons in HTK dictionary format: "WORD [[OUTSYM]] phone phone ...".
//
// Used to spell pinyin syllables as initial + final (recipes/mandarin/conf/lexicon) and, by the
// aligner, any word as its phones. '#' starts a comment line. A word may have several
// pronunciations; they are kept in file order and the first is the default.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

struct Lexicon {
  std::map<std::string, std::vector<std::vector<std::string>>> entries;

  // The first pronunciation, or nullptr for an unknown word.
  const std::vector<std::string>* find(const std::string& word) const;
};

Lexicon parse_lexicon(std::string_view text, const std::string& name);
Lexicon read_lexicon(const std::string& path);

// Tone-numbered pinyin "zhong1" -> {"zhong", 1}; tone 0 when the syllable carries no digit.
// Throws nothing; the caller decides what an odd token means.
struct PinyinSyllable {
  std::string base;
  int tone = 0;
};
PinyinSyllable split_tone(std::string_view token);

// A pinyin line's tokens: syllables, and the punctuation , . ? ! ; as tokens of their own
// ("rui2," -> "rui2" ","), which speakers read as pauses.
std::vector<std::string> pinyin_tokens(std::string_view line);
bool is_pinyin_pause(std::string_view token);

}  // namespace glossa::io
