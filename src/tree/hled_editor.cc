// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/hled_editor.h"

#include <cctype>
#include <optional>

#include "glossa/tree/context.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::tree {
namespace {

// The words of one script line: HTK strings (quotes, backslash escapes); '#' ends the line.
std::vector<std::string> words(std::string_view line, const std::string& name, long n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < line.size();) {
    const char c = line[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '#') break;
    std::string w;
    const char q = (c == '"' || c == '\'') ? c : 0;
    if (q) ++i;
    for (;;) {
      if (i >= line.size()) {
        if (q) throw Error(name, at_line(n), "string has no closing quote");
        break;
      }
      const char d = line[i];
      if (q ? d == q : std::isspace(static_cast<unsigned char>(d))) break;
      if (d == '\\' && i + 1 < line.size()) {
        w += line[i + 1];
        i += 2;
        continue;
      }
      w += d;
      ++i;
    }
    if (q) ++i;
    out.push_back(std::move(w));
  }
  return out;
}

struct Arity {
  const char* name;
  int min, max;
};
constexpr Arity kCommands[] = {{"TC", 0, 2},    {"LC", 0, 1}, {"RC", 0, 1}, {"DE", 1, 1000}, {"RE", 2, 1000},
                               {"ME", 3, 1000}, {"IS", 2, 2}, {"CH", 4, 4}, {"EX", 0, 0},    {"IT", 0, 0},
                               {"SO", 0, 0},    {"WB", 1, 1}, {"NB", 1, 1}, {"SB", 1, 1},    {"DC", 2, 1000}};

constexpr std::size_t kMaxName = 1024;

class Editor {
 public:
  explicit Editor(const HledScript& s) : s_(s) {}

  bool same(const std::string& a, const std::string& b) const { return tri_strip_ ? centre_phone(a) == centre_phone(b) : a == b; }
  bool in(const std::string& name, const std::vector<std::string>& list) const {
    for (const auto& x : list)
      if (same(name, x)) return true;
    return false;
  }

  // HLEd's TriPhonise.
  void context(io::Labels& ll, bool left, bool right, const std::optional<std::string>& st, const std::optional<std::string>& en) const {
    const io::Labels t = ll;
    auto neighbour = [&](std::size_t k, int step) -> std::optional<std::string> {
      for (long j = static_cast<long>(k) + step; j >= 0 && j < static_cast<long>(t.size()); j += step)
        if (!s_.looked_through.count(t[j].name)) return t[j].name;
      return std::nullopt;
    };
    for (std::size_t k = 0; k < t.size(); ++k) {
      const std::string& c = t[k].name;
      std::optional<std::string> l, r;
      if (k == 0) {
        if (left) l = st;
        if (right && st) r = neighbour(k, +1);
      } else if (k + 1 == t.size()) {
        if (left && en) l = neighbour(k, -1);
        if (right) r = en;
      } else {
        if (left) l = neighbour(k, -1);
        if (right) r = neighbour(k, +1);
      }
      const bool wb = s_.word_bounds.count(c) > 0;
      if (wb || (l && s_.word_bounds.count(*l))) l.reset();
      if (wb || (r && s_.word_bounds.count(*r))) r.reset();
      ll[k].name = (l ? *l + "-" : "") + c + (r ? "+" + *r : "");
      // Context applied to context grows the names threefold each time; HLEd stops at its
      // string limit too.
      if (ll[k].name.size() > kMaxName)
        throw Error("label " + std::to_string(k + 1) + ": a name of " + std::to_string(ll[k].name.size()) + " characters, over " +
                    std::to_string(kMaxName) + " (context expanded again and again?)");
    }
  }

  const std::vector<std::string>* context_named(const std::string& n, long line, const std::string& script) const {
    if (n == "*") return nullptr;
    const auto it = s_.contexts.find(n);
    if (it == s_.contexts.end()) throw Error(script, at_line(line), "context '" + n + "' is not defined by a DC command");
    return &it->second;
  }

