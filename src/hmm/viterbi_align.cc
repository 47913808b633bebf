// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/viterbi_align.h"

#include <cmath>
#include <limits>

#include "glossa/util/error.h"

namespace glossa::hmm {

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

double log_or_none(double p) { return p > 0 ? std::log(p) : kNone; }

// A state's output probability ready for many frames: one Gaussian's gconst and inverse
// variances computed once; mixtures, streams and MSD spaces through log_output.
struct StateDensity {
  std::vector<double> mean, ivar;
  double gconst = 0;
  const State* state = nullptr;  // not one Gaussian
  const GlobalOptions* options = nullptr;
  StateDensity(const State& st, const GlobalOptions& o) {
    if (!st.is_single_gaussian()) {
      state = &st, options = &o;
      return;
    }
    const Gaussian& g = st.gaussian();
    mean = g.mean;
    gconst = g.gconst();
    for (double v : g.var) ivar.push_back(1.0 / v);
  }
  double log_density(const float* x) const {
    if (state) return log_output(*state, *options, x);
    double q = gconst;
    for (std::size_t d = 0; d < mean.size(); ++d) {
      const double e = x[d] - mean[d];
      q += e * e * ivar[d];
    }
    return -0.5 * q;
  }
};

struct Edge {
  int from;     // flat state index
  double cost;  // log probability
};

}  // namespace

