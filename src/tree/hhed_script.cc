// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/hhed_script.h"

#include <cctype>
#include <map>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::tree {
namespace {

std::string unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return std::string(s);
}

struct Tok {
  std::string text;
  bool braced = false;
  long line = 0;
};

}  // namespace

namespace {
// "2-4,6" -> {2, 3, 4, 6}, each at least `lowest`
std::vector<int> index_ranges(std::string_view text, int lowest, const char* what, const std::string& where) {
  std::vector<int> out;
  for (auto part : split_on(text, ',')) {
    auto dash = part.find('-');
    auto a = parse_int(dash == std::string_view::npos ? part : part.substr(0, dash));
    auto b = dash == std::string_view::npos ? a : parse_int(part.substr(dash + 1));
    if (!a || !b || *a < lowest || *b < *a || *b > 10000) throw Error(where + ": bad " + what + " index '" + std::string(part) + "'");
    for (long long k = *a; k <= *b; ++k) out.push_back(static_cast<int>(k));
  }
  return out;
}
}  // namespace

ItemList parse_item_list(std::string_view text, const std::string& where) {
  std::string_view s = trim(text);
  if (s.size() < 2 || s.front() != '{' || s.back() != '}') throw Error(where + ": an item list is written {...}");
  s = trim(s.substr(1, s.size() - 2));
  ItemList out;
  // Split at top-level commas; each item is "pattern" or "(p1,p2)" with an optional suffix.
  std::vector<std::string_view> items;
  int depth = 0;
  std::size_t start = 0;
  bool in_quote = false;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i < s.size() && s[i] == '"') in_quote = !in_quote;
    if (in_quote && i < s.size()) continue;
    if (i == s.size() || (s[i] == ',' && depth == 0)) {
      items.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    } else if (s[i] == '(') {
      ++depth;
    } else if (s[i] == ')') {
      if (--depth < 0) throw Error(where + ": unbalanced ')' in the item list");
    }
  }
  if (depth != 0 || in_quote) throw Error(where + ": unbalanced '(' or quote in the item list");
  bool first = true;
  for (std::string_view it : items) {
    if (it.empty()) throw Error(where + ": empty item in the item list");
    std::string_view suffix;
    std::string_view body = it;
    if (it.front() == '(') {
      const std::size_t close = it.find(')');
      body = it.substr(1, close - 1);
      suffix = it.substr(close + 1);
      for (auto p : split_on(body, ',')) {
        if (p.empty()) throw Error(where + ": empty pattern in the item list");
        out.patterns.push_back(unquote(p));
      }
    } else {
      // pattern[.state[...]|.transP]: the suffix starts at ".state" or ".transP".
      std::size_t dot = std::string_view::npos;
      for (const char* key : {".state[", ".transP", ".transp", ".STATE[", ".TRANSP"}) {
        auto k = it.rfind(key);
        if (k != std::string_view::npos) dot = dot == std::string_view::npos ? k : std::min(dot, k);
      }
      body = dot == std::string_view::npos ? it : it.substr(0, dot);
      suffix = dot == std::string_view::npos ? std::string_view() : it.substr(dot);
      // Other HHEd parts (.mix[..], .stream[..]) are not supported: say so rather than
      // taking them for part of a pattern.
      if (suffix.empty()) {
        const std::size_t d = it.rfind('.');
        if (d != std::string_view::npos && it.back() == ']' && d + 1 < it.size() && std::isalpha(static_cast<unsigned char>(it[d + 1])))
          throw Error(where + ": unsupported item part '" + std::string(it.substr(d)) + "' (expected .state[N] or .transP)");
      }
      out.patterns.push_back(unquote(body));
    }
    ItemList::Target target = ItemList::Target::model;
    std::vector<int> states, streams;
    bool mixtures = false;
    if (!suffix.empty()) {
      const std::string l = lower(suffix);
      if (l == ".transp") {
        target = ItemList::Target::transitions;
      } else if (l.rfind(".state[", 0) == 0 && l.find(']') != std::string::npos) {
        target = ItemList::Target::state;
        const std::size_t close = l.find(']');
        states = index_ranges(std::string_view(suffix).substr(7, close - 7), 2, "state", where);
        std::string_view rest = std::string_view(suffix).substr(close + 1);
        std::string lr = lower(rest);
        if (lr.rfind(".stream[", 0) == 0 && lr.find(']') != std::string::npos) {
          const std::size_t c2 = lr.find(']');
          streams = index_ranges(rest.substr(8, c2 - 8), 1, "stream", where);
          rest = rest.substr(c2 + 1);
          lr = lower(rest);
        }
        if (lr == ".mix") {
          mixtures = true;
        } else if (lr.rfind(".mix[", 0) == 0) {
          throw Error(where + ": single mixture components (" + std::string(rest) + ") are not taken; .mix names a state's mixtures");
        } else if (!lr.empty()) {
          throw Error(where + ": unknown item suffix '" + std::string(suffix) + "' (expected .state[N][.stream[S]][.mix] or .transP)");
        }
      } else {
        throw Error(where + ": unknown item suffix '" + std::string(suffix) + "' (expected .state[N] or .transP)");
      }
    }
    if (first) {
      out.target = target;
      out.states = states;
      out.streams = streams;
      out.mixtures = mixtures;
      first = false;
    } else if (target != out.target || states != out.states || streams != out.streams || mixtures != out.mixtures) {
      throw Error(where + ": items of one list must all name the same part (.state[...] or .transP)");
    }
  }
  return out;
}