  void run(io::Labels& ll, const std::string& script) {
    if (s_.sort_first) sort(ll);
    std::optional<io::Labels> before_changes;
    for (const HledCommand& c : s_.commands) {
      if (c.name != "CH") before_changes.reset();
      const auto& a = c.args;
      if (c.name == "IT")
        tri_strip_ = !tri_strip_;
      else if (c.name == "TC")
        context(ll, true, true, a.empty() ? std::nullopt : std::optional(a[0]),
                a.empty() ? std::nullopt : std::optional(a.size() > 1 ? a[1] : a[0]));
      else if (c.name == "LC")
        context(ll, true, false, a.empty() ? std::nullopt : std::optional(a[0]), a.empty() ? std::nullopt : std::optional(a[0]));
      else if (c.name == "RC")
        context(ll, false, true, a.empty() ? std::nullopt : std::optional(a[0]), a.empty() ? std::nullopt : std::optional(a[0]));
      else if (c.name == "DE") {
        io::Labels kept;
        for (auto& l : ll)
          if (!in(l.name, a)) kept.push_back(std::move(l));
        ll = std::move(kept);
      } else if (c.name == "RE") {
        const std::vector<std::string> from(a.begin() + 1, a.end());
        for (auto& l : ll)
          if (in(l.name, from)) l.name = a[0];
      } else if (c.name == "ME") {
        const std::size_t n = a.size() - 1;
        io::Labels out;
        for (std::size_t k = 0; k < ll.size();) {
          bool match = k + n <= ll.size();
          for (std::size_t j = 0; match && j < n; ++j) match = ll[k + j].name == a[j + 1];
          if (!match) {
            out.push_back(std::move(ll[k++]));
            continue;
          }
          io::Label m = std::move(ll[k]);
          m.name = a[0];
          m.end = ll[k + n - 1].end;
          out.push_back(std::move(m));
          k += n;
        }
        ll = std::move(out);
      } else if (c.name == "IS") {
        if (!ll.empty()) {
          io::Label first, last;
          first.name = a[0];
          first.start = first.end = ll.front().start;
          last.name = a[1];
          last.start = last.end = ll.back().end;
          ll.insert(ll.begin(), first);
          ll.push_back(last);
        }
      } else if (c.name == "CH") {
        if (!before_changes) before_changes = ll;
        const auto* lc = context_named(a[1], c.line, script);
        const auto* rc = context_named(a[3], c.line, script);
        const io::Labels& t = *before_changes;
        for (std::size_t k = 0; k < t.size(); ++k) {
          if (!same(t[k].name, a[2])) continue;
          const std::string& left = k == 0 ? s_.sentence_marker : t[k - 1].name;
          const std::string& right = k + 1 == t.size() ? s_.sentence_marker : t[k + 1].name;
          if (lc && (left.empty() || !in(left, *lc))) continue;
          if (rc && (right.empty() || !in(right, *rc))) continue;
          ll[k].name = a[0];
        }
      } else if (c.name == "EX") {
        io::Labels out;
        for (auto& l : ll) {
          const std::vector<std::string_view> parts = split_on(l.name, '_');
          if (parts.size() < 2) {
            out.push_back(std::move(l));
            continue;
          }
          const long long n = static_cast<long long>(parts.size());
          const long long dur = l.timed() ? (l.end - l.start) / n : 0;
          for (long long p = 0; p < n; ++p) {
            io::Label x;
            x.name = std::string(parts[p]);
            if (l.timed()) {
              x.start = l.start + p * dur;
              x.end = x.start + dur;
            }
            if (p == 0) x.aux = l.aux;  // auxiliary labels stay with the first
            out.push_back(std::move(x));
          }
        }
        ll = std::move(out);
      }
    }
  }

  // HLEd's SortOp: a selection sort by start, then end.
  static void sort(io::Labels& ll) {
    for (std::size_t i = 0; i < ll.size(); ++i) {
      std::size_t sw = i;
      for (std::size_t j = i + 1; j < ll.size(); ++j)
        if (ll[j].start < ll[sw].start || (ll[j].start == ll[sw].start && ll[j].end < ll[sw].end)) sw = j;
      if (sw != i) std::swap(ll[i], ll[sw]);
    }
  }

 private:
  const HledScript& s_;
  bool tri_strip_ = false;
};

}  // namespace

HledScript parse_hled_script(std::string_view text, const std::string& name) {
  HledScript s;
  long n = 0;
  for (std::string_view line : split_on(text, '\n')) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::vector<std::string> w = words(line, name, n);
    if (w.empty()) continue;
    const Arity* cmd = nullptr;
    for (const Arity& k : kCommands)
      if (w[0] == k.name) cmd = &k;
    if (!cmd)
      throw Error(name, at_line(n),
                  "unknown or unsupported HLEd command '" + w[0] + "' (known: TC LC RC WB NB DE RE ME IS DC CH SB EX IT SO)");
    const int args = static_cast<int>(w.size()) - 1;
    if (args < cmd->min || args > cmd->max)
      throw Error(name, at_line(n),
                  w[0] + " takes " +
                      (cmd->min == cmd->max ? std::to_string(cmd->min) : std::to_string(cmd->min) + "-" + std::to_string(cmd->max)) +
                      " labels, found " + std::to_string(args));
    if (w[0] == "WB")
      s.word_bounds.insert(w[1]);
    else if (w[0] == "NB")
      s.looked_through.insert(w[1]);
    else if (w[0] == "SB")
      s.sentence_marker = w[1];
    else if (w[0] == "DC")
      s.contexts[w[1]] = std::vector<std::string>(w.begin() + 2, w.end());
    else if (w[0] == "SO" && s.commands.empty())
      s.sort_first = true;
    else if (w[0] != "SO")
      s.commands.push_back({w[0], std::vector<std::string>(w.begin() + 1, w.end()), n});
  }
  for (const HledCommand& c : s.commands)
    if (c.name == "CH")
      for (int k : {1, 3})
        if (c.args[k] != "*" && !s.contexts.count(c.args[k]))
          throw Error(name, at_line(c.line), "context '" + c.args[k] + "' is not defined by a DC command");
  return s;
}

HledScript read_hled_script(const std::string& path) { return parse_hled_script(read_file(path), path); }

io::Labels apply_hled(const HledScript& script, io::Labels labels) {
  Editor e(script);
  e.run(labels, "edit script");
  return labels;
}

}  // namespace glossa::tree
