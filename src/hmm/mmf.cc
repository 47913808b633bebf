// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/mmf.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_set>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {
namespace {

struct Token {
  enum Kind { tag, macro, word, end } kind;
  std::string text;  // tags upper-cased without <>, macro letter, word/quoted string
  long line;
};

// The blanks of the C locale, without a call per character.
constexpr bool blank(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Tokens one at a time, so a large MMF is never held as a token list beside its text.
class Lexer {
 public:
  Lexer(std::string_view s, const std::string& name) : s_(s), name_(name) { advance(); }
  const Token& peek() const { return next_; }
  Token take() {
    Token t = next_;
    skip();
    return t;
  }
  // past the token peek() shows, copying nothing
  void skip() {
    if (next_.kind != Token::end) advance();
  }

 private:
  void advance() {
    const std::string_view s = s_;
    const std::string& name = name_;
    long& line = line_;
    std::size_t& i = i_;
    for (;;) {
      for (; i < s.size() && blank(s[i]); ++i)
        if (s[i] == '\n') ++line;
      if (i >= s.size()) break;
      const char c = s[i];
      if (c == '<') {
        std::size_t j = s.find('>', i);
        if (j == std::string_view::npos) throw Error(name, at_line(line), "tag has no closing '>'");
        set(Token::tag, s.substr(i + 1, j - i - 1), line);
        for (char& ch : next_.text) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        i = j + 1;
        return;
      }
      if (c == '~') {
        if (i + 1 >= s.size() || blank(s[i + 1])) throw Error(name, at_line(line), "'~' without its macro type letter");
        const char letter = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i + 1])));
        set(Token::macro, std::string_view(&letter, 1), line);
        i += 2;
        return;
      }
      if (c == '"') {
        std::size_t j = i + 1;
        std::string w;
        while (j < s.size() && s[j] != '"') {
          if (s[j] == '\\' && j + 1 < s.size()) ++j;
          if (s[j] == '\n') throw Error(name, at_line(line), "string has no closing quote");
          w += s[j++];
        }
        if (j >= s.size()) throw Error(name, at_line(line), "string has no closing quote");
        next_ = {Token::word, std::move(w), line};
        i = j + 1;
        return;
      }
      std::size_t j = i;
      while (j < s.size() && !blank(s[j]) && s[j] != '<' && s[j] != '~' && s[j] != '"') ++j;
      set(Token::word, s.substr(i, j - i), line);
      i = j;
      return;
    }
    set(Token::end, {}, line);
  }
  // the next token, in place: its text reuses the buffer of the one before
  void set(Token::Kind kind, std::string_view text, long line) {
    next_.kind = kind;
    next_.text.assign(text);
    next_.line = line;
  }

  std::string_view s_;
  const std::string& name_;
  std::size_t i_ = 0;
  long line_ = 1;
  Token next_{Token::end, "", 1};
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& name, ModelSet& set) : lex_(text, name), name_(name), set_(set) {
    for (std::size_t i = 0; i < set_.states.size(); ++i)
      if (!set_.states[i].macro.empty()) state_macros_[set_.states[i].macro] = static_cast<int>(i);
    for (std::size_t i = 0; i < set_.transitions.size(); ++i)
      if (!set_.transitions[i].macro.empty()) trans_macros_[set_.transitions[i].macro] = static_cast<int>(i);
    for (const Model& m : set_.models) model_names_.insert(m.name);
  }

  void run() {
    while (peek().kind != Token::end) {
      if (peek().kind == Token::tag && peek().text == "BEGINHMM") {  // a bare definition file: model named later
        parse_hmm("");
        continue;
      }
      const Token m = take();
      if (m.kind != Token::macro) fail(m, "expected a macro (~o, ~h, ~s, ~t, ~v, ~u), found '" + m.text + "'");
      const std::string kind = m.text;
      if (kind == "o") {
        parse_options();
        continue;
      }
      const std::string macro = word("a macro name");
      if (kind == "h")
        parse_hmm(macro);
      else if (kind == "s")
        define_state(macro);
      else if (kind == "t")
        define_trans(macro);
      else if (kind == "v") {
        expect_tag("VARIANCE");
        set_.variance_floors[macro] = vector();
      } else if (kind == "u") {
        expect_tag("MEAN");
        means_[macro] = vector();
      } else
        fail(m, "macro type ~" + kind + " is not supported (mixtures, streams and full covariances are not)");
    }
  }

 private:
  const Token& peek() const { return lex_.peek(); }
  Token take() { return lex_.take(); }
  [[noreturn]] void fail(const Token& t, const std::string& msg) const { throw Error(name_, at_line(t.line), msg); }
  bool peek_tag(const char* tag) const { return peek().kind == Token::tag && peek().text == tag; }
  void expect_tag(const char* tag) {
    const Token& t = take();
    if (t.kind != Token::tag || t.text != tag) fail(t, std::string("expected <") + tag + ">, found '" + t.text + "'");
  }
  std::string word(const char* what) {
    const Token& t = take();
    if (t.kind != Token::word) fail(t, std::string("expected ") + what + ", found '" + t.text + "'");
    return t.text;
  }
  double number() {
    const Token& t = peek();
    auto v = t.kind == Token::word ? parse_double(t.text) : std::nullopt;
    if (!v) fail(t, "expected a number, found '" + t.text + "'");
    lex_.skip();
    return *v;
  }
  int count(const char* what) {
    const Token t = peek();
    double v = number();
    if (!(v >= 0 && v <= 1e7) || v != std::floor(v)) fail(t, std::string("expected ") + what + ", found '" + t.text + "'");
    return static_cast<int>(v);
  }
  std::vector<double> vector() {
    const Token t = peek();
    int n = count("a vector size");
    if (set_.options.vecsize && n != set_.options.vecsize)
      fail(t, "vector of size " + std::to_string(n) + " in a set of vector size " + std::to_string(set_.options.vecsize));
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = number();
    return v;
  }

  // Global options, in ~o or at the start of a model definition.
  void parse_options() {
    for (;;) {
      if (peek().kind != Token::tag) return;
      const Token t = peek();
      const std::string& tag = t.text;
      if (tag == "STREAMINFO") {
        take();
        int n = count("a number of streams");
        if (n != 1) fail(t, "only single-stream models are supported, found " + std::to_string(n) + " streams");
        count("a stream width");
      } else if (tag == "MSDINFO") {
        take();
        int n = count("a number of streams");
        for (int k = 0; k < n; ++k)
          if (count("an MSD flag") != 0) fail(t, "multi-space (MSD) streams are not supported");
      } else if (tag == "VECSIZE") {
        take();
        int n = count("a vector size");
        if (set_.options.vecsize && set_.options.vecsize != n)
          fail(t, "<VECSIZE> " + std::to_string(n) + " disagrees with the set's " + std::to_string(set_.options.vecsize));
        set_.options.vecsize = n;
      } else if (tag == "NULLD" || tag == "POISSOND" || tag == "GAMMAD" || tag == "GEND") {
        take();
        if (tag != "NULLD") fail(t, "duration models are not supported");
        set_.options.durkind = tag;
      } else if (tag == "DIAGC" || tag == "INVDIAGC" || tag == "FULLC" || tag == "LLTC" || tag == "XFORMC") {
        take();
        if (tag != "DIAGC") fail(t, "only diagonal covariances (<DIAGC>) are supported, found <" + tag + ">");
      } else if (tag == "HMMSETID") {
        take();
        word("an HMM set identifier");
      } else if (is_kind(tag)) {
        take();
        set_.options.kind = tag;
      } else {
        return;  // <BEGINHMM>, <NUMSTATES>: the caller's
      }
    }
  }

  static bool is_kind(const std::string& tag) {
    static const char* const kinds[] = {"WAVEFORM", "LPC",     "LPREFC", "LPCEPSTRA", "LPDELCEP", "IREFC", "MFCC",
                                        "FBANK",    "MELSPEC", "USER",   "DISCRETE",  "PLP",      "ANON"};
    std::string base = tag.substr(0, tag.find('_'));
    for (const char* k : kinds)
      if (base == k) return true;
    return false;
  }

  // The body of a state: mixture header, mean, variance, gconst.
  State state_body() {
    State s;
    if (peek_tag("NUMMIXES")) {
      const Token& t = take();
      if (count("a number of mixtures") != 1) fail(t, "only one Gaussian per state is supported");
    }
    if (peek_tag("SWEIGHTS")) {
      take();
      int n = count("a number of stream weights");
      for (int k = 0; k < n; ++k) number();
    }
    if (peek_tag("STREAM")) {
      const Token& t = take();
      if (count("a stream number") != 1) fail(t, "only single-stream models are supported");
    }
    if (peek_tag("MIXTURE")) {
      take();
      count("a mixture index");
      number();
    }
    if (peek().kind == Token::macro && peek().text == "u") {
      take();
      std::string m = word("a mean macro name");
      auto it = means_.find(m);
      if (it == means_.end()) fail(peek(), "~u \"" + m + "\" is used before it is defined");
      s.mean = it->second;
    } else {
      expect_tag("MEAN");
      s.mean = vector();
    }
    if (peek().kind == Token::macro && peek().text == "v") {
      take();
      std::string m = word("a variance macro name");
      auto it = set_.variance_floors.find(m);
      if (it == set_.variance_floors.end()) fail(peek(), "~v \"" + m + "\" is used before it is defined");
      s.var = it->second;
    } else {
      expect_tag("VARIANCE");
      s.var = vector();
    }
    for (double v : s.var)
      if (!(v > 0)) fail(peek(), "variance must be positive, found " + std::to_string(v));
    if (peek_tag("GCONST")) {
      take();
      s.written_gconst = number();  // written again from the variances
    }
    return s;
  }

  int define_state(const std::string& macro) {
    const Token at = peek();
    if (state_macros_.count(macro)) fail(at, "~s \"" + macro + "\" is defined twice");
    State s = state_body();
    s.macro = macro;
    set_.states.push_back(std::move(s));
    return state_macros_[macro] = static_cast<int>(set_.states.size() - 1);
  }

  Transitions trans_body() {
    expect_tag("TRANSP");
    const Token t = peek();
    int n = count("a number of states");
    if (n < 2) fail(t, "a transition matrix needs at least 2 states");
    if (n > 1000) fail(t, "a transition matrix of " + std::to_string(n) + " states; at most 1000 are supported");
    Transitions tr;
    tr.n = n;
    tr.a.resize(static_cast<std::size_t>(n * n));
    for (double& x : tr.a) {
      x = number();
      if (x < 0 || x > 1.0 + 1e-6) fail(t, "transition probability " + std::to_string(x) + " is outside [0, 1]");
    }
    return tr;
  }

  int define_trans(const std::string& macro) {
    const Token at = peek();
    if (trans_macros_.count(macro)) fail(at, "~t \"" + macro + "\" is defined twice");
    Transitions tr = trans_body();
    tr.macro = macro;
    set_.transitions.push_back(std::move(tr));
    return trans_macros_[macro] = static_cast<int>(set_.transitions.size() - 1);
  }

  void parse_hmm(const std::string& macro) {
    const Token begin = peek();
    expect_tag("BEGINHMM");
    parse_options();
    expect_tag("NUMSTATES");
    const Token nt = peek();
    int n = count("a number of states");
    if (n < 3) fail(nt, "a model needs at least 3 states (entry, one emitting, exit)");
    Model m;
    m.name = macro.empty() ? name_.substr(name_.rfind('/') + 1) : macro;
    if (!model_names_.insert(m.name).second) fail(begin, "model \"" + m.name + "\" is defined twice");
    m.states.assign(static_cast<std::size_t>(n - 2), -1);
    while (peek_tag("STATE")) {
      const Token& st = take();
      int i = count("a state number");
      if (i < 2 || i > n - 1)
        fail(st, "state " + std::to_string(i) + " is not an emitting state of a " + std::to_string(n) + "-state model");
      if (m.states[i - 2] >= 0) fail(st, "state " + std::to_string(i) + " is defined twice");
      int idx;
      if (peek().kind == Token::macro && peek().text == "s") {
        take();
        std::string sm = word("a state macro name");
        auto it = state_macros_.find(sm);
        if (it == state_macros_.end()) fail(st, "~s \"" + sm + "\" is used before it is defined");
        idx = it->second;
      } else {
        set_.states.push_back(state_body());
        idx = static_cast<int>(set_.states.size() - 1);
      }
      m.states[i - 2] = idx;
    }
    for (std::size_t k = 0; k < m.states.size(); ++k)
      if (m.states[k] < 0) fail(peek(), "model \"" + m.name + "\" has no state " + std::to_string(k + 2));
    if (peek().kind == Token::macro && peek().text == "t") {
      take();
      std::string tm = word("a transition macro name");
      auto it = trans_macros_.find(tm);
      if (it == trans_macros_.end()) fail(peek(), "~t \"" + tm + "\" is used before it is defined");
      m.trans = it->second;
    } else {
      set_.transitions.push_back(trans_body());
      m.trans = static_cast<int>(set_.transitions.size() - 1);
    }
    if (set_.transitions[m.trans].n != n)
      fail(peek(), "model \"" + m.name + "\" has " + std::to_string(n) + " states but its transition matrix " +
                       std::to_string(set_.transitions[m.trans].n));
    expect_tag("ENDHMM");
    set_.models.push_back(std::move(m));
  }

  Lexer lex_;
  const std::string& name_;
  ModelSet& set_;
  std::map<std::string, int> state_macros_, trans_macros_;
  std::unordered_set<std::string> model_names_;
  std::map<std::string, std::vector<double>> means_;
};

