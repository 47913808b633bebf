// SPDX-License-Identifier: GPL-3.0-or-later
// Back-off bigrams over label sequences, as HTK's HLStats -b -o estimates them and as ARPA
// files hold them (the files HBuild -n reads).
//
// The estimate: every transcription runs from the start label to the end label (!ENTER,
// !EXIT; added where missing). A bigram seen more than `threshold` times keeps its count less
// `discount`, over all the counts after its first word; what that leaves goes to the unigrams of
// the words never seen after it, through the first word's back-off weight. A unigram is the
// word's count, at least `unigram_floor` (the start label's is 0), over them all. The numbers
// are kept as HTK keeps them, natural logs in single precision, so the file written is the one
// HLStats writes.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glossa/io/label.h"

namespace glossa::hmm {

struct BackoffBigram {
  struct Next {
    int word;
    float log_prob;  // natural log
  };
  std::vector<std::string> words;             // the vocabulary, in the file's order
  std::vector<float> log_unigram;             // natural log; HTK's LZERO (-1e10) for 0
  std::vector<std::optional<float>> backoff;  // the word's back-off weight (natural log), if the file gives one
  std::vector<std::vector<Next>> next;        // per first word, the second words, by their index
  int index_of(std::string_view word) const;  // -1 if not in the vocabulary
  std::size_t bigram_count() const;
};

struct BigramOptions {
  std::string enter = "!ENTER", exit = "!EXIT";
  float discount = 0.5f;
  float unigram_floor = 1.0f;
  int threshold = 0;
};

// vocabulary: the label names (an HMM list's logical names); the start and end labels are added
// if missing, and the words ordered as HLStats orders them (start first, end last, the rest by
// byte value). A label outside the vocabulary counts for no bigram.
BackoffBigram estimate_backoff_bigram(const std::vector<std::string>& vocabulary, const std::vector<io::Labels>& transcriptions,
                                      const BigramOptions& options = {});

// ARPA text: \data\, \1-grams: (log10 prob, word, log10 back-off), \2-grams:, \end\.
std::string format_arpa_bigram(const BackoffBigram& lm);
BackoffBigram parse_arpa_bigram(std::string_view text, const std::string& name);
BackoffBigram read_arpa_bigram(const std::string& path);

}  // namespace glossa::hmm
