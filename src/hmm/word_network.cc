// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/word_network.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::hmm {

WordNetwork network_from_bigram(const BackoffBigram& lm, const std::vector<std::string>& word_list, const BigramNetworkOptions& o) {
  const int enter = lm.index_of(o.enter), exit = lm.index_of(o.exit);
  if (enter < 0) throw Error("bigram: it has no start word " + o.enter);
  if (exit < 0) throw Error("bigram: it has no end word " + o.exit);
  const std::set<std::string> known(word_list.begin(), word_list.end());
  WordNetwork net;
  net.nodes.push_back(WordNetwork::kNull);
  std::vector<int> node(lm.words.size(), -1);
  auto dropped = [&](std::size_t w) { return o.drop_unknown && lm.words[w] == o.unknown; };
  for (std::size_t w = 0; w < lm.words.size(); ++w) {
    if (dropped(w)) continue;
    if (!known.count(lm.words[w])) throw Error("bigram: the word '" + lm.words[w] + "' is not in the word list");
    node[w] = static_cast<int>(net.nodes.size());
    net.nodes.push_back(lm.words[w]);
    if (static_cast<int>(w) != enter) net.arcs.push_back({0, node[w], lm.log_unigram[w]});
  }
  for (std::size_t w = 0; w < lm.words.size(); ++w) {
    if (dropped(w) || static_cast<int>(w) == exit) continue;
    net.arcs.push_back({node[w], 0, lm.backoff[w].value_or(0.0f)});
    for (const auto& n : lm.next[w])
      if (n.word != enter && !dropped(static_cast<std::size_t>(n.word)))
        net.arcs.push_back({node[w], node[static_cast<std::size_t>(n.word)], n.log_prob});
  }
  return net;
}

WordNetwork word_loop(const std::vector<std::string>& word_list, const std::string& bracket_start, const std::string& bracket_end) {
  WordNetwork net;
  const int W = static_cast<int>(word_list.size()), N = W + 4;
  net.nodes.assign(static_cast<std::size_t>(N), WordNetwork::kNull);
  std::copy(word_list.begin(), word_list.end(), net.nodes.begin() + 2);
  if (!bracket_start.empty()) net.nodes.front() = bracket_start, net.nodes.back() = bracket_end;
  net.arcs = {{0, 1, 0.0f}, {N - 2, N - 1, 0.0f}, {N - 2, 1, 0.0f}};
  const float enter = static_cast<float>(std::log(1.0 / static_cast<float>(W)));
  for (int i = 0; i < W; ++i) net.arcs.push_back({1, 2 + i, enter});
  for (int i = 0; i < W; ++i) net.arcs.push_back({2 + i, N - 2, 0.0f});
  return net;
}

std::string format_slf(const WordNetwork& net, bool without_lm) {
  char buf[256];
  std::string out = "VERSION=1.0\n";
  std::snprintf(buf, sizeof buf, "N=%-4zu L=%-5zu\n", net.nodes.size(), net.arcs.size());
  out += buf;
  for (std::size_t i = 0; i < net.nodes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "I=%-4zu W=", i);  // the word after it, padded to 19 as %-19s does
    out += buf;
    out += net.nodes[i];
    if (net.nodes[i].size() < 19) out.append(19 - net.nodes[i].size(), ' ');
    out += " \n";
  }
  std::vector<std::size_t> order(net.arcs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto &x = net.arcs[a], &y = net.arcs[b];
    return x.end != y.end ? x.end < y.end : x.start < y.start;
  });
  for (std::size_t j = 0; j < order.size(); ++j) {
    const auto& a = net.arcs[order[j]];
    const float l = a.lm * 1.0f + 0.0f;  // HBuild writes lm * scale + penalty: a -0 shows as 0.00
    if (without_lm)
      std::snprintf(buf, sizeof buf, "J=%-5zu S=%-4d E=%-4d \n", j, a.start, a.end);
    else
      std::snprintf(buf, sizeof buf, "J=%-5zu S=%-4d E=%-4d l=%-8.2f \n", j, a.start, a.end, static_cast<double>(l));
    out += buf;
  }
  return out;
}

}  // namespace glossa::hmm

