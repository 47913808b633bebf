// SPDX-License-Identifier: GPL-3.0-or-later
// Word networks as HTK's HBuild makes them and writes them (HTK's standard lattice format, SLF):
// a back-off bigram as a network (HBuild -n), or a loop over a word list (HBuild's default).
//
// The bigram's network has a null node through which every word backs off: each word leads to
// it with its back-off weight, it leads to every word with the word's unigram, and each word
// leads to the words it has bigrams to. Language model scores are natural logs in single
// precision, as HBuild keeps them, and the file lists nodes and arcs as HBuild lists them.
#pragma once
#include <string>
#include <vector>

#include "glossa/hmm/backoff_bigram.h"

namespace glossa::hmm {

struct WordNetwork {
  struct Arc {
    int start, end;
    float lm;  // natural log
  };
  static constexpr const char* kNull = "!NULL";
  std::vector<std::string> nodes;  // each node's word; kNull for a null node
  std::vector<Arc> arcs;
};

struct BigramNetworkOptions {
  std::string enter = "!ENTER", exit = "!EXIT";
  std::string unknown = "!NULL";  // HBuild -u
  bool drop_unknown = false;      // HBuild -z: the unknown word and its bigrams left out
};

// Every word of the bigram must be in word_list (HBuild's dictionary); throws glossa::Error
// naming the first that is not, or a missing start or end word.
WordNetwork network_from_bigram(const BackoffBigram& lm, const std::vector<std::string>& word_list,
                                const BigramNetworkOptions& options = {});

// Null start and end nodes around a loop of every word, each entered with probability
// 1 / (number of words); with brackets (HBuild -t), the start and end nodes are those words.
WordNetwork word_loop(const std::vector<std::string>& word_list, const std::string& bracket_start = "",
                      const std::string& bracket_end = "");

// SLF text: VERSION=1.0, N= L=, the nodes (I= W=), the arcs (J= S= E=, and l= unless
// without_lm), sorted by end node, then start node.
std::string format_slf(const WordNetwork& net, bool without_lm = false);

}  // namespace glossa::hmm
