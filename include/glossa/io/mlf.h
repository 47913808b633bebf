// SPDX-License-Identifier: GPL-3.0-or-later
// HTK master label files: "#!MLF!#", then per utterance a quoted pattern, its label lines, ".".
//
// Patterns are HTK's: '*' matches any run of characters (slashes too), '?' and '%' one
// character. An utterance's labels are found by its label file name ("dir/utt.lab"), so a
// pattern "*/utt.lab" serves a feature file "feat/utt.htk" looked up with extension "lab".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "glossa/io/label.h"

namespace glossa::io {

struct MlfEntry {
  std::string pattern;
  Labels labels;
  // HVite -n's N best: the second and later transcriptions, each after a line "///" (the
  // programs that take one transcription take `labels`, as HTK's take the first)
  std::vector<Labels> alternatives;
};

struct Mlf {
  std::vector<MlfEntry> entries;

  // The labels for a file: its path with the extension replaced by label_ext is matched
  // against each pattern in order; nullptr if none matches.
  const Labels* find(const std::string& path, const std::string& label_ext = "lab") const;
};

// Whether a file's text is an MLF (it starts "#!MLF!#"), as HTK tells an MLF from a label file.
inline bool is_mlf_text(std::string_view text) { return text.substr(0, 7) == "#!MLF!#"; }
Mlf parse_mlf(std::string_view text, const std::string& name);
Mlf read_mlf(const std::string& path);
std::string format_mlf(const Mlf& mlf);
void write_mlf(const std::string& path, const Mlf& mlf);  // atomic

bool mlf_pattern_matches(std::string_view pattern, std::string_view path);

}  // namespace glossa::io