namespace glossa::hmm {
namespace {

// The field names SLF has, by what they are (HTK's short and long forms).
enum class Field {
  version,
  utterance,
  header_other,
  base,
  nodes,
  links,
  node,
  word,
  arc,
  start,
  end,
  lm,
  ignored,
  word_on_arc,
  sublattice,
  unknown
};

Field field_of(std::string_view k, bool arc_line, bool node_line) {
  if (k == "VERSION" || k == "V") return Field::version;
  if (k == "UTTERANCE" || k == "U") return Field::utterance;
  if (k == "base") return Field::base;
  if (k == "lmname" || k == "lmscale" || k == "wdpenalty" || k == "acscale" || k == "amscale" || k == "prscale" || k == "vocab" ||
      k == "hmms" || k == "ngram" || k == "lmin" || k == "lmout")
    return Field::header_other;
  if (k == "NODES" || k == "N") return Field::nodes;
  if (k == "LINKS") return Field::links;
  if (k == "L") return node_line ? Field::sublattice : Field::links;
  if (k == "I") return Field::node;
  if (k == "J") return Field::arc;
  if (k == "WORD" || k == "W") return arc_line ? Field::word_on_arc : Field::word;
  if (k == "START" || (k == "S" && arc_line)) return Field::start;
  if (k == "END" || k == "E") return Field::end;
  if (k == "language" || k == "l") return Field::lm;
  if (k == "SUBLAT" || (k == "S" && !arc_line && !node_line)) return Field::sublattice;
  if (k == "time" || k == "t" || k == "var" || k == "v" || k == "acoustic" || k == "a" || k == "r" || k == "div" || k == "d" || k == "s" ||
      k == "n")
    return Field::ignored;
  return Field::unknown;
}

}  // namespace

WordNetwork parse_slf(std::string_view text, const std::string& where) {
  io::TextLines lines(text, where, io::kHashComments);
  long long N = -1, L = -1;
  double base = std::exp(1.0);
  WordNetwork net;
  std::vector<bool> node_seen, arc_seen;
  std::vector<WordNetwork::Arc> arcs;
  bool sized = false;
  auto count = [&](std::size_t i, std::string_view v, const char* what) {
    long long n = 0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size() || n < 0 || n > 100'000'000)
      lines.fail_at(i, std::string("expected ") + what + ", found '" + std::string(v) + "'");
    return n;
  };
  while (lines.next()) {
    bool node_line = false, arc_line = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string_view f = lines[i];
      const std::size_t eq = f.find('=');
      if (eq == std::string_view::npos || eq == 0) lines.fail_at(i, "expected NAME=VALUE, found '" + std::string(f) + "'");
      const std::string_view k = f.substr(0, eq);
      if (i == 0) node_line = k == "I", arc_line = k == "J";
    }
    if ((node_line || arc_line) && (N < 0 || L < 0)) lines.fail("a node or arc before N= and L=");
    long long index = -1, s = -1, e = -1;
    std::string word = WordNetwork::kNull;
    float lm = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string_view f = lines[i];
      const std::size_t eq = f.find('=');
      const std::string_view k = f.substr(0, eq), v = f.substr(eq + 1);
      switch (field_of(k, arc_line, node_line)) {
        case Field::version:
        case Field::utterance:
        case Field::header_other:
          if (node_line || arc_line) lines.fail_at(i, "'" + std::string(k) + "' belongs in the header");
          break;
        case Field::base: {
          if (node_line || arc_line) lines.fail_at(i, "'base' belongs in the header");
          const auto r = std::from_chars(v.data(), v.data() + v.size(), base);
          if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !(base == 0 || (base > 1 && std::isfinite(base))))
            lines.fail_at(i, "expected a log base above 1 (or 0: probabilities), found '" + std::string(v) + "'");
          break;
        }
        case Field::nodes:
          if (node_line || arc_line || N >= 0) lines.fail_at(i, "N= once, in the header");
          N = count(i, v, "a node count");
          break;
        case Field::links:
          if (node_line || arc_line || L >= 0) lines.fail_at(i, "L= once, in the header");
          L = count(i, v, "an arc count");
          break;
        case Field::node:
          if (i != 0) lines.fail_at(i, "I= first on its line");
          index = count(i, v, "a node number");
          break;
        case Field::arc:
          if (i != 0) lines.fail_at(i, "J= first on its line");
          index = count(i, v, "an arc number");
          break;
        case Field::word:
          if (!node_line) lines.fail_at(i, "W= on a node line");
          if (v.empty()) lines.fail_at(i, "an empty word");
          for (char c : v)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) lines.fail_at(i, "a word with a control character");
          word = std::string(v);
          break;
        case Field::start:
        case Field::end:
          if (!arc_line) lines.fail_at(i, "'" + std::string(k) + "' on an arc line");
          (field_of(k, arc_line, node_line) == Field::start ? s : e) = count(i, v, "a node number");
          break;
        case Field::lm: {
          if (!arc_line) lines.fail_at(i, "l= on an arc line");
          double x = 0;
          const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
          if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(x))
            lines.fail_at(i, "expected a finite log probability, found '" + std::string(v) + "'");
          if (base == 0) {
            if (!(x > 0 && x <= 1)) lines.fail_at(i, "with base=0, l= is a probability in (0, 1]");
            x = std::log(x);
          } else {
            x *= std::log(base);
          }
          lm = static_cast<float>(x);  // HTK keeps a LogFloat: single precision
          if (!std::isfinite(lm)) lines.fail_at(i, "a log probability beyond single precision, '" + std::string(v) + "'");
          break;
        }
        case Field::ignored:
          if (!node_line && !arc_line) lines.fail_at(i, "'" + std::string(k) + "' belongs on a node or arc line");
          break;
        case Field::word_on_arc: lines.fail_at(i, "words on arcs are not taken: a network has its words on its nodes");
        case Field::sublattice: lines.fail_at(i, "sub-lattices are not taken");
        case Field::unknown: lines.fail_at(i, "'" + std::string(k) + "' is not an SLF field");
      }
    }
    // every node and arc has a line of its own (at least "I=0"), so the counts cannot exceed
    // what the text could hold: a count past that is refused before anything is made of it
    if ((N > 0 && static_cast<std::size_t>(N) > text.size() / 3) || (L > 0 && static_cast<std::size_t>(L) > text.size() / 3))
      lines.fail("N= or L= larger than the file could hold");
    if (!sized && N >= 0 && L >= 0) {  // N= and L= may come on lines of their own
      net.nodes.assign(static_cast<std::size_t>(N), WordNetwork::kNull);
      node_seen.assign(static_cast<std::size_t>(N), false);
      arcs.resize(static_cast<std::size_t>(L));
      arc_seen.assign(static_cast<std::size_t>(L), false);
      sized = true;
    }
    if (node_line) {
      if (index >= N) lines.fail("node " + std::to_string(index) + " of " + std::to_string(N) + " (N=)");
      if (node_seen[static_cast<std::size_t>(index)]) lines.fail("node " + std::to_string(index) + " given twice");
      node_seen[static_cast<std::size_t>(index)] = true;
      net.nodes[static_cast<std::size_t>(index)] = word;
    } else if (arc_line) {
      if (index >= L) lines.fail("arc " + std::to_string(index) + " of " + std::to_string(L) + " (L=)");
      if (arc_seen[static_cast<std::size_t>(index)]) lines.fail("arc " + std::to_string(index) + " given twice");
      if (s < 0 || e < 0) lines.fail("an arc needs S= and E=");
      if (s >= N || e >= N) lines.fail("an arc to node " + std::to_string(std::max(s, e)) + " of " + std::to_string(N));
      arc_seen[static_cast<std::size_t>(index)] = true;
      arcs[static_cast<std::size_t>(index)] = {static_cast<int>(s), static_cast<int>(e), lm};
    }
  }
  if (N < 0 || L < 0) throw Error(where, "", "no N= and L=: not an SLF network");
  for (std::size_t i = 0; i < node_seen.size(); ++i)
    if (!node_seen[i]) throw Error(where, "", "node " + std::to_string(i) + " of N=" + std::to_string(N) + " is not given");
  for (std::size_t j = 0; j < arc_seen.size(); ++j)
    if (!arc_seen[j]) throw Error(where, "", "arc " + std::to_string(j) + " of L=" + std::to_string(L) + " is not given");
  net.arcs = std::move(arcs);
  return net;
}

