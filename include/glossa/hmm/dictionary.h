// SPDX-License-Identifier: GPL-3.0-or-later
// HTK pronunciation dictionaries (HDict): one pronunciation per line,
//
//   WORD [ [OUTSYM] ] [PROB] PHONE ...
//
// a word may have several lines, one per pronunciation, kept in their order. `[OUTSYM]` is what
// a recogniser writes for the word (the word itself when absent; `[]`: nothing), PROB the
// pronunciation's probability in (0, 1] (1 when absent), and a word may have no phones at all
// (HVite's `!ENTER []` and `!EXIT []`: null words that only carry the network's start and end).
// As HTK reads them, `\` makes the next character part of a field and a field may be quoted
// ('...' or "...").
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace glossa::hmm {

struct Pronunciation {
  std::vector<std::string> phones;
  std::optional<std::string> output;  // nullopt: the word writes nothing ([])
  double prob = 1;                    // PROB
  bool prob_given = false;            // PROB was written
  bool output_given = false;          // [OUTSYM] was written
  // ln PROB as HVite scores it: HTK's log zero (-1e10) below 1e-5
  double log_prob() const;
};

struct Dictionary {
  std::vector<std::string> words;  // in the order they first appear
  std::unordered_map<std::string, std::vector<Pronunciation>> prons;
  // nullptr if the dictionary lacks the word
  const std::vector<Pronunciation>* find(const std::string& word) const;
};

// `where` names the text in errors; throws glossa::Error naming the line: an output symbol not
// first or twice, a probability outside (0, 1], an unclosed quote, an empty dictionary.
Dictionary parse_dictionary(std::string_view text, const std::string& where);
Dictionary read_dictionary(const std::string& path);
// The lines again, each pronunciation as it was given (what parse_dictionary reads back the same).
std::string format_dictionary(const Dictionary& d);

}  // namespace glossa::hmm
