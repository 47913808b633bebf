// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/backoff_bigram.h"

#include <cmath>

#include "../test_util.h"
#include "glossa/hmm/word_network.h"

namespace glossa::hmm {
namespace {

io::Labels labels(std::initializer_list<const char*> names) {
  io::Labels l;
  for (const char* n : names) l.push_back({-1, -1, n, std::nullopt, {}});
  return l;
}

TEST(BackoffBigram, EstimatesAsHLStatsAndReadsBackItsText) {
  const BackoffBigram lm = estimate_backoff_bigram({"b", "a"}, {labels({"a", "b", "a"}), labels({"a"})});
  ASSERT_EQ(lm.words, (std::vector<std::string>{"!ENTER", "a", "b", "!EXIT"}));
  // unigrams: a 3, b 1, !EXIT 2 of 6
  EXPECT_FLOAT_EQ(lm.log_unigram[1], static_cast<float>(std::log(3.0f / 6.0f)));
  // !ENTER a twice of twice
  ASSERT_EQ(lm.next[0].size(), 1u);
  EXPECT_FLOAT_EQ(lm.next[0][0].log_prob, static_cast<float>(std::log(1.5 / 2)));
  // the weight gives a's unseen followers what the discount left: (1 - 2 / 3) / (1 - P(b) - P(!EXIT))
  EXPECT_NEAR(*lm.backoff[1], std::log((1 - 2.0 / 3) / (1 - 1.0 / 6 - 2.0 / 6)), 1e-6);
  EXPECT_FALSE(lm.backoff[3]);  // nothing follows the end
  const std::string text = format_arpa_bigram(lm);
  EXPECT_EQ(format_arpa_bigram(parse_arpa_bigram(text, "t")), text);
  const WordNetwork net = network_from_bigram(parse_arpa_bigram(text, "t"), lm.words);
  EXPECT_EQ(net.nodes.size(), 5u);
  EXPECT_EQ(net.arcs.size(), 3u + 3u + lm.bigram_count());
}

TEST(BackoffBigram, ErrorsNameTheLine) {
  EXPECT_GLOSSA_ERROR(parse_arpa_bigram("ngram 1=1\n", "x.lm"), "x.lm: line 1: expected '\\data\\'");
  EXPECT_GLOSSA_ERROR(parse_arpa_bigram("\\data\\\nngram 1=1\n\n\\1-grams:\n-1 a\n-1 a\n", "x.lm"), "line 6");
  EXPECT_GLOSSA_ERROR(parse_arpa_bigram("\\data\\\nngram 1=1\n\\1-grams:\n-1e9 a\n\\end\\\n", "x.lm"), "-100 to 100");
  EXPECT_GLOSSA_ERROR(estimate_backoff_bigram({"a"}, {}, BigramOptions{"s", "s"}), "both 's'");
}

}  // namespace
}  // namespace glossa::hmm
