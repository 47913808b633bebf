// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/dictionary.h"

#include <charconv>
#include <cmath>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

constexpr double kMinPronProb = 1e-5;  // HDict's MINPRONPROB: below it, log 0
constexpr double kLZero = -1.0e10;

// A line's fields as HTK's ReadString reads them: separated by blanks, a field quoted ('...'
// or "...") may hold blanks, and `\` takes the next character as it is (`\ddd`: that octal
// byte).
std::vector<std::string> fields_of(const io::TextLines& lines) {
  const std::string_view l = lines.line();
  std::vector<std::string> out;
  std::size_t k = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
  auto octal = [&](std::size_t at) { return at < l.size() && l[at] >= '0' && l[at] <= '7'; };
  while (k < l.size()) {
    if (blank(l[k])) {
      ++k;
      continue;
    }
    std::string f;
    char quote = 0;
    if (l[k] == '"' || l[k] == '\'') quote = l[k++];
    for (;;) {
      if (k == l.size()) {
        if (quote) lines.fail("a quoted field without its closing quote");
        break;
      }
      const char c = l[k];
      if (quote ? c == quote : blank(c)) {
        if (quote) ++k;
        break;
      }
      if (c == '\\') {
        if (++k == l.size()) lines.fail("a line ending in a lone \\");
        if (octal(k) && octal(k + 1) && octal(k + 2)) {
          f += static_cast<char>((l[k] - '0') * 64 + (l[k + 1] - '0') * 8 + (l[k + 2] - '0'));
          k += 3;
        } else {
          f += l[k++];
        }
        continue;
      }
      f += c;
      ++k;
    }
    out.push_back(std::move(f));
  }
  return out;
}

// The field written back so that fields_of reads it again.
std::string quoted(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\' || c == '"' || c == '\'' || static_cast<unsigned char>(c) <= ' ') {
      char buf[8];
      if (static_cast<unsigned char>(c) <= ' ') {
        std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned char>(c));
        out += buf;
        continue;
      }
      out += '\\';
    }
    out += c;
  }
  return out;
}

}  // namespace

double Pronunciation::log_prob() const { return prob >= kMinPronProb ? std::log(prob) : kLZero; }

const std::vector<Pronunciation>* Dictionary::find(const std::string& word) const {
  auto it = prons.find(word);
  return it == prons.end() ? nullptr : &it->second;
}

Dictionary parse_dictionary(std::string_view text, const std::string& where) {
  Dictionary d;
  io::TextLines lines(text, where);
  while (lines.next()) {
    const std::vector<std::string> f = fields_of(lines);
    if (f.empty()) continue;
    const std::string& word = f[0];
    if (word.empty()) lines.fail("an empty word");
    Pronunciation p;
    for (std::size_t i = 1; i < f.size(); ++i) {
      const std::string& x = f[i];
      if (x.size() >= 2 && x.front() == '[' && x.back() == ']') {
        if (p.output_given || !p.phones.empty()) lines.fail("an output symbol only once, right after the word: '" + x + "'");
        p.output_given = true;
        if (x.size() > 2) p.output = x.substr(1, x.size() - 2);
        continue;
      }
      if (p.phones.empty() && !p.prob_given) {
        double v = 0;
        const auto r = std::from_chars(x.data(), x.data() + x.size(), v);
        if (r.ptr != x.data()) {  // it starts as a number: a probability, whole or malformed (HDict)
          if (r.ptr != x.data() + x.size() || !(v > 0 && v <= 1)) lines.fail("a pronunciation probability in (0, 1], found '" + x + "'");
          p.prob_given = true;
          p.prob = v;
          continue;
        }
      }
      if (x.empty()) lines.fail("an empty phone");
      p.phones.push_back(x);
    }
    if (!p.output_given) p.output = word;
    auto [it, fresh] = d.prons.try_emplace(word);
    if (fresh) d.words.push_back(word);
    it->second.push_back(std::move(p));
  }
  if (d.words.empty()) throw Error(where, "", "no words: an empty dictionary");
  return d;
}

Dictionary read_dictionary(const std::string& path) { return parse_dictionary(read_file(path), path); }

std::string format_dictionary(const Dictionary& d) {
  std::string out;
  char buf[32];
  for (const std::string& w : d.words)
    for (const Pronunciation& p : d.prons.at(w)) {
      out += quoted(w);
      if (p.output_given) out += " " + quoted("[" + (p.output ? *p.output : std::string()) + "]");
      if (p.prob_given) {
        const auto end = std::to_chars(buf, buf + sizeof buf, p.prob).ptr;
        out += " " + std::string(buf, end);
      }
      for (const std::string& ph : p.phones) out += " " + quoted(ph);
      out += "\n";
    }
  return out;
}

}  // namespace glossa::hmm