std::vector<Command> parse_hhed_script(std::string_view text, const std::string& name) {
  // Tokens: braced item lists (may span lines), quoted strings, words.
  std::vector<Tok> toks;
  long line = 1;
  for (std::size_t i = 0;;) {
    skip_space(text, i, line);
    if (i >= text.size()) break;
    const char c = text[i];
    if (c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c == '{') {
      const long at = line;
      std::size_t j = i;
      int depth = 0;
      for (; j < text.size(); ++j) {
        if (text[j] == '\n') ++line;
        if (text[j] == '{') ++depth;
        if (text[j] == '}' && --depth == 0) break;
      }
      if (j >= text.size()) throw Error(name, at_line(at), "item list has no closing '}'");
      toks.push_back({std::string(text.substr(i, j - i + 1)), true, at});
      i = j + 1;
      continue;
    }
    if (c == '"' || c == '\'') {
      std::size_t j = text.find(c, i + 1);
      if (j == std::string_view::npos || text.substr(i, j - i).find('\n') != std::string_view::npos)
        throw Error(name, at_line(line), "string has no closing quote");
      toks.push_back({std::string(text.substr(i + 1, j - i - 1)), false, line});
      i = j + 1;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '{') ++j;
    toks.push_back({std::string(text.substr(i, j - i)), false, line});
    i = j;
  }

  // Command -> (plain arguments before the item list, has item list, optional trailing args)
  struct Shape {
    int args;
    bool items;
    int optional;
  };
  static const std::map<std::string, Shape> shapes = {
      {"CL", {1, false, 0}}, {"TI", {1, true, 0}},  {"LS", {1, false, 0}}, {"RO", {1, false, 1}}, {"QS", {1, true, 0}},
      {"TB", {2, true, 0}},  {"AU", {1, false, 0}}, {"CO", {1, false, 0}}, {"ST", {1, false, 0}}, {"LT", {1, false, 0}},
      {"SH", {0, false, 0}}, {"TR", {1, false, 0}}, {"MU", {1, true, 0}}};
  std::vector<Command> out;
  for (std::size_t i = 0; i < toks.size();) {
    const Tok& t = toks[i++];
    Command cmd;
    cmd.line = t.line;
    cmd.name = t.text;
    for (char& ch : cmd.name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    auto it = shapes.find(cmd.name);
    if (t.braced || it == shapes.end()) throw Error(name, at_line(t.line), "unknown or unsupported command '" + t.text + "'");
    const Shape& sh = it->second;
    for (int k = 0; k < sh.args; ++k) {
      if (i >= toks.size() || toks[i].braced || toks[i].line != t.line)
        throw Error(name, at_line(t.line),
                    cmd.name + " expects " + std::to_string(sh.args) + " argument(s)" + (sh.items ? " and an item list" : ""));
      cmd.args.push_back(toks[i++].text);
    }
    if (sh.items) {
      if (i >= toks.size() || !toks[i].braced) throw Error(name, at_line(t.line), cmd.name + " expects an item list {...}");
      cmd.items = parse_item_list(toks[i].text, name + ": " + at_line(toks[i].line));
      ++i;
    }
    for (int k = 0; k < sh.optional && i < toks.size() && !toks[i].braced && toks[i].line == t.line; ++k)
      cmd.args.push_back(toks[i++].text);
    if (i < toks.size() && toks[i].line == t.line)
      throw Error(name, at_line(t.line), "unexpected '" + toks[i].text + "' after " + cmd.name);
    out.push_back(std::move(cmd));
  }
  return out;
}

std::vector<Command> read_hhed_script(const std::string& path) { return parse_hhed_script(read_file(path), path); }

}  // namespace glossa::tree
