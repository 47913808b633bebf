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
#include <string_view>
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

// A network from SLF text, as HTK's ReadLattice takes it: the header (VERSION, UTTERANCE,
// base, lmscale, wdpenalty and the like; base= rescales l= to natural logs, base=0 makes it a
// probability), N= and L=, then a line per node (I= and W=; no W= or W=!NULL is a null node)
// and per arc (J=, S=, E=, l=). Times, acoustic scores and pronunciation variants (t=, a=, v=,
// r=, d=, s=) are read and not kept. Throws glossa::Error naming the line: a field the format
// does not have, words on arcs, sub-lattices, a node or arc number out of range or given
// twice, counts that do not match N= and L=, an arc to a node that is not there.
WordNetwork parse_slf(std::string_view text, const std::string& where);
WordNetwork read_slf(const std::string& path);

// What a recogniser needs of a network (HVite's checks): one start node (no arcs in) and one
// end node (no arcs out), every node on a path from the start to the end, and no loop made of
// null nodes only. Throws glossa::Error, `where` naming the network.
void check_recognition_network(const WordNetwork& net, const std::string& where);

// SLF text: VERSION=1.0, N= L=, the nodes (I= W=), the arcs (J= S= E=, and l= unless
// without_lm), sorted by end node, then start node.
std::string format_slf(const WordNetwork& net, bool without_lm = false);

}  // namespace glossa::hmm
