// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/word_lattice.h"

#include <algorithm>
#include <cstdio>
#include <list>
#include <numeric>

namespace glossa::hmm {
namespace {

constexpr double kLZero = -1.0e10, kLSmall = -0.5e10;  // HTK's

// Arcs into and out of each node, the newest first (as HTK links them)
struct Adjacency {
  std::vector<std::vector<int>> in, out;
  explicit Adjacency(const WordLattice& lat) : in(lat.nodes.size()), out(lat.nodes.size()) {
    for (std::size_t j = lat.arcs.size(); j-- > 0;) {
      in[static_cast<std::size_t>(lat.arcs[j].end)].push_back(static_cast<int>(j));
      out[static_cast<std::size_t>(lat.arcs[j].start)].push_back(static_cast<int>(j));
    }
  }
};

}  // namespace

float LatticeScales::acoustic(double like, double prev_like, float lm, float pron, bool word) const {
  float ac = static_cast<float>(like - prev_like - static_cast<double>(lm * lm_scale) - (word ? static_cast<double>(penalty) : 0.0));
  return ac - pron * pron_scale;
}

double LatticeScales::total(float ac, float lm, float pron, bool word) const {
  const float acscale = 1.0f;
  // the penalty's term is a double in HTK's macro
  return static_cast<double>(ac * acscale + lm * lm_scale + pron * pron_scale) + (word ? static_cast<double>(penalty) : 0.0);
}

double WordLattice::total(const Arc& a) const {
  return scales.total(a.ac, a.lm, a.pr, !nodes[static_cast<std::size_t>(a.end)].word.empty());
}

std::vector<std::vector<LatticeWord>> best_paths(const WordLattice& lat, int n) {
  const std::size_t nn = lat.nodes.size();
  const Adjacency adj(lat);
  // a topological order (each node after its predecessors), then each node's best completion
  std::vector<int> rank(nn, -1), order(nn);
  int next = 0;
  for (std::size_t root = 0; root < nn; ++root) {
    if (rank[root] != -1) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};  // node, next arc in
    rank[root] = -2;
    while (!stack.empty()) {
      auto& [v, k] = stack.back();
      if (k < adj.in[v].size()) {
        const std::size_t u = static_cast<std::size_t>(lat.arcs[static_cast<std::size_t>(adj.in[v][k++])].start);
        if (rank[u] == -1) rank[u] = -2, stack.push_back({u, 0});
        continue;
      }
      rank[v] = next++;
      stack.pop_back();
    }
  }
  for (std::size_t i = 0; i < nn; ++i) order[static_cast<std::size_t>(rank[i])] = static_cast<int>(i);
  std::vector<double> best(nn);
  for (std::size_t i = 0; i < nn; ++i) best[i] = adj.out[i].empty() ? 0.0 : kLZero;
  for (std::size_t i = nn; i-- > 1;) {
    const std::size_t v = static_cast<std::size_t>(order[i]);
    for (int j : adj.in[v]) {
      const WordLattice::Arc& a = lat.arcs[static_cast<std::size_t>(j)];
      const double s = best[v] + lat.total(a);
      if (s > best[static_cast<std::size_t>(a.start)]) best[static_cast<std::size_t>(a.start)] = s;
    }
  }
  // A*: partial paths by their best whole score; a new one goes before those it equals
  struct Entry {
    double score, like;
    int node, arc;
    const Entry* prev;
  };
  std::list<Entry> store;  // every entry made, kept for the prev links
  std::list<const Entry*> queue;
  auto push = [&](double like, int arc, const Entry* prev) {
    const WordLattice::Arc& a = lat.arcs[static_cast<std::size_t>(arc)];
    const double score = like + best[static_cast<std::size_t>(a.end)];
    if (score < kLSmall) return;
    store.push_back({score, like, a.end, arc, prev});
    auto pos = queue.begin();
    while (pos != queue.end() && score < (*pos)->score) ++pos;
    queue.insert(pos, &store.back());
  };
  for (std::size_t i = 0; i < nn; ++i) {
    if (!adj.in[i].empty()) continue;
    for (int j : adj.out[i]) push(lat.total(lat.arcs[static_cast<std::size_t>(j)]), j, nullptr);
  }
  auto same_words = [&](const Entry* a, const Entry* b) {
    for (;; a = a->prev, b = b->prev) {
      if (a == b) return true;
      if (!a || !b) return false;
      if (lat.nodes[static_cast<std::size_t>(a->node)].word != lat.nodes[static_cast<std::size_t>(b->node)].word) return false;
    }
  };
  std::vector<const Entry*> answers;
  while (static_cast<int>(answers.size()) < n && !queue.empty()) {
    const Entry* e = queue.front();
    queue.pop_front();
    if (!adj.out[static_cast<std::size_t>(e->node)].empty()) {
      for (int j : adj.out[static_cast<std::size_t>(e->node)]) push(e->like + lat.total(lat.arcs[static_cast<std::size_t>(j)]), j, e);
      continue;
    }
    if (std::none_of(answers.begin(), answers.end(), [&](const Entry* a) { return same_words(e, a); })) answers.push_back(e);
  }
  std::vector<std::vector<LatticeWord>> out;
  for (const Entry* e : answers) {
    std::vector<LatticeWord> words;
    for (const Entry* p = e->prev; p; p = p->prev) {  // the arc into the end has no word
      const WordLattice::Arc& a = lat.arcs[static_cast<std::size_t>(p->arc)];
      const WordLattice::Node& w = lat.nodes[static_cast<std::size_t>(a.end)];
      if (w.word.empty() || !w.output || w.output->empty()) continue;
      words.push_back({w.word, w.output, lat.nodes[static_cast<std::size_t>(a.start)].frame, w.frame, lat.total(a)});
    }
    std::reverse(words.begin(), words.end());
    out.push_back(std::move(words));
  }
  return out;
}

