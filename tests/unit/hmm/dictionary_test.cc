// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/dictionary.h"

#include <cmath>

#include "../test_util.h"

namespace glossa::hmm {
namespace {

TEST(Dictionary, PronunciationsOutputSymbolsAndProbabilitiesAsHDictReadsThem) {
  const Dictionary d = parse_dictionary(
      "!ENTER []\n"
      "a a\n"
      "ta [TA] 0.25 t a\n"
      "ta 0.75 t aa\n"
      "\\'em eh m\n"
      "\"x y\"\n"
      "sil [] sil\n",
      "dict");
  EXPECT_EQ(d.words, (std::vector<std::string>{"!ENTER", "a", "ta", "'em", "x y", "sil"}));
  const auto* enter = d.find("!ENTER");
  ASSERT_TRUE(enter);
  ASSERT_EQ(enter->size(), 1u);
  EXPECT_TRUE(enter->front().phones.empty());
  EXPECT_FALSE(enter->front().output);  // [] writes nothing
  const auto& ta = *d.find("ta");
  ASSERT_EQ(ta.size(), 2u);  // two pronunciations, in their order
  EXPECT_EQ(*ta[0].output, "TA");
  EXPECT_EQ(*ta[1].output, "ta");  // no [OUTSYM]: the word
  EXPECT_EQ(ta[1].phones, (std::vector<std::string>{"t", "aa"}));
  EXPECT_DOUBLE_EQ(ta[0].log_prob(), std::log(0.25));
  EXPECT_DOUBLE_EQ(d.find("a")->front().log_prob(), 0.0);
  EXPECT_FALSE(d.find("b"));
  // written back, it reads the same
  const std::string text = format_dictionary(d);
  EXPECT_EQ(format_dictionary(parse_dictionary(text, "again")), text);
  EXPECT_EQ(parse_dictionary(text, "again").words, d.words);
}

TEST(Dictionary, MalformedLinesNameTheLine) {
  EXPECT_GLOSSA_ERROR(parse_dictionary("a a\nb b [B]\n", "d"), "d: line 2");
  EXPECT_GLOSSA_ERROR(parse_dictionary("a 1.5 a\n", "d"), "probability");
  EXPECT_GLOSSA_ERROR(parse_dictionary("a 0.5x a\n", "d"), "probability");
  EXPECT_GLOSSA_ERROR(parse_dictionary("a a\\\n", "d"), "lone");
  EXPECT_GLOSSA_ERROR(parse_dictionary("'a a\n", "d"), "closing quote");
  EXPECT_GLOSSA_ERROR(parse_dictionary("\n\n", "d"), "empty dictionary");
}

}  // namespace
}  // namespace glossa::hmm
