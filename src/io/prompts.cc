// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/prompts.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

std::vector<Prompt> read_prompts(const std::string& path) {
  std::vector<Prompt> out;
  TextLines lines = TextLines::read(path, kHashComments);
  while (lines.next()) {
    const std::vector<std::string_view> f = split_on(lines.line(), '\t');
    if (f.size() < 2 || f[0].empty() || f.back().empty()) lines.fail("expected 'id <TAB> [characters <TAB>] pinyin'");
    out.push_back({std::string(f[0]), std::string(f.back()), lines.number()});
  }
  if (out.empty()) throw Error(path, "", "no prompts");
  return out;
}

}  // namespace glossa::io
