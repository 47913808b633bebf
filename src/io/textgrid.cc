// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/textgrid.h"

#include <cmath>
#include <cstdint>

#include "glossa/io/label.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {
namespace {

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Praat writes UTF-16 with a byte-order mark when a text is not plain ASCII.
std::string to_utf8(std::string_view bytes, const std::string& name) {
  auto b = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  if (bytes.size() >= 3 && b(0) == 0xEF && b(1) == 0xBB && b(2) == 0xBF) return std::string(bytes.substr(3));
  if (bytes.size() < 2 || !((b(0) == 0xFF && b(1) == 0xFE) || (b(0) == 0xFE && b(1) == 0xFF))) return std::string(bytes);
  const bool le = b(0) == 0xFF;
  std::string out;
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
    std::uint32_t u = le ? (b(i) | (b(i + 1) << 8)) : ((b(i) << 8) | b(i + 1));
    if (u >= 0xD800 && u < 0xDC00) {
      if (i + 3 >= bytes.size()) throw Error(name, at_byte(static_cast<long long>(i)), "broken UTF-16 surrogate pair");
      std::uint32_t lo = le ? (b(i + 2) | (b(i + 3) << 8)) : ((b(i + 2) << 8) | b(i + 3));
      u = 0x10000 + ((u - 0xD800) << 10) + (lo - 0xDC00);
      i += 2;
    }
    append_utf8(out, u);
  }
  return out;
}

struct Token {
  enum Kind { number, string, flag } kind;
  std::string text;
  double value = 0;
  long line = 0;
};

// Reduces both text forms to one stream: quoted strings, numbers and <flags>. Words such as
// "xmin", "=", "item [1]:" and "!" comments carry no data and are skipped.
std::vector<Token> tokenize(const std::string& text, const std::string& name) {
  std::vector<Token> out;
  long line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '=' || c == ':') {
      ++i;
      continue;
    }
    if (c == '!') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '[') {  // "item [1]" index
      while (i < n && text[i] != ']' && text[i] != '\n') ++i;
      if (i < n && text[i] == ']') ++i;
      continue;
    }
    if (c == '"') {
      Token t{Token::string, "", 0, line};
      ++i;
      for (;;) {
        if (i >= n) throw Error(name, at_line(t.line), "string has no closing quote");
        if (text[i] == '"') {
          if (i + 1 < n && text[i + 1] == '"') {
            t.text += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
        t.text += text[i++];
      }
      out.push_back(std::move(t));
      continue;
    }
    std::size_t j = i;
    while (j < n && text[j] != ' ' && text[j] != '\t' && text[j] != '\r' && text[j] != '\n') ++j;
    std::string_view word(text.data() + i, j - i);
    if (word.front() == '<') {
      out.push_back({Token::flag, std::string(word), 0, line});
    } else if (auto v = parse_double(word)) {
      out.push_back({Token::number, std::string(word), *v, line});
    }
    i = j;
  }
  return out;
}

class Cursor {
 public:
  Cursor(std::vector<Token> t, const std::string& name) : t_(std::move(t)), name_(name) {}
  double number(const char* what) {
    const Token& t = take(what);
    if (t.kind != Token::number) throw Error(name_, at_line(t.line), std::string("expected ") + what + ", found '" + t.text + "'");
    if (!(std::fabs(t.value) <= kMaxHtkSeconds))
      throw Error(name_, at_line(t.line), std::string(what) + " " + t.text + " is beyond what HTK labels can hold");
    return t.value;
  }
  std::string string(const char* what) {
    const Token& t = take(what);
    if (t.kind != Token::string)
      throw Error(name_, at_line(t.line), std::string("expected ") + what + " (a quoted string), found '" + t.text + "'");
    return t.text;
  }
  void skip_flag() {
    if (i_ < t_.size() && t_[i_].kind == Token::flag) ++i_;
  }
  long line() const { return i_ < t_.size() ? t_[i_].line : (t_.empty() ? 1 : t_.back().line); }

 private:
  const Token& take(const char* what) {
    if (i_ >= t_.size()) throw Error(name_, at_line(line()), std::string("file ends where ") + what + " was expected");
    return t_[i_++];
  }
  std::vector<Token> t_;
  std::size_t i_ = 0;
  const std::string& name_;
};

}  // namespace

const TextGridTier* TextGrid::tier(std::string_view tier_name) const {
  for (const auto& t : tiers)
    if (t.name == tier_name) return &t;
  return nullptr;
}

TextGrid parse_textgrid(std::string_view bytes, const std::string& name) {
  Cursor c(tokenize(to_utf8(bytes, name), name), name);
  if (c.string("\"ooTextFile\"") != "ooTextFile")
    throw Error(name, at_line(1), "not a Praat text file (expected File type = \"ooTextFile\")");
  if (c.string("\"TextGrid\"") != "TextGrid") throw Error(name, at_line(2), "not a TextGrid (expected Object class = \"TextGrid\")");
  TextGrid g;
  g.xmin = c.number("xmin");
  g.xmax = c.number("xmax");
  c.skip_flag();
  const double size = c.number("the number of tiers");
  if (size < 0 || size != static_cast<long>(size)) throw Error(name, at_line(c.line()), "bad tier count");
  for (long k = 0; k < static_cast<long>(size); ++k) {
    TextGridTier tier;
    tier.tier_class = c.string("a tier class");
    tier.name = c.string("a tier name");
    tier.xmin = c.number("tier xmin");
    tier.xmax = c.number("tier xmax");
    const double count = c.number("the number of intervals");
    if (count < 0 || count != static_cast<long>(count)) throw Error(name, at_line(c.line()), "bad interval count");
    const bool points = tier.tier_class == "TextTier";
    if (!points && tier.tier_class != "IntervalTier") throw Error(name, at_line(c.line()), "unknown tier class '" + tier.tier_class + "'");
    for (long i = 0; i < static_cast<long>(count); ++i) {
      TextGridInterval it;
      it.xmin = c.number(points ? "a point time" : "interval xmin");
      it.xmax = points ? it.xmin : c.number("interval xmax");
      it.text = c.string(points ? "a point mark" : "interval text");
      if (it.xmax < it.xmin) throw Error(name, at_line(c.line()), "interval ends before it starts in tier '" + tier.name + "'");
      tier.items.push_back(std::move(it));
    }
    g.tiers.push_back(std::move(tier));
  }
  return g;
}

TextGrid read_textgrid(const std::string& path) { return parse_textgrid(read_file(path), path); }

}  // namespace glossa::io
