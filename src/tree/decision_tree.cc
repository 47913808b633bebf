// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/decision_tree.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>

#include "glossa/tree/context.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/glob.h"
#include "glossa/util/text.h"

namespace glossa::tree {

bool Question::matches(std::string_view model) const {
  for (const auto& p : patterns)
    if (glob_match(p, model)) return true;
  return false;
}

bool DecisionTree::covers(std::string_view model, int state_number) const {
  if (state_number != state) return false;
  if (!base.empty()) return centre_phone(std::string(model)) == base;
  for (const auto& p : patterns)
    if (glob_match(p, model)) return true;
  return false;
}

int TreeSet::find_question(std::string_view name) const {
  for (std::size_t i = 0; i < questions.size(); ++i)
    if (questions[i].name == name) return static_cast<int>(i);
  return -1;
}

const std::string* TreeSet::leaf_for(std::string_view model, int state_number) const {
  const std::string centre = centre_phone(std::string(model));
  for (const DecisionTree& t : trees) {
    if (t.state != state_number) continue;
    if (t.base.empty() ? !t.covers(model, state_number) : t.base != centre) continue;
    if (t.nodes.empty()) return &t.single_leaf;
    int n = 0;
    for (;;) {
      const TreeNode& node = t.nodes[n];
      const TreeNode::Child& c = questions[node.question].matches(model) ? node.yes : node.no;
      if (c.node < 0) return &c.leaf;
      n = c.node;
    }
  }
  return nullptr;
}

namespace {

// HTK's ReWriteString: wrapped in q, with a backslash before a backslash or q, and
// unprintable bytes as \ooo. With q = 0 (a bare word): not wrapped, and a backslash also before
// a quote, a blank, ',', '{' or '}', which would end the word for a reader.
std::string rewrite(const std::string& s, char q) {
  std::string out;
  if (q) out += q;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const bool ends_word = c == '"' || c == '\'' || c == ' ' || c == ',' || c == '{' || c == '}';
    if (c == '\\' || (q && c == q) || (!q && ends_word)) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      out += '\\';
      out += static_cast<char>('0' + (c / 64) % 8);
      out += static_cast<char>('0' + (c / 8) % 8);
      out += static_cast<char>('0' + c % 8);
    }
  }
  if (q) out += q;
  return out;
}

std::string child(const TreeNode::Child& c) {
  char buf[64];
  if (c.node >= 0) {
    std::snprintf(buf, sizeof buf, "  %5d    ", -c.node);
    return buf;
  }
  std::string leaf = rewrite(c.leaf, '"');
  if (leaf.size() < 9) leaf.insert(0, 9 - leaf.size(), ' ');
  return " " + leaf + " ";
}

// Tokens of the ST format: quoted strings, braces, words (HTK's ReadString escapes apply).
struct Tok {
  std::string text;
  bool quoted = false;
  long line = 0;
};

std::vector<Tok> tokenize(std::string_view s, const std::string& name) {
  std::vector<Tok> out;
  long line = 1;
  // A backslash takes the next character as it is, or three octal digits as one byte.
  auto escaped = [&](std::size_t& i, std::string& text) {
    if (i + 1 >= s.size()) throw Error(name, at_line(line), "the file ends after a backslash");
    if (s[i + 1] >= '0' && s[i + 1] <= '7') {
      if (i + 3 >= s.size() + 0 || s[i + 2] < '0' || s[i + 2] > '7' || s[i + 3] < '0' || s[i + 3] > '7')
        throw Error(name, at_line(line), "expected three octal digits after the backslash");
      text += static_cast<char>((s[i + 1] - '0') * 64 + (s[i + 2] - '0') * 8 + (s[i + 3] - '0'));
      i += 4;
    } else {
      text += s[i + 1];
      i += 2;
    }
  };
  for (std::size_t i = 0;;) {
    skip_space(s, i, line, ",");
    if (i >= s.size()) break;
    const char c = s[i];
    if (c == '"' || c == '\'') {
      Tok t{"", true, line};
      std::size_t j = i + 1;
      for (;;) {
        if (j >= s.size() || s[j] == '\n') throw Error(name, at_line(line), "string has no closing quote on its line");
        if (s[j] == c) break;
        if (s[j] == '\\')
          escaped(j, t.text);
        else
          t.text += s[j++];
      }
      out.push_back(std::move(t));
      i = j + 1;
      continue;
    }
    if (c == '{' || c == '}') {
      out.push_back({std::string(1, c), false, line});
      ++i;
      continue;
    }
    Tok t{"", false, line};
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != '{' && s[i] != '}' && s[i] != '"' && s[i] != ',') {
      if (s[i] == '\\')
        escaped(i, t.text);
      else
        t.text += s[i++];
    }
    out.push_back(std::move(t));
  }
  return out;
}