Alignment viterbi_align(const ModelSet& set, const std::vector<AlignItem>& seq, const io::ParamFile& feats, double beam,
                        const std::string& name) {
  if (seq.empty()) throw Error(name, "", "nothing to align");
  const std::size_t T = feats.frames();
  // Flat emitting states: instance k's state j (0-based among its emitting states).
  std::vector<int> first_state(seq.size() + 1, 0);
  for (std::size_t k = 0; k < seq.size(); ++k)
    first_state[k + 1] = first_state[k] + static_cast<int>(set.models[seq[k].model].states.size());
  const int S = first_state.back();
  std::vector<int> owner(S), local(S), pool(S);
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const Model& m = set.models[seq[k].model];
    for (std::size_t j = 0; j < m.states.size(); ++j) {
      int s = first_state[k] + static_cast<int>(j);
      owner[s] = static_cast<int>(k);
      local[s] = static_cast<int>(j);
      pool[s] = m.states[j];
    }
  }
  std::vector<StateDensity> gauss;
  gauss.reserve(static_cast<std::size_t>(S));
  for (int s = 0; s < S; ++s) gauss.emplace_back(set.states[pool[s]], set.options);
  // Skipping instance k costs this much (kNone: it cannot be skipped).
  std::vector<double> skip(seq.size(), kNone);
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const Model& m = set.models[seq[k].model];
    const Transitions& tr = set.transitions[m.trans];
    skip[k] = seq[k].optional ? 0.0 : log_or_none(tr.at(0, m.num_states() - 1));
  }
  // Entering instance k (from before it): state j with a_{1,j+2}.
  auto entry = [&](std::size_t k, std::size_t j) {
    const Model& m = set.models[seq[k].model];
    return log_or_none(set.transitions[m.trans].at(0, static_cast<int>(j) + 1));
  };
  // Instances reachable after leaving instance k (k = -1: the start), with the skip costs.
  auto reachable = [&](long k) {
    std::vector<std::pair<std::size_t, double>> out;
    double cost = 0;
    for (std::size_t n = static_cast<std::size_t>(k + 1); n < seq.size(); ++n) {
      out.push_back({n, cost});
      if (skip[n] == kNone) break;
      cost += skip[n];
    }
    return out;
  };
  auto can_finish_after = [&](long k) {  // every instance after k skippable: its cost
    double cost = 0;
    for (std::size_t n = static_cast<std::size_t>(k + 1); n < seq.size(); ++n) {
      if (skip[n] == kNone) return kNone;
      cost += skip[n];
    }
    return cost;
  };

  // Incoming edges and start/final scores of every flat state.
  std::vector<std::vector<Edge>> in(S);
  std::vector<double> start(S, kNone), final(S, kNone);
  for (auto [n, c] : reachable(-1))
    for (std::size_t j = 0; j < set.models[seq[n].model].states.size(); ++j) {
      int s = first_state[n] + static_cast<int>(j);
      start[s] = std::max(start[s], c + entry(n, j));
    }
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const Model& m = set.models[seq[k].model];
    const Transitions& tr = set.transitions[m.trans];
    const int N = m.num_states();
    for (int i = 1; i < N - 1; ++i) {
      const int si = first_state[k] + i - 1;
      for (int j = 1; j < N - 1; ++j)
        if (double a = log_or_none(tr.at(i, j)); a != kNone) in[first_state[k] + j - 1].push_back({si, a});
      const double out = log_or_none(tr.at(i, N - 1));
      if (out == kNone) continue;
      for (auto [n, c] : reachable(static_cast<long>(k)))
        for (std::size_t j = 0; j < set.models[seq[n].model].states.size(); ++j)
          if (double e = entry(n, j); e != kNone) in[first_state[n] + static_cast<int>(j)].push_back({si, out + c + e});
      if (double f = can_finish_after(static_cast<long>(k)); f != kNone) final[si] = out + f;
    }
  }

  // Token passing. back[t * S + s]: the state at t - 1 on the best path into s at t.
  std::vector<int> back(T * S, -1);
  std::vector<double> score(S, kNone), next(S), emit(S);
  for (std::size_t t = 0; t < T; ++t) {
    const float* x = feats.frame(t);
    double best = kNone;
    for (int s = 0; s < S; ++s) {
      double b = kNone;
      int arg = -1;
      if (t == 0) {
        b = start[s];
      } else {
        for (const Edge& e : in[s])
          if (score[e.from] != kNone && score[e.from] + e.cost > b) {
            b = score[e.from] + e.cost;
            arg = e.from;
          }
      }
      if (b != kNone) {
        emit[s] = gauss[s].log_density(x);
        b += emit[s];
      }
      next[s] = b;
      back[t * S + s] = arg;
      best = std::max(best, b);
    }
    if (best == kNone) throw Error(name, "frame " + std::to_string(t), "no path reaches this frame (beam too narrow?)");
    for (int s = 0; s < S; ++s)
      if (next[s] != kNone && next[s] < best - beam) next[s] = kNone;
    score.swap(next);
  }
  double total = kNone;
  int arg = -1;
  for (int s = 0; s < S; ++s)
    if (score[s] != kNone && final[s] != kNone && score[s] + final[s] > total) {
      total = score[s] + final[s];
      arg = s;
    }
  if (arg < 0)
    throw Error(name, "",
                std::to_string(T) + " frames cannot hold the " + std::to_string(seq.size()) +
                    " models of the transcript (or the beam pruned the end away)");

  std::vector<int> path(T);
  for (std::size_t t = T; t-- > 0;) {
    path[t] = arg;
    arg = back[t * S + arg];
  }
  // Per-frame log likelihoods for the segment scores.
  Alignment a;
  a.log_likelihood = total;
  for (std::size_t t = 0; t < T; ++t) {
    const int s = path[t];
    const double ll = gauss[s].log_density(feats.frame(t));
    const auto k = static_cast<std::size_t>(owner[s]);
    if (a.items.empty() || a.items.back().item != k || (t > 0 && local[path[t - 1]] > local[s])) {
      AlignedItem it;
      it.item = k;
      it.first = t;
      a.items.push_back(it);
    }
    AlignedItem& it = a.items.back();
    it.last = t + 1;
    it.log_likelihood += ll;
    if (it.states.empty() || t == 0 || path[t - 1] != s) it.states.push_back({t, t, 0.0});
    it.states.back().last = t + 1;
    it.states.back().log_likelihood += ll;
  }
  return a;
}

}  // namespace glossa::hmm
