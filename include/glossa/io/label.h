// SPDX-License-Identifier: GPL-3.0-or-later
// HTK label files: one label per line, "[start [end]] name [score] {auxname [auxscore]}".
//
// Times are in 100 ns units. HSMMAlign's state-level alignments put the state name first and
// the model name as the first auxiliary label ("0 50000 a-b+c[2] a-b+c", then "... a-b+c[3]").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

struct AuxLabel {
  std::string name;
  std::optional<double> score;
};

struct Label {
  long long start = -1;  // 100 ns; -1 when the file gives no times
  long long end = -1;
  std::string name;
  std::optional<double> score;
  std::vector<AuxLabel> aux;

  bool timed() const { return start >= 0 && end >= 0; }
};

using Labels = std::vector<Label>;

// Parses label lines; `name` and `first_line` locate errors (an MLF passes its own line offset).
Labels parse_htk_labels(std::string_view text, const std::string& name, long first_line = 1);

// A state-level label's name, "model[k]" (k a state number, 0 to 1,000,000), split; nullopt
// for any other name.
struct StateName {
  std::string model;
  int state;
};
std::optional<StateName> parse_state_name(std::string_view name);
// HLabel's TriStrip (HResults -s, HVite -o X): "a-b+c" is "b", cut after the first '-' and at
// the last '+' ("a-b+c+d" is "b+c", where tree::centre_phone cuts at the first '+').
std::string tri_strip(std::string_view name);
// A transcription with alternatives (HVite -n: the N best), each after a line "///": one
// Labels per alternative, in order; written from the first and the rest.
std::vector<Labels> parse_htk_label_alternatives(std::string_view text, const std::string& name, long first_line = 1);
std::string format_htk_label_alternatives(const Labels& first, const std::vector<Labels>& more);
Labels read_htk_labels(const std::string& path);

std::string format_htk_labels(const Labels& labels);
void write_htk_labels(const std::string& path, const Labels& labels);  // atomic

// HTK's 100 ns units from seconds, rounded to the nearest unit. Times beyond kMaxHtkSeconds do
// not fit the 64-bit count; readers of times in seconds refuse them.
constexpr double kMaxHtkSeconds = 9.0e11;
long long seconds_to_htk(double seconds);

}  // namespace glossa::io
