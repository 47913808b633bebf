// SPDX-License-Identifier: GPL-3.0-or-later
// Prompt lists: one utterance a line, "id <TAB> [characters <TAB>] pinyin" (the pinyin is the
// last field, tone digits on the syllables; data/mandarin/prompts.tsv). Blank lines and lines
// starting with '#' are skipped.
#pragma once

#include <string>
#include <vector>

namespace glossa::io {

struct Prompt {
  std::string id, pinyin;
  long line;  // where it stands in the file
};

// Throws glossa::Error (file, line) on a line without an id and a pinyin field, or on a file
// without prompts.
std::vector<Prompt> read_prompts(const std::string& path);

}  // namespace glossa::io