// A number as the shortest text that reads back as it (so a model survives write and read bit
// for bit), after a space.
void put_number(std::string& out, double v) {
  char buf[40];
  buf[0] = ' ';
  out.append(buf, to_chars_scientific(buf + 1, buf + sizeof buf, v));
}

void put_vector(std::string& out, const char* tag, const std::vector<double>& v) {
  out += "<" + std::string(tag) + "> " + std::to_string(v.size()) + "\n";
  for (double x : v) put_number(out, x);
  out += "\n";
}

void put_state(std::string& out, const State& s) {
  put_vector(out, "MEAN", s.mean);
  put_vector(out, "VARIANCE", s.var);
  out += "<GCONST>";
  put_number(out, s.gconst());
  out += "\n";
}

void put_trans(std::string& out, const Transitions& t) {
  out += "<TRANSP> " + std::to_string(t.n) + "\n";
  for (int i = 0; i < t.n; ++i) {
    for (int j = 0; j < t.n; ++j) put_number(out, t.at(i, j));
    out += "\n";
  }
}

// As HTK writes names: in double quotes, a backslash before each '"' or backslash (the reader drops it).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void parse_mmf(std::string_view text, const std::string& name, ModelSet& set) {
  Parser(text, name, set).run();
  try {
    set.check();
  } catch (const Error& e) {
    throw Error(name, "", e.what());
  }
}

