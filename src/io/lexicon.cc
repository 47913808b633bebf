// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/lexicon.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

const std::vector<std::string>* Lexicon::find(const std::string& word) const {
  auto it = entries.find(word);
  return it == entries.end() ? nullptr : &it->second.front();
}

Lexicon parse_lexicon(std::string_view text, const std::string& name) {
  Lexicon lex;
  TextLines lines(text, name, kHashComments);
  while (lines.next()) {
    const auto& f = lines.fields();
    std::size_t first = 1;
    if (first < f.size() && f[first].size() >= 2 && f[first].front() == '[' && f[first].back() == ']') ++first;
    if (first >= f.size()) lines.fail("word '" + std::string(f[0]) + "' has no phones");
    std::vector<std::string> phones(f.begin() + static_cast<long>(first), f.end());
    lex.entries[std::string(f[0])].push_back(std::move(phones));
  }
  if (lex.entries.empty()) throw Error(name, "", "empty lexicon");
  return lex;
}

Lexicon read_lexicon(const std::string& path) { return parse_lexicon(read_file(path), path); }

PinyinSyllable split_tone(std::string_view token) {
  PinyinSyllable s;
  if (!token.empty() && token.back() >= '0' && token.back() <= '9') {
    s.tone = token.back() - '0';
    token.remove_suffix(1);
  }
  s.base = std::string(token);
  return s;
}

bool is_pinyin_pause(std::string_view t) { return t == "," || t == "." || t == "?" || t == "!" || t == ";"; }

std::vector<std::string> pinyin_tokens(std::string_view line) {
  std::vector<std::string> out;
  for (std::string_view t : split_blanks(line)) {
    std::string s(t), punct;
    while (!s.empty() && is_pinyin_pause(std::string_view(&s.back(), 1))) {
      punct.insert(punct.begin(), s.back());
      s.pop_back();
    }
    if (!s.empty()) out.push_back(s);
    for (char ch : punct) out.emplace_back(1, ch);
  }
  return out;
}

}  // namespace glossa::io
