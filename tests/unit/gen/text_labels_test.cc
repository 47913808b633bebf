// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/text_labels.h"

#include "../test_util.h"

namespace glossa::gen {
namespace {

std::string names(const io::Labels& l) {
  std::string s;
  for (const auto& x : l) {
    s += (s.empty() ? "" : " ") + x.name;
    EXPECT_FALSE(x.timed());
  }
  return s;
}

TEST(PinyinLabels, SilenceAroundPhonesAndSpAtPausesInside) {
  const io::Lexicon lex = io::parse_lexicon("ni n i\nhao h ao\nshi sh iy\njie j ie\n", "lex");
  EXPECT_EQ(names(pinyin_labels("ni3 hao3 , shi4 jie4 .", lex, "t")), "sil n i h ao sp sh iy j ie sil");
  // a pause before the first syllable or after the last is the silence already there
  EXPECT_EQ(names(pinyin_labels(", ni3 hao3 , .", lex, "t")), "sil n i h ao sil");
  EXPECT_EQ(names(pinyin_labels("ni3, hao3", lex, "t")), "sil n i sp h ao sil");
}

TEST(PinyinLabels, UnknownSyllablesAndEmptySentencesAreErrors) {
  const io::Lexicon lex = io::parse_lexicon("ni n i\n", "lex");
  EXPECT_GLOSSA_ERROR(pinyin_labels("ni3 qux2", lex, "--pinyin"), "--pinyin: syllable 2: 'qux2' is not in the lexicon");
  EXPECT_GLOSSA_ERROR(pinyin_labels(" , . ", lex, "--pinyin"), "no syllables");
}

}  // namespace
}  // namespace glossa::gen