// "[N]" at the end of a tree header -> N; nullopt if it is not there.
std::optional<long long> state_of(std::string_view header) {
  if (header.size() < 3 || header.back() != ']') return std::nullopt;
  const std::size_t open = header.rfind('[');
  if (open == std::string_view::npos) return std::nullopt;
  return parse_int(header.substr(open + 1, header.size() - open - 2));
}

}  // namespace

std::string format_trees(const TreeSet& ts) {
  std::string out;
  for (const Question& q : ts.questions) {
    out += "QS " + rewrite(q.name, '\'') + " {";
    for (std::size_t i = 0; i < q.patterns.size(); ++i) out += (i ? "," : " ") + rewrite(q.patterns[i], '"');
    out += " }\n";
  }
  out += "\n";
  for (const DecisionTree& t : ts.trees) {
    if (!t.base.empty()) {
      out += rewrite(t.base, 0);
    } else {  // HTS's HHEd -p names a tree by its item list
      out += "{(";
      for (std::size_t i = 0; i < t.patterns.size(); ++i) out += (i ? "," : "") + rewrite(t.patterns[i], 0);
      out += ")}";
    }
    out += "[" + std::to_string(t.state) + "]\n";
    if (t.nodes.empty()) {
      out += "   " + rewrite(t.single_leaf, '"') + "\n\n";
      continue;
    }
    out += "{\n";
    char buf[64];
    for (std::size_t n = 0; n < t.nodes.size(); ++n) {
      const TreeNode& node = t.nodes[n];
      std::snprintf(buf, sizeof buf, " %3ld ", -static_cast<long>(n));
      std::string q = rewrite(ts.questions[node.question].name, '\'');
      if (q.size() < 24) q.insert(0, 24 - q.size(), ' ');
      out += buf + q + " " + child(node.no) + child(node.yes) + "\n";
    }
    out += "}\n\n";
  }
  return out;
}