WordNetwork read_slf(const std::string& path) { return parse_slf(read_file(path), path); }

void check_recognition_network(const WordNetwork& net, const std::string& where) {
  const std::size_t n = net.nodes.size();
  if (n == 0) throw Error(where, "", "an empty network");
  std::vector<std::vector<int>> out(n), in(n);
  for (const auto& a : net.arcs) {
    out[static_cast<std::size_t>(a.start)].push_back(a.end);
    in[static_cast<std::size_t>(a.end)].push_back(a.start);
  }
  std::vector<int> starts, ends;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i].empty()) starts.push_back(static_cast<int>(i));
    if (out[i].empty()) ends.push_back(static_cast<int>(i));
  }
  if (starts.size() != 1) throw Error(where, "", std::to_string(starts.size()) + " nodes with no arcs in: a network has one start");
  if (ends.size() != 1) throw Error(where, "", std::to_string(ends.size()) + " nodes with no arcs out: a network has one end");
  auto reach = [&](int from, const std::vector<std::vector<int>>& next) {
    std::vector<bool> seen(n, false);
    std::vector<int> stack{from};
    seen[static_cast<std::size_t>(from)] = true;
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      for (int y : next[static_cast<std::size_t>(x)])
        if (!seen[static_cast<std::size_t>(y)]) seen[static_cast<std::size_t>(y)] = true, stack.push_back(y);
    }
    return seen;
  };
  const std::vector<bool> forward = reach(starts[0], out), backward = reach(ends[0], in);
  for (std::size_t i = 0; i < n; ++i)
    if (!forward[i] || !backward[i])
      throw Error(where, "", "node " + std::to_string(i) + " (" + net.nodes[i] + ") is on no path from the start to the end");
  // a loop of null nodes: a cycle among the null nodes alone (Kahn's order over them)
  std::vector<int> indegree(n, 0);
  auto null = [&](std::size_t i) { return net.nodes[i] == WordNetwork::kNull; };
  for (const auto& a : net.arcs)
    if (null(static_cast<std::size_t>(a.start)) && null(static_cast<std::size_t>(a.end))) ++indegree[static_cast<std::size_t>(a.end)];
  std::vector<int> ready;
  std::size_t nulls = 0, ordered = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (null(i)) {
      ++nulls;
      if (indegree[i] == 0) ready.push_back(static_cast<int>(i));
    }
  while (!ready.empty()) {
    const int x = ready.back();
    ready.pop_back();
    ++ordered;
    for (int y : out[static_cast<std::size_t>(x)])
      if (null(static_cast<std::size_t>(y)) && --indegree[static_cast<std::size_t>(y)] == 0) ready.push_back(y);
  }
  if (ordered != nulls) throw Error(where, "", "a loop of null nodes: no word between its arcs, a recogniser would go round it forever");
}

}  // namespace glossa::hmm
