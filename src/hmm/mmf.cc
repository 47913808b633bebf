// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/mmf.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>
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
      if (m.kind != Token::macro) fail(m, "expected a macro (~o, ~h, ~s, ~t, ~p, ~m, ~u, ~v, ~w), found '" + m.text + "'");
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
        // a later definition replaces an earlier one (the floors come in -H hmmdefs and -H vFloors alike)
        set_.variance_floors[macro] = vector(set_.options.vecsize, true);
      } else if (kind == "u") {
        expect_tag("MEAN");
        means_[macro] = vector(set_.options.vecsize, true);
      } else if (kind == "m") {
        if (pdfs_.count(macro)) fail(m, "~m \"" + macro + "\" is defined twice");
        Gaussian g = mix_pdf(set_.options.vecsize, true);
        g.macro = macro;
        pdfs_[macro] = std::move(g);
      } else if (kind == "p") {
        if (streams_.count(macro)) fail(m, "~p \"" + macro + "\" is defined twice");
        const Token at = peek();
        expect_tag("STREAM");
        const int k = stream_number(at);
        Stream st = stream_body(k, at);
        st.macro = macro;
        streams_[macro] = {k, std::move(st)};
      } else if (kind == "w") {
        if (weights_.count(macro)) fail(m, "~w \"" + macro + "\" is defined twice");
        weights_[macro] = stream_weights();
      } else
        fail(m, "macro type ~" + kind + " is not supported (full covariances, transforms and duration models are not)");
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
  // A vector of `width` numbers (of at most `width` where `up_to`), its size first.
  std::vector<double> vector(int width, bool up_to) {
    const Token t = peek();
    int n = count("a vector size");
    if (width && (up_to ? n > width : n != width))
      fail(t, "vector of size " + std::to_string(n) + " where " + (up_to ? "at most " : "") + std::to_string(width) + " fit");
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = number();
    return v;
  }
  int stream_number(const Token& at) {
    const int k = count("a stream number");
    if (k < 1 || k > set_.options.num_streams())
      fail(at, "stream " + std::to_string(k) + " of a set of " + std::to_string(set_.options.num_streams()) + " streams");
    return k - 1;
  }
  bool peek_macro(char kind) const { return peek().kind == Token::macro && peek().text[0] == kind; }
  // A reference ~kind "name" (peek_macro(kind) said it comes): what `defined` holds for the name
  template <class Map>
  const typename Map::mapped_type& reference(const Map& defined, char kind, const char* what, std::string* name = nullptr) {
    take();
    const Token at = peek();
    const std::string n = word(what);
    auto it = defined.find(n);
    if (it == defined.end()) fail(at, std::string("~") + kind + " \"" + n + "\" is used before it is defined");
    if (name) *name = n;
    return it->second;
  }
  std::vector<double> stream_weights() {
    expect_tag("SWEIGHTS");
    const Token t = peek();
    const int n = count("a number of stream weights");
    if (n != set_.options.num_streams())
      fail(t, std::to_string(n) + " stream weights in a set of " + std::to_string(set_.options.num_streams()) + " streams");
    std::vector<double> w(static_cast<std::size_t>(n));
    for (double& x : w) x = number();
    return w;
  }

  // Global options, in ~o or at the start of a model definition.
  void parse_options() {
    for (;;) {
      if (peek().kind != Token::tag) return;
      const Token t = peek();
      const std::string& tag = t.text;
      if (tag == "STREAMINFO") {
        take();
        const int n = count("a number of streams");
        if (n < 1 || n > 100) fail(t, "a set of " + std::to_string(n) + " streams");
        std::vector<int> widths(static_cast<std::size_t>(n));
        for (int& w : widths) w = count("a stream width");
        if (!set_.options.stream_widths.empty() && set_.options.stream_widths != widths)
          fail(t, "<STREAMINFO> disagrees with the set's streams");
        if (!set_.models.empty() && set_.options.stream_widths.empty() && n > 1) fail(t, "<STREAMINFO> after models of one stream");
        set_.options.stream_widths = std::move(widths);
      } else if (tag == "MSDINFO") {
        take();
        const int n = count("a number of streams");
        if (n != set_.options.num_streams())
          fail(t, "<MSDINFO> for " + std::to_string(n) + " streams in a set of " + std::to_string(set_.options.num_streams()));
        std::vector<bool> msd(static_cast<std::size_t>(n));
        for (std::size_t k = 0; k < msd.size(); ++k) {
          const int f = count("an MSD flag");
          if (f > 1) fail(t, "an MSD flag is 0 or 1, found " + std::to_string(f));
          msd[k] = f == 1;
        }
        if (!set_.options.msd.empty() && set_.options.msd != msd) fail(t, "<MSDINFO> disagrees with the set's");
        set_.options.msd = std::move(msd);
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

  // A Gaussian (HTK's MixPDF): ~m, or <MEAN> (or ~u), <VARIANCE> (or ~v), <GCONST>. Its size is
  // the stream's `width`, or at most that in an MSD stream.
  Gaussian mix_pdf(int width, bool up_to) {
    if (peek_macro('m')) {
      const Token at = peek();
      const Gaussian& g = reference(pdfs_, 'm', "a mixture macro name");
      if (width && (up_to ? g.size() > width : g.size() != width))
        fail(at, "~m \"" + g.macro + "\" has " + std::to_string(g.size()) + " dimensions where " + std::to_string(width) + " fit");
      return g;
    }
    Gaussian g;
    if (peek_macro('u')) {
      g.mean = reference(means_, 'u', "a mean macro name", &g.mean_macro);
    } else {
      expect_tag("MEAN");
      g.mean = vector(width, up_to);
    }
    const Token vt = peek();
    if (peek_macro('v')) {
      g.var = reference(set_.variance_floors, 'v', "a variance macro name", &g.var_macro);
    } else {
      if (peek().kind == Token::tag && (peek().text == "INVCOVAR" || peek().text == "LLTCOVAR" || peek().text == "XFORM"))
        fail(vt, "only diagonal covariances (<VARIANCE>) are supported, found <" + peek().text + ">");
      expect_tag("VARIANCE");
      g.var = vector(width, up_to);
    }
    if (g.var.size() != g.mean.size())
      fail(vt, std::to_string(g.var.size()) + " variances for " + std::to_string(g.mean.size()) + " means");
    for (double v : g.var)
      if (!std::isfinite(v)) fail(vt, "a variance that is not finite");
    if (peek_tag("GCONST")) {
      take();
      g.written_gconst = number();  // written again from the variances
    }
    return g;
  }

  // A stream's components after its <STREAM> (and ~p's): [<NUMMIXES> M] then [<MIXTURE> m w]
  // Gaussian, ... HTK's <NUMMIXES> comes before the streams (`mixes`), HTS's inside each.
  // Components the file leaves out are HTK's empty ones: weight 0, mean 0, variance 1.
  Stream stream_body(int k, const Token& at, int mixes = 0) {
    if (peek_tag("NUMMIXES")) {
      take();
      mixes = count("a number of mixture components");
    }
    if (mixes == 0) mixes = 1;
    if (mixes > 10000) fail(at, std::to_string(mixes) + " mixture components in one stream");
    const int width = set_.options.stream_width(k);
    const bool msd = set_.options.is_msd(k);
    Stream st;
    st.components.resize(static_cast<std::size_t>(mixes));
    std::vector<bool> given(static_cast<std::size_t>(mixes));
    do {
      int m = 1;
      double w = 1.0;
      if (peek_tag("MIXTURE")) {
        const Token mt = take();
        m = count("a mixture component number");
        if (m < 1 || m > mixes) fail(mt, "mixture component " + std::to_string(m) + " of " + std::to_string(mixes));
        w = number();
        if (!(w >= 0 && w <= 1.0 + 1e-6)) fail(mt, "mixture weight " + std::to_string(w) + " is outside [0, 1]");
      }
      if (given[static_cast<std::size_t>(m - 1)]) fail(peek(), "mixture component " + std::to_string(m) + " is given twice");
      given[static_cast<std::size_t>(m - 1)] = true;
      st.components[static_cast<std::size_t>(m - 1)] = {w, mix_pdf(width, msd)};
    } while (peek_tag("MIXTURE"));
    for (std::size_t m = 0; m < given.size(); ++m)
      if (!given[m]) {
        Component& c = st.components[m];
        c.weight = 0;
        c.pdf.mean.assign(static_cast<std::size_t>(width), 0.0);
        c.pdf.var.assign(static_cast<std::size_t>(width), 1.0);
      }
    return st;
  }

  // The body of a state: [<NUMMIXES> per stream] [<SWEIGHTS> or ~w] then each stream, as
  // [<STREAM> s] and ~p or its components.
  State state_body() {
    const int S = set_.options.num_streams();
    std::vector<int> mixes(static_cast<std::size_t>(S), 0);
    if (peek_tag("NUMMIXES")) {  // HTK's: one count per stream
      take();
      for (int& m : mixes) m = count("a number of mixture components");
    }
    State s;
    if (peek_macro('w'))
      s.stream_weights = reference(weights_, 'w', "a stream weights macro name", &s.weights_macro);
    else if (peek_tag("SWEIGHTS"))
      s.stream_weights = stream_weights();
    s.streams.resize(static_cast<std::size_t>(S));
    std::vector<bool> given(static_cast<std::size_t>(S));
    bool first = true;
    while (first || peek_tag("STREAM")) {
      const Token at = peek();
      int k = 0;
      if (peek_tag("STREAM")) {
        take();
        k = stream_number(at);
      } else if (S > 1) {
        fail(at, "expected <STREAM> in a set of " + std::to_string(S) + " streams, found '" + at.text + "'");
      }
      first = false;
      if (given[static_cast<std::size_t>(k)]) fail(at, "stream " + std::to_string(k + 1) + " is given twice");
      given[static_cast<std::size_t>(k)] = true;
      if (peek_macro('p')) {
        const Token pt = peek();
        const auto& [stream, st] = reference(streams_, 'p', "a stream macro name");
        if (stream != k)
          fail(pt, "~p \"" + st.macro + "\" is of stream " + std::to_string(stream + 1) + ", used for stream " + std::to_string(k + 1));
        s.streams[static_cast<std::size_t>(k)] = st;
      } else {
        s.streams[static_cast<std::size_t>(k)] = stream_body(k, at, mixes[static_cast<std::size_t>(k)]);
      }
    }
    for (int k = 0; k < S; ++k)
      if (!given[static_cast<std::size_t>(k)]) fail(peek(), "the state has no stream " + std::to_string(k + 1));
    if (peek_tag("DURATION") || peek_macro('d')) fail(peek(), "state duration models (<DURATION>) are not supported");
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
      if (peek_macro('s')) {
        idx = reference(state_macros_, 's', "a state macro name");
      } else {
        set_.states.push_back(state_body());
        idx = static_cast<int>(set_.states.size() - 1);
      }
      m.states[i - 2] = idx;
    }
    for (std::size_t k = 0; k < m.states.size(); ++k)
      if (m.states[k] < 0) fail(peek(), "model \"" + m.name + "\" has no state " + std::to_string(k + 2));
    if (peek_macro('t')) {
      m.trans = reference(trans_macros_, 't', "a transition macro name");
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
  std::map<std::string, std::vector<double>> means_, weights_;
  std::map<std::string, Gaussian> pdfs_;
  std::map<std::string, std::pair<int, Stream>> streams_;  // ~p: its stream and its components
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

std::string quoted(const std::string& s);

// The MMF's syntax below the state. HTK 3.4.1 and HTS read multi-stream mixtures differently:
// HTK wants every stream's count in one <NUMMIXES> before the streams, HTS each stream's after
// its <STREAM> (and knows ~p and MSD, which HTK does not). One stream reads alike in both.
class StateWriter {
 public:
  StateWriter(const ModelSet& set) : S_(set.options.num_streams()) {
    hts_ = set.options.any_msd();
    for (const State& st : set.states)
      for (const Stream& x : st.streams) hts_ = hts_ || !x.macro.empty();
  }
  void pdf(std::string& out, const Gaussian& g) const {
    if (g.mean_macro.empty())
      put_vector(out, "MEAN", g.mean);
    else
      out += "~u " + quoted(g.mean_macro) + "\n";
    if (g.var_macro.empty())
      put_vector(out, "VARIANCE", g.var);
    else
      out += "~v " + quoted(g.var_macro) + "\n";
    if (const double gc = g.gconst(); std::isfinite(gc)) {  // HTK writes none for a variance of 0 or below
      out += "<GCONST>";
      put_number(out, gc);
      out += "\n";
    }
  }
  void components(std::string& out, const Stream& st, bool count) const {
    if (count && st.components.size() > 1) out += "<NUMMIXES> " + std::to_string(st.components.size()) + "\n";
    for (std::size_t m = 0; m < st.components.size(); ++m) {
      const Component& c = st.components[m];
      if (st.components.size() > 1) {
        out += "<MIXTURE> " + std::to_string(m + 1);
        put_number(out, c.weight);
        out += "\n";
      }
      if (c.pdf.macro.empty())
        pdf(out, c.pdf);
      else
        out += "~m " + quoted(c.pdf.macro) + "\n";
    }
  }
  void state(std::string& out, const State& s) const {
    bool mixtures = false;
    for (const Stream& st : s.streams) mixtures = mixtures || st.components.size() > 1;
    if (mixtures && !hts_) {
      out += "<NUMMIXES>";
      for (const Stream& st : s.streams) out += " " + std::to_string(st.components.size());
      out += "\n";
    }
    if (!s.weights_macro.empty()) {
      out += "~w " + quoted(s.weights_macro) + "\n";
    } else if (!s.stream_weights.empty()) {
      out += "<SWEIGHTS> " + std::to_string(s.stream_weights.size()) + "\n";
      for (double w : s.stream_weights) put_number(out, w);
      out += "\n";
    }
    for (std::size_t k = 0; k < s.streams.size(); ++k) {
      if (S_ > 1) out += "<STREAM> " + std::to_string(k + 1) + "\n";
      const Stream& st = s.streams[k];
      if (st.macro.empty())
        components(out, st, hts_);
      else
        out += "~p " + quoted(st.macro) + "\n";
    }
  }

 private:
  int S_;
  bool hts_;
};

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
  const GlobalOptions& o = set.options;
  std::string out = "~o\n<STREAMINFO> " + std::to_string(o.num_streams());
  for (int k = 0; k < o.num_streams(); ++k) out += " " + std::to_string(o.stream_width(k));
  if (o.any_msd()) {
    out += "\n<MSDINFO> " + std::to_string(o.num_streams());
    for (int k = 0; k < o.num_streams(); ++k) out += o.is_msd(k) ? " 1" : " 0";
  }
  out += "\n<VECSIZE> " + std::to_string(o.vecsize) + "<" + o.durkind + "><" + o.kind + "><" + o.covkind + ">\n";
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
  const StateWriter w(set);
  // the macros below the state, each once, before the first use: ~u, ~m, ~w, ~p
  std::set<std::string> done;
  auto once = [&](char kind, const std::string& name) { return !name.empty() && done.insert(std::string(1, kind) + name).second; };
  auto macros_of_pdf = [&](const Gaussian& g) {
    if (once('u', g.mean_macro)) {
      out += "~u " + quoted(g.mean_macro) + "\n";
      put_vector(out, "MEAN", g.mean);
    }
    if (once('m', g.macro)) {
      out += "~m " + quoted(g.macro) + "\n";
      w.pdf(out, g);
    }
  };
  // in the order the states are written: ~s macros, then the models' own states
  std::vector<const State*> order;
  for (const State& s : set.states)
    if (!s.macro.empty()) order.push_back(&s);
  for (const Model& m : set.models)
    for (int k : m.states)
      if (set.states[static_cast<std::size_t>(k)].macro.empty()) order.push_back(&set.states[static_cast<std::size_t>(k)]);
  for (const State* state : order) {
    const State& s = *state;
    if (once('w', s.weights_macro)) {
      out += "~w " + quoted(s.weights_macro) + "\n<SWEIGHTS> " + std::to_string(s.stream_weights.size()) + "\n";
      for (double x : s.stream_weights) put_number(out, x);
      out += "\n";
    }
    for (std::size_t k = 0; k < s.streams.size(); ++k) {
      const Stream& st = s.streams[k];
      for (const Component& c : st.components) macros_of_pdf(c.pdf);
      if (once('p', st.macro)) {
        out += "~p " + quoted(st.macro) + "\n<STREAM> " + std::to_string(k + 1) + "\n";
        w.components(out, st, true);
      }
    }
    item_done();
  }
  for (const State& s : set.states)
    if (!s.macro.empty()) {
      out += "~s " + quoted(s.macro) + "\n";
      w.state(out, s);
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
        w.state(out, s);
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