std::string format_lattice(const WordLattice& lat, const LatticeHeader& h, double frame_seconds) {
  char buf[512];
  std::string out = "VERSION=1.0\nUTTERANCE=" + h.utterance + "\nlmname=" + h.lm_name + "\n";
  std::snprintf(buf, sizeof buf, "lmscale=%-6.2f wdpenalty=%-6.2f\nacscale=%-6.2f\n", static_cast<double>(lat.scales.lm_scale),
                static_cast<double>(lat.scales.penalty), 1.0);
  out += buf;
  out += "vocab=" + h.vocab + "\n";
  const std::size_t nn = lat.nodes.size(), na = lat.arcs.size();
  std::snprintf(buf, sizeof buf, "N=%-4zu L=%-5zu\n", nn, na);
  out += buf;
  auto time = [&](std::size_t i) { return static_cast<double>(lat.nodes[i].frame) * frame_seconds; };
  std::vector<std::size_t> order(nn), place(nn);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {  // HNet's QSCmpNodes
    if (time(a) != time(b)) return time(a) < time(b);
    if (lat.nodes[a].score != lat.nodes[b].score) return lat.nodes[a].score < lat.nodes[b].score;
    return a < b;
  });
  auto padded = [](const std::string& w) { return w.size() < 19 ? w + std::string(19 - w.size(), ' ') : w; };
  for (std::size_t i = 0; i < nn; ++i) {
    const WordLattice::Node& n = lat.nodes[order[i]];
    place[order[i]] = i;
    std::snprintf(buf, sizeof buf, "I=%-4zu t=%-5.2f ", i, static_cast<double>(static_cast<float>(time(order[i]))));
    out += buf;
    out += "W=" + padded(n.word.empty() ? "!NULL" : n.word) + " ";
    if (!n.word.empty()) {
      std::snprintf(buf, sizeof buf, "v=%-2d ", n.pron);
      out += buf;
    }
    out += "\n";
  }
  std::vector<std::size_t> arcs(na);
  std::iota(arcs.begin(), arcs.end(), 0);
  std::sort(arcs.begin(), arcs.end(), [&](std::size_t a, std::size_t b) {  // HNet's QSCmpArcs
    const std::size_t ea = place[static_cast<std::size_t>(lat.arcs[a].end)], eb = place[static_cast<std::size_t>(lat.arcs[b].end)];
    const std::size_t sa = place[static_cast<std::size_t>(lat.arcs[a].start)], sb = place[static_cast<std::size_t>(lat.arcs[b].start)];
    if (ea != eb) return ea < eb;
    if (sa != sb) return sa < sb;
    return a < b;
  });
  for (std::size_t j = 0; j < na; ++j) {
    const WordLattice::Arc& a = lat.arcs[arcs[j]];
    std::snprintf(buf, sizeof buf, "J=%-5zu S=%-4zu E=%-4zu a=%-9.2f l=%-7.3f \n", j, place[static_cast<std::size_t>(a.start)],
                  place[static_cast<std::size_t>(a.end)], static_cast<double>(a.ac), static_cast<double>(a.lm));
    out += buf;
  }
  return out;
}

}  // namespace glossa::hmm
