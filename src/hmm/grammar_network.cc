// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/grammar_network.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <vector>

#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

// Names: 0 is a glue node's (none); the rest index `names`.
constexpr int kGlue = 0, kEnter = 1, kExit = 2, kEnterExit = 3;
constexpr int kNone = -1;
constexpr std::size_t kMaxNodes = 2'000'000;  // a grammar whose variables expand past this is refused

// HParse's network: nodes on a chain (newest first), each with a set of successors and one of
// predecessors. Sets are shared between nodes (HParse's alternatives share them) and counted;
// the sharing is what becomes a null node in the lattice. Nothing is ever freed: a dropped
// node or set is just no longer reached.
struct LinkSet {
  std::vector<int> links;
  int room = 3;  // HParse's slots: a set that has no room for a merge is replaced by a new one
  int uses = 1;
  int null_node = kNone;  // the lattice's null node for a shared set of successors
  bool seen = false;
};

struct Node {
  int name = kGlue;
  int variable = kNone;  // a $variable's node: the definition it stands for
  int succ = kNone, pred = kNone;
  int next = kNone;  // the chain
  int number = kNone;
};

struct Net {
  int entry = kNone, exit = kNone, chain = kNone;
};

class Builder {
 public:
  Builder(std::string_view text, const std::string& where) : text_(text), where_(where) {
    names_ = {"", "!NULL", "!NULL", ""};  // glue, start, end, the start and end of a definition
  }

  WordNetwork build() {
    get_char();
    get_symbol();
    Net net = network();
    remove_disconnected(net);
    remove_glue(net);
    return lattice(net);
  }

 private:
  enum Symbol { kName, kVar, kLPar, kRPar, kLBrace, kRBrace, kLAng, kRAng, kLBrak, kRBrak, kLTri, kRTri, kEq, kSemi, kBar, kPercent, kEof };