void load_mmf(const std::string& path, ModelSet& set) { parse_mmf(read_file(path), path, set); }

ModelSet read_mmfs(const std::vector<std::string>& paths) {
  ModelSet set;
  for (const auto& p : paths) load_mmf(p, set);
  return set;
}

namespace {

// The MMF text item by item; `flush` takes what has built up every 64 KiB and at the end, so
// writing a large model set never holds its whole text.
void emit_mmf(const ModelSet& set, const std::function<void(std::string&)>& flush) {
  std::string out = "~o\n<STREAMINFO> 1 " + std::to_string(set.options.vecsize) + "\n<VECSIZE> " + std::to_string(set.options.vecsize) +
                    "<" + set.options.durkind + "><" + set.options.kind + "><" + set.options.covkind + ">\n";
  auto item_done = [&] {
    if (out.size() >= (std::size_t{1} << 16)) {
      flush(out);
      out.clear();
    }
  };
  for (const auto& [name, v] : set.variance_floors) {
    out += "~v " + quoted(name) + "\n";
    put_vector(out, "VARIANCE", v);
    item_done();
  }
  for (const State& s : set.states)
    if (!s.macro.empty()) {
      out += "~s " + quoted(s.macro) + "\n";
      put_state(out, s);
      item_done();
    }
  for (const Transitions& t : set.transitions)
    if (!t.macro.empty()) {
      out += "~t " + quoted(t.macro) + "\n";
      put_trans(out, t);
      item_done();
    }
  for (const Model& m : set.models) {
    out += "~h " + quoted(m.name) + "\n<BEGINHMM>\n<NUMSTATES> " + std::to_string(m.num_states()) + "\n";
    for (std::size_t k = 0; k < m.states.size(); ++k) {
      out += "<STATE> " + std::to_string(k + 2) + "\n";
      const State& s = set.states[m.states[k]];
      if (s.macro.empty())
        put_state(out, s);
      else
        out += "~s " + quoted(s.macro) + "\n";
    }
    const Transitions& t = set.transitions[m.trans];
    if (t.macro.empty())
      put_trans(out, t);
    else
      out += "~t " + quoted(t.macro) + "\n";
    out += "<ENDHMM>\n";
    item_done();
  }
  flush(out);
}

}  // namespace

std::string format_mmf(const ModelSet& set) {
  std::string text;
  emit_mmf(set, [&](std::string& piece) { text += piece; });
  return text;
}

void write_mmf(const std::string& path, const ModelSet& set) {
  set.check();
  AtomicFile f(path);  // the same bytes write_file would write
  emit_mmf(set, [&](std::string& piece) { f.write(piece); });
  f.commit();
}

}  // namespace glossa::hmm