TreeSet parse_trees(std::string_view text, const std::string& name) {
  constexpr long long kMaxNodes = 100000000;  // node ids stay within int
  std::vector<Tok> t = tokenize(text, name);
  TreeSet ts;
  std::size_t i = 0;
  auto fail = [&](const std::string& msg) -> Error {
    return Error(name, at_line(i < t.size() ? t[i].line : (t.empty() ? 1 : t.back().line)), msg);
  };
  auto need = [&](const char* what) -> const Tok& {
    if (i >= t.size()) throw fail(std::string("file ends where ") + what + " was expected");
    return t[i++];
  };
  while (i < t.size() && !t[i].quoted && t[i].text == "QS") {
    ++i;
    Question q;
    q.name = need("a question name").text;
    if (need("'{'").text != "{") throw fail("expected '{' after QS " + q.name);
    while (i < t.size() && !(t[i].text == "}" && !t[i].quoted)) q.patterns.push_back(t[i++].text);
    need("'}'");
    if (q.patterns.empty()) throw fail("question " + q.name + " has no patterns");
    if (ts.find_question(q.name) >= 0) throw fail("question " + q.name + " is defined twice");
    ts.questions.push_back(std::move(q));
  }
  while (i < t.size()) {
    // The header: HTK's "base[state]" (one word), or "{patterns}[state]" ('{', the patterns, '}', "[N]").
    DecisionTree tree;
    std::string header;
    if (!t[i].quoted && t[i].text == "{") {
      ++i;
      while (i < t.size() && t[i].text != "}") {
        if (t[i].quoted) throw fail("expected a model pattern in the tree header, found the string '" + t[i].text + "'");
        tree.patterns.push_back(t[i++].text);
      }
      // HHEd puts the list in parentheses, "{(*-a+*,*-b+*)}[2]": one pair around the whole list.
      if (!tree.patterns.empty() && tree.patterns.front().front() == '(' && tree.patterns.back().back() == ')') {
        tree.patterns.front().erase(0, 1);
        tree.patterns.back().pop_back();
      }
      for (const std::string& p : tree.patterns) {
        if (p.empty()) throw fail("empty model pattern in the tree header");
        if (p.find_first_of("()") != std::string::npos) throw fail("unbalanced parentheses in the tree header pattern '" + p + "'");
      }
      if (tree.patterns.empty()) throw fail("the tree header '{}' names no models");
      need("'}'");
      header = need("the state number [N]").text;
      if (header.empty() || header.front() != '[') throw fail("expected the state number as [N], found '" + header + "'");
    } else {
      if (t[i].quoted) throw fail("expected a tree header 'phone[state]' or '{patterns}[state]', found the string '" + t[i].text + "'");
      header = t[i++].text;
      const std::size_t open = header.rfind('[');
      if (open == std::string::npos || open == 0)
        throw fail("expected a tree header 'phone[state]' or '{patterns}[state]', found '" + header +
                   "' (trees over whole models are not supported)");
      tree.base = header.substr(0, open);
    }
    if (header.find(".stream[") != std::string::npos)
      throw fail("tree '" + header + "' is for one stream; glossa's models have one stream");
    const auto n = state_of(header);
    if (!n || *n < 2 || *n > kMaxNodes) throw fail("expected the state number as [N] with N >= 2, found '" + header + "'");
    tree.state = static_cast<int>(*n);
    if (i < t.size() && t[i].quoted) {
      tree.single_leaf = t[i++].text;
      ts.trees.push_back(std::move(tree));
      continue;
    }
    if (need("'{'").text != "{") throw fail("expected '{' to open the tree's nodes");
    std::vector<std::pair<long, TreeNode>> nodes;
    auto child_of = [&](const Tok& tok) {
      TreeNode::Child c;
      auto id = tok.quoted ? std::nullopt : parse_int(tok.text);
      if (!id && !tok.quoted && !tok.text.empty() && (std::isdigit(static_cast<unsigned char>(tok.text[0])) || tok.text[0] == '-'))
        throw fail("expected a node id (0, -1, ...) or a leaf, found '" + tok.text + "'");
      if (!id) {  // a leaf: HHEd quotes it, and reads it bare too
        c.leaf = tok.text;
        return c;
      }
      if (*id > 0 || *id < -kMaxNodes) throw fail("expected a node id (0, -1, ...) or a quoted leaf, found '" + tok.text + "'");
      c.node = static_cast<int>(-*id);
      if (c.node == 0) throw fail("a node cannot lead back to the root");
      return c;
    };
    while (i < t.size() && t[i].text != "}") {
      auto id = parse_int(t[i].text);
      if (!id || *id > 0 || *id < -kMaxNodes) throw fail("expected a node id (0, -1, ...), found '" + t[i].text + "'");
      ++i;
      TreeNode node;
      const Tok& q = need("a question name");
      node.question = ts.find_question(q.text);
      if (node.question < 0) throw fail("question '" + q.text + "' is not defined by a QS line");
      node.no = child_of(need("the 'no' child"));
      node.yes = child_of(need("the 'yes' child"));
      nodes.emplace_back(-*id, std::move(node));
    }
    need("'}'");
    tree.nodes.resize(nodes.size());
    std::vector<char> seen(nodes.size(), 0);
    for (auto& [id, node] : nodes) {
      if (id < 0 || static_cast<std::size_t>(id) >= nodes.size() || seen[id])
        throw fail("node ids of a tree must be 0, -1, ... -" + std::to_string(nodes.size() - 1) + " once each");
      seen[id] = 1;
      for (const TreeNode::Child* c : {&node.no, &node.yes})
        if (c->node >= static_cast<int>(nodes.size()) || (c->node >= 0 && c->node <= id))
          throw fail("node -" + std::to_string(id) + " points at a node that is missing or not below it");
      tree.nodes[id] = std::move(node);
    }
    ts.trees.push_back(std::move(tree));
  }
  return ts;
}

TreeSet read_trees(const std::string& path) { return parse_trees(read_file(path), path); }
void write_trees(const std::string& path, const TreeSet& trees) { write_file(path, format_trees(trees)); }

}  // namespace glossa::tree