  // ---- the scanner: lines read whole, a newline taken as a space
  void get_char() {
    if (pos_ >= text_.size()) {
      ch_ = '\0';
      return;
    }
    if (ch_ == '\n') ++line_, column_ = 0;
    ch_ = text_[pos_++];
    ++column_;
    if (ch_ == '\0') fail("a NUL byte");
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  static bool ends_word(char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '[' || c == ']' || c == '<' || c == '>' ||
           c == '(' || c == ')' || c == '=' || c == ';' || c == '|' || c == '/' || c == '%' || c == '\0';
  }
  void get_word() {
    word_.clear();
    do {
      if (ch_ == '\\') get_char();
      if (ch_ == '\0') break;
      word_ += ch_;
      get_char();
    } while (!ends_word(ch_));
  }
  void get_symbol() {
    while (std::isspace(static_cast<unsigned char>(ch_)) || (ch_ == '/' && peek() == '*')) {
      if (ch_ != '/') {
        get_char();
        continue;
      }
      const long l = line_, c = column_;
      get_char();
      get_char();
      while (!(ch_ == '*' && peek() == '/')) {
        if (ch_ == '\0') fail(l, c, "a comment that is not closed (*/ expected)");
        get_char();
      }
      get_char();
      get_char();
    }
    sym_line_ = line_, sym_column_ = column_;
    switch (ch_) {
      case '$':
        get_char();
        get_word();
        if (word_.empty()) fail("a variable name after $");
        symbol_ = kVar;
        return;
      case '(': symbol_ = kLPar; break;
      case ')': symbol_ = kRPar; break;
      case '<':
        get_char();
        if (ch_ == '<') {
          get_char();
          symbol_ = kLTri;
        } else {
          symbol_ = kLAng;
        }
        return;
      case '>':
        get_char();
        if (ch_ == '>') {
          get_char();
          symbol_ = kRTri;
        } else {
          symbol_ = kRAng;
        }
        return;
      case '{': symbol_ = kLBrace; break;
      case '}': symbol_ = kRBrace; break;
      case '[': symbol_ = kLBrak; break;
      case ']': symbol_ = kRBrak; break;
      case '=': symbol_ = kEq; break;
      case ';': symbol_ = kSemi; break;
      case '|': symbol_ = kBar; break;
      case '%': symbol_ = kPercent; break;
      case '\0': symbol_ = kEof; return;
      default:
        get_word();
        symbol_ = kName;
        return;
    }
    get_char();
  }

  [[noreturn]] void fail(long line, long column, const std::string& what) const { throw Error(where_, at_line_column(line, column), what); }
  [[noreturn]] void fail(const std::string& what) const { fail(sym_line_, sym_column_, what); }
  void expect(Symbol s, const char* what) {
    if (symbol_ == kEof) fail(std::string("unexpected end of the grammar (") + what + " expected)");
    if (symbol_ != s) fail(std::string(what) + " expected");
    get_symbol();
  }

  // ---- nodes and link sets
  int new_set(int size = 0) {
    sets_.emplace_back();
    sets_.back().room = std::max(3, size);
    return static_cast<int>(sets_.size()) - 1;
  }
  // a link added to a set, its slots grown by half as HParse grows them
  void append(int s, int x) {
    LinkSet& ls = set(s);
    if (static_cast<int>(ls.links.size()) == ls.room) ls.room = static_cast<int>(ls.room * 1.5 + 1);
    ls.links.push_back(x);
  }
  int new_node(int name, int& chain, bool sets = true) {
    if (nodes_.size() >= kMaxNodes) fail("the grammar expands to more than " + std::to_string(kMaxNodes) + " nodes");
    Node n;
    n.name = name;
    if (sets) n.succ = new_set(), n.pred = new_set();
    n.next = chain;
    nodes_.push_back(n);
    chain = static_cast<int>(nodes_.size()) - 1;
    return chain;
  }
  Node& node(int n) {
    if (n == kNone) fail("the grammar's network reaches a node it no longer has, where HParse crashes");
    return nodes_[static_cast<std::size_t>(n)];
  }
  LinkSet& set(int s) { return sets_[static_cast<std::size_t>(s)]; }
  std::vector<int>& succ(int n) { return set(node(n).succ).links; }
  std::vector<int>& pred(int n) { return set(node(n).pred).links; }
  void release(int s) {
    if (s != kNone && set(s).uses > 1) --set(s).uses;
  }
  static bool has(const std::vector<int>& v, int x) {
    for (int y : v)
      if (y == x) return true;
    return false;
  }
  void join(int a, int b) {
    const int as = node(a).succ, bs = node(b).pred;
    if (!has(set(as).links, b)) {
      append(as, b);
      if (set(as).uses < 0) set(as).uses = -set(as).uses;
    }
    if (!has(set(bs).links, a)) {
      append(bs, a);
      if (set(bs).uses < 0) set(bs).uses = -set(bs).uses;
    }
  }
  // a's successors become the set b's first predecessor has (every tail of an alternative
  // shares the one set), and a joins b's predecessors
  void tail_merge(int a, int b) {
    const int shared = node(pred(b).front()).succ;
    ++set(shared).uses;
    release(node(a).succ);
    node(a).succ = shared;
    if (!has(pred(b), a)) append(node(b).pred, a);
  }
  void head_merge(int a, int b) {
    const int shared = node(succ(a).front()).pred;
    ++set(shared).uses;
    release(node(b).pred);
    node(b).pred = shared;
    if (!has(succ(a), b)) append(node(a).succ, b);
  }

  // ---- the parser: each returns its structure's head and tail
  int name_id(const std::string& w) {
    auto [it, fresh] = ids_.try_emplace(w, static_cast<int>(names_.size()));
    if (fresh) names_.push_back(w);
    return it->second;
  }
  void word(int& hd, int& tl) {
    hd = tl = new_node(name_id(word_), chain_);
    get_symbol();
    if (symbol_ == kPercent) {  // an output symbol: not part of the network
      get_symbol();
      if (symbol_ != kName && symbol_ != kPercent) fail("an output symbol expected after %");
      get_symbol();
    }
  }
  void variable(int& hd, int& tl) {
    auto it = defined_.find(word_);
    if (it == defined_.end()) fail("variable $" + word_ + " is not defined");
    hd = tl = new_node(name_id(word_), chain_);
    node(hd).variable = it->second;
    get_symbol();
  }
  void factor(int& hd, int& tl) {
    int h, t;
    switch (symbol_) {
      case kName: word(hd, tl); return;
      case kVar: variable(hd, tl); return;
      case kLPar:
        get_symbol();
        expression(hd, tl);
        expect(kRPar, ")");
        return;
      case kLBrak:  // [ e ]: a way past
        get_symbol();
        expression(hd, t);
        tl = new_node(kGlue, chain_);
        join(hd, tl);
        join(t, tl);
        expect(kRBrak, "]");
        return;
      case kLBrace:  // { e }: a loop through one glue node
        get_symbol();
        expression(h, t);
        hd = tl = new_node(kGlue, chain_);
        join(tl, h);
        join(t, tl);
        expect(kRBrace, "}");
        return;
      case kLAng:  // < e >: back from the end to the start
        get_symbol();
        expression(hd, tl);
        join(tl, hd);
        expect(kRAng, ">");
        return;
      case kLTri: fail("HParse's triphone loops (<< >>) are not taken");
      case kEof: fail("unexpected end of the grammar (a factor expected)");
      default: fail("a factor expected (a word, $variable, ( [ { or <)");
    }
  }
  bool starts_factor() const {
    return symbol_ == kName || symbol_ == kVar || symbol_ == kLBrak || symbol_ == kLBrace || symbol_ == kLPar || symbol_ == kLTri ||
           symbol_ == kLAng;
  }
  void sequence(int& hd, int& tl) {
    factor(hd, tl);
    while (starts_factor()) {
      int h, t;
      factor(h, t);
      join(tl, h);
      tl = t;
    }
    if (!pred(hd).empty()) {
      const int h = hd;
      hd = new_node(kGlue, chain_);
      join(hd, h);
    }
    if (!succ(tl).empty()) {
      const int t = tl;
      tl = new_node(kGlue, chain_);
      join(t, tl);
    }
  }
  void expression(int& hd, int& tl) {
    if (++depth_ > 2000) fail("brackets nested more than 2000 deep");
    int h, t;
    sequence(h, t);
    hd = new_node(kGlue, chain_);
    tl = new_node(kGlue, chain_);
    join(hd, h);
    join(t, tl);
    while (symbol_ == kBar) {
      get_symbol();
      sequence(h, t);
      head_merge(hd, h);
      tail_merge(t, tl);
    }
    --depth_;
  }
  void definition() {
    if (symbol_ != kVar)
      fail(symbol_ == kEof ? "no main expression (an expression in parentheses)" : "a $variable definition or ( expected");
    const std::string name = word_;
    get_symbol();
    expect(kEq, "=");
    chain_ = kNone;
    Net net;
    expression(net.entry, net.exit);
    expect(kSemi, ";");
    net.chain = chain_;
    remove_glue(net);
    defined_[name] = static_cast<int>(definitions_.size());
    definitions_.push_back(net);
  }
  Net network() {
    while (symbol_ != kLPar) definition();
    chain_ = kNone;
    get_symbol();
    const int entry = new_node(kEnter, chain_), exit = new_node(kExit, chain_);
    int hd, tl;
    expression(hd, tl);
    join(entry, hd);
    join(tl, exit);
    expect(kRPar, ")");
    if (symbol_ != kEof) fail("text after the main expression");
    Net net{entry, exit, chain_};
    expand_variables(net.chain);
    return net;
  }

  // ---- variables: a copy of the definition's network in place of each variable's node
  Net clone(const Net& proto) {
    Net c;
    std::map<int, int> copy_of, set_copy;
    for (int p = proto.chain; p != kNone; p = node(p).next) {
      const int q = new_node(node(p).name, c.chain, false);
      node(q).variable = node(p).variable;
      copy_of[p] = q;
    }
    auto copy_set = [&](int s) {
      if (s == kNone) return kNone;
      auto it = set_copy.find(s);
      if (it != set_copy.end()) return it->second;
      const int n = new_set(set(s).room);
      // a link to a node the definition no longer has (HParse leaves some in sets of
      // predecessors) comes through as none, as HParse's copy has it
      for (int x : set(s).links) {
        auto at = copy_of.find(x);
        set(n).links.push_back(at == copy_of.end() ? kNone : at->second);
      }
      set(n).uses = std::max(1, set(s).uses);
      set_copy[s] = n;
      return n;
    };
    for (int p = proto.chain; p != kNone; p = node(p).next) {
      const int q = copy_of[p];
      node(q).succ = copy_set(node(p).succ);
      node(q).pred = copy_set(node(p).pred);
    }
    c.entry = copy_of.at(proto.entry);
    c.exit = copy_of.at(proto.exit);
    return c;
  }
  // every reference to p in its neighbours' sets (each set once) becomes `to`
  void redirect(int p, int Node::*side, const std::vector<int>& neighbours, int to) {
    std::vector<int> done;
    for (int n : neighbours) {
      const int s = node(n).*side;
      if (has(done, s)) continue;
      done.push_back(s);
      for (int& x : set(s).links)
        if (x == p) x = to;
    }
  }
  void substitute(Net& sub, int p) {
    for (int& x : pred(p))
      if (x == p) x = sub.exit;
    for (int& x : succ(p))
      if (x == p) x = sub.entry;
    redirect(p, &Node::succ, pred(p), sub.entry);
    redirect(p, &Node::pred, succ(p), sub.exit);
    release(node(sub.entry).pred);
    release(node(sub.exit).succ);
    node(sub.entry).pred = node(p).pred;
    ++set(node(p).pred).uses;
    node(sub.exit).succ = node(p).succ;
    ++set(node(p).succ).uses;
  }
  void expand_variables(int& chain) {
    int p = chain;
    chain = kNone;
    while (p != kNone) {
      if (node(p).variable != kNone) {
        Net sub = clone(definitions_[static_cast<std::size_t>(node(p).variable)]);
        substitute(sub, p);
        int q = sub.chain;
        while (node(q).next != kNone) q = node(q).next;
        node(q).next = node(p).next;
        release(node(p).succ);
        release(node(p).pred);
        p = sub.chain;
      } else {
        const int q = node(p).next;
        node(p).next = chain;
        chain = p;
        p = q;
      }
    }
  }

  // ---- clean-up: nodes cut off from the network, then the glue nodes
  static void erase_first(std::vector<int>& v, int x) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] == x) {
        v.erase(v.begin() + static_cast<long>(i));
        return;
      }
  }
  void remove_disconnected(Net& net) {
    for (bool changed = true; changed;) {
      changed = false;
      int p = net.chain;
      net.chain = kNone;
      while (p != kNone) {
        const int next = node(p).next;
        if (p != net.entry && p != net.exit && (succ(p).empty() || pred(p).empty())) {
          for (int s : std::vector<int>(succ(p))) erase_first(pred(s), p);
          for (int s : std::vector<int>(pred(p))) erase_first(succ(s), p);
          release(node(p).succ);
          release(node(p).pred);
          changed = true;
        } else {
          node(p).next = net.chain;
          net.chain = p;
        }
        p = next;
      }
    }
  }
  // the links of `from` added to `to` (which may be the same set), each once; a `to` without
  // the room is replaced by a new set, which is returned
  int merge(int from, int to) {
    for (std::size_t i = 0; i < set(from).links.size(); ++i) erase_first(set(to).links, set(from).links[i]);
    const int f = static_cast<int>(set(from).links.size()), t = static_cast<int>(set(to).links.size());
    if (f > set(to).room - t) {
      const int fresh = new_set(static_cast<int>((f + t) * 1.5));
      set(fresh).links = set(to).links;
      to = fresh;
    }
    for (int j = 0; j < f; ++j) {
      const int x = set(from).links[static_cast<std::size_t>(j)];
      set(to).links.push_back(x);
    }
    return to;
  }
  bool can_compact(int p) {
    bool ok = true;
    for (int s : succ(p)) ok = ok && node(s).name != kGlue;
    if (ok) return true;
    ok = true;
    for (int s : pred(p)) ok = ok && node(s).name != kGlue;
    if (ok) return true;
    return succ(p).size() == 1 && pred(p).size() == 1;
  }
  // one side of compacting glue node p: its neighbours on that side (`around`) lose p from
  // their sets on the other (`side`) and take p's own set there instead
  void compact_side(int p, int Node::*side, int Node::*other) {
    const int own = node(p).*side;
    erase_first(set(own).links, p);  // a loop on p
    const int around = node(p).*other;
    for (std::size_t i = 0; i < set(around).links.size(); ++i) {
      const int n = set(around).links[i];
      if (n == p) continue;
      const int s = node(n).*side;
      if (set(s).links.size() == 1) {
        release(s);
        node(n).*side = own;
        ++set(own).uses;
      } else if (set(s).uses > 1) {  // shared, and not yet done: every sharer takes the merge
        erase_first(set(s).links, p);
        const int merged = merge(own, s);
        set(merged).uses = -set(s).uses;
        for (int m : set(around).links)
          if (node(m).*side == s) node(m).*side = merged;
        if (merged != s) release(s);
      } else if (set(s).uses == 1) {
        erase_first(set(s).links, p);
        node(n).*side = merge(own, s);
      }
    }
    for (int n : set(around).links) {
      LinkSet& s = set(node(n).*side);
      if (s.uses < 0) s.uses = -s.uses;
    }
  }
  void remove_glue(Net& net) {
    if (node(net.entry).name == kGlue) node(net.entry).name = kEnterExit;
    if (node(net.exit).name == kGlue) node(net.exit).name = kEnterExit;
    int left = 0;
    bool changed = false, all = false;
    do {
      if (left > 0 && !changed) all = true;
      left = 0;
      changed = false;
      int p = net.chain;
      net.chain = kNone;
      while (p != kNone) {
        const int next = node(p).next;
        if (node(p).name == kGlue && (all || can_compact(p))) {
          compact_side(p, &Node::succ, &Node::pred);
          compact_side(p, &Node::pred, &Node::succ);
          release(node(p).succ);
          release(node(p).pred);
          changed = true;
        } else {
          if (node(p).name == kGlue) ++left;
          node(p).next = net.chain;
          net.chain = p;
        }
        p = next;
      }
    } while (left != 0);
    if (node(net.entry).name == kEnterExit) node(net.entry).name = kGlue;
    if (node(net.exit).name == kEnterExit) node(net.exit).name = kGlue;
  }

  // ---- the lattice: a node per word and per start or end, a null node per shared set of
  // successors, numbered down the chain
  WordNetwork lattice(const Net& net) {
    WordNetwork out;
    auto add = [&](int name) {
      out.nodes.push_back(names_[static_cast<std::size_t>(name)]);
      return static_cast<int>(out.nodes.size()) - 1;
    };
    for (int p = net.chain; p != kNone; p = node(p).next) {
      if (node(p).name == kGlue) continue;  // none are left but the start and end of a definition
      node(p).number = add(node(p).name);
      LinkSet& s = set(node(p).succ);
      if (s.uses > 1 && s.null_node == kNone) s.null_node = add(kEnter);
    }
    for (int p = net.chain; p != kNone; p = node(p).next) {
      if (node(p).name == kGlue) continue;
      LinkSet& s = set(node(p).succ);
      const float lm = s.links.empty() ? 0.0f : static_cast<float>(-std::log(static_cast<double>(s.links.size())));
      for (int x : s.links)  // a link left to a node taken out of the network (HParse crashes on it)
        if (node(x).number == kNone) fail("the grammar's network reaches a node it no longer has, where HParse crashes");
      if (s.null_node != kNone) {
        out.arcs.push_back({node(p).number, s.null_node, 0.0f});
        if (s.seen) continue;
        s.seen = true;
        for (int x : s.links) out.arcs.push_back({s.null_node, node(x).number, lm});
      } else {
        for (int x : s.links) out.arcs.push_back({node(p).number, node(x).number, lm});
      }
    }
    return out;
  }

  std::string_view text_;
  std::string where_;
  std::size_t pos_ = 0;
  long line_ = 1, column_ = 0, sym_line_ = 1, sym_column_ = 1;
  char ch_ = ' ';
  Symbol symbol_ = kEof;
  std::string word_;
  int depth_ = 0;
  std::vector<std::string> names_;
  std::map<std::string, int> ids_;
  std::map<std::string, int> defined_;
  std::vector<Net> definitions_;
  std::vector<Node> nodes_;
  std::vector<LinkSet> sets_;
  int chain_ = kNone;
};

}  // namespace

WordNetwork network_from_grammar(std::string_view text, const std::string& where) { return Builder(text, where).build(); }

}  // namespace glossa::hmm
