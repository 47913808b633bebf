#include "glossa/tree/decision_tree.h"

#include <algorithm>
#include <cctype>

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
  for (const DecisionTree& t : trees) {
    if (!t.covers(model, state_number)) continue;
    if (t.nodes.empty()) return &t.single_leaf;
    int n = 0;
    for (;;) {
      const TreeNode& node = t.nodes[static_cast<std::size_t>(n)];
      const TreeNode::Child& c = questions[static_cast<std::size_t>(node.question)].matches(model) ? node.yes : node.no;
      if (c.node < 0) return &c.leaf;
      n = c.node;
    }
  }
  return nullptr;
}

namespace {

// Double quotes as HHEd writes them; single quotes for a name that holds a double quote.
std::string quote(const std::string& s) {
  const char q = s.find('"') == std::string::npos ? '"' : '\'';
  return q + s + q;
}

// A question name in a node line as HHEd writes it, bare, unless the tokenizer would split it.
std::string word(const std::string& s) {
  const bool bare = !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '"' || c == '\'' || c == ',';
  });
  return bare ? s : quote(s);
}

std::string child(const TreeNode::Child& c) { return c.node < 0 ? quote(c.leaf) : std::to_string(-c.node); }

std::string pattern_list(const std::vector<std::string>& p) {
  std::string s;
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? "," : "") + p[i];
  return s;
}

// Tokens of the ST format: quoted strings, braces, bracketed state numbers, words.
struct Tok {
  std::string text;
  bool quoted = false;
  long line = 0;
};

std::vector<Tok> tokenize(std::string_view s, const std::string& name) {
  std::vector<Tok> out;
  long line = 1;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') { ++i; continue; }
    if (c == '"' || c == '\'') {
      const std::size_t j = s.find(c, i + 1);
      if (j == std::string_view::npos || s.substr(i, j - i).find('\n') != std::string_view::npos)
        throw Error(name, at_line(line), "string has no closing quote on its line");
      out.push_back({std::string(s.substr(i + 1, j - i - 1)), true, line});
      i = j + 1;
      continue;
    }
    if (c == '{' || c == '}') {
      out.push_back({std::string(1, c), false, line});
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '{' && s[j] != '}' &&
           s[j] != '"' && s[j] != ',')
      ++j;
    out.push_back({std::string(s.substr(i, j - i)), false, line});
    i = j;
  }
  return out;
}

}  // namespace

std::string format_trees(const TreeSet& ts) {
  std::string out;
  for (const Question& q : ts.questions) {
    out += "QS " + quote(q.name) + " {";
    for (std::size_t i = 0; i < q.patterns.size(); ++i) out += (i ? "," : " ") + quote(q.patterns[i]);
    out += " }\n";
  }
  for (const DecisionTree& t : ts.trees) {
    out += "\n{" + pattern_list(t.patterns) + "}[" + std::to_string(t.state) + "]\n";
    if (t.nodes.empty()) {
      out += "   " + quote(t.single_leaf) + "\n";
      continue;
    }
    out += "{\n";
    for (std::size_t n = 0; n < t.nodes.size(); ++n) {
      const TreeNode& node = t.nodes[n];
      out += "  " + std::to_string(-static_cast<long>(n)) + " " + word(ts.questions[static_cast<std::size_t>(node.question)].name) +
             " " + child(node.no) + " " + child(node.yes) + "\n";
    }
    out += "}\n";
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
    // "{patterns}[state]": the header's tokens are '{', the patterns, '}' and "[N]".
    if (t[i].text != "{") throw fail("expected a tree header '{patterns}[state]', found '" + t[i].text + "'");
    ++i;
    DecisionTree tree;
    while (i < t.size() && t[i].text != "}") {
      if (t[i].quoted) throw fail("expected a model pattern in the tree header, found the string '" + t[i].text + "'");
      tree.patterns.push_back(t[i++].text);
    }
    // HHEd may put the list in parentheses, "{(*-a+*,*-b+*)}[2]": one pair around the whole list.
    if (!tree.patterns.empty() && tree.patterns.front().front() == '(' && tree.patterns.back().back() == ')') {
      tree.patterns.front().erase(0, 1);
      tree.patterns.back().pop_back();
    }
    for (const std::string& p : tree.patterns) {
      if (p.empty()) throw fail("empty model pattern in the tree header");
      if (p.find_first_of("()") != std::string::npos) throw fail("unbalanced parentheses in the tree header pattern '" + p + "'");
    }
    need("'}'");
    const Tok& st = need("the state number [N]");
    std::string_view sv = st.text;
    const std::size_t open = sv.find('['), close = sv.find(']');
    auto n = open != std::string_view::npos && close != std::string_view::npos ? parse_int(sv.substr(open + 1, close - open - 1)) : std::nullopt;
    if (!n || *n < 2 || *n > kMaxNodes) throw fail("expected the state number as [N], found '" + st.text + "'");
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
      if (tok.quoted) {
        c.leaf = tok.text;
        return c;
      }
      auto id = parse_int(tok.text);
      if (!id || *id > 0 || *id < -kMaxNodes) throw fail("expected a node id (0, -1, ...) or a quoted leaf, found '" + tok.text + "'");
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
      if (id < 0 || static_cast<std::size_t>(id) >= nodes.size() || seen[static_cast<std::size_t>(id)])
        throw fail("node ids of a tree must be 0, -1, ... -" + std::to_string(nodes.size() - 1) + " once each");
      seen[static_cast<std::size_t>(id)] = 1;
      for (const TreeNode::Child* c : {&node.no, &node.yes})
        if (c->node >= static_cast<int>(nodes.size()) || (c->node >= 0 && c->node <= id))
          throw fail("node -" + std::to_string(id) + " points at a node that is missing or not below it");
      tree.nodes[static_cast<std::size_t>(id)] = std::move(node);
    }
    ts.trees.push_back(std::move(tree));
  }
  return ts;
}

TreeSet read_trees(const std::string& path) { return parse_trees(read_file(path), path); }
void write_trees(const std::string& path, const TreeSet& trees) { write_file(path, format_trees(trees)); }

}  // namespace glossa::tree
