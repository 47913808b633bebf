// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/initialise.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

double safe_log(double p) { return p > 0 ? std::log(p) : kNegInf; }

// State of each frame of the segment (0-based emitting index) by Viterbi; returns the log
// likelihood, or -inf if no path fits.
double viterbi(const ModelSet& set, const Model& m, const Segment& seg, std::vector<int>& path) {
  const Transitions& tr = set.transitions[m.trans];
  const int n = static_cast<int>(m.states.size());
  const std::size_t T = seg.length();
  std::vector<double> delta(T * static_cast<std::size_t>(n), kNegInf);
  std::vector<int> from(T * static_cast<std::size_t>(n), -1);
  for (std::size_t t = 0; t < T; ++t) {
    const float* x = seg.feats->frame(seg.first + t);
    for (int j = 0; j < n; ++j) {
      double best = kNegInf;
      int arg = -1;
      if (t == 0) {
        best = safe_log(tr.at(0, j + 1));
      } else {
        for (int i = 0; i < n; ++i) {
          const double v = delta[(t - 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] + safe_log(tr.at(i + 1, j + 1));
          if (v > best) {
            best = v;
            arg = i;
          }
        }
      }
      if (best == kNegInf) continue;
      delta[t * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = best + set.states[m.states[j]].log_density(x);
      from[t * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = arg;
    }
  }
  double best = kNegInf;
  int arg = -1;
  for (int i = 0; i < n; ++i) {
    const double v = delta[(T - 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] + safe_log(tr.at(i + 1, n + 1));
    if (v > best) {
      best = v;
      arg = i;
    }
  }
  if (arg < 0) return kNegInf;
  path.assign(T, 0);
  for (std::size_t t = T; t-- > 0;) {
    path[t] = arg;
    arg = from[t * static_cast<std::size_t>(n) + static_cast<std::size_t>(arg)];
  }
  return best;
}

// The score of a segment's path as HInit's single-precision Viterbi sums it: the model's values
// as floats, DOutP's float sum (from a float gConst), each transition's log and each frame's
// output added in float. HInit's convergence is decided on these numbers.
float htk_path_score(const ModelSet& set, const Model& m, const Segment& seg, const std::vector<int>& path) {
  const Transitions& tr = set.transitions[m.trans];
  const std::size_t D = static_cast<std::size_t>(set.vecsize());
  const int n = static_cast<int>(m.states.size());
  std::vector<float> gconst(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const State& s = set.states[m.states[j]];
    float sum = static_cast<float>(static_cast<double>(D) * std::log(2 * 3.14159265358979));  // HTK's TPI
    for (std::size_t d = 0; d < D; ++d) sum += static_cast<float>(std::log(static_cast<double>(static_cast<float>(s.var[d]))));
    gconst[static_cast<std::size_t>(j)] = sum;
  }
  auto outp = [&](int j, const float* x) {
    const State& s = set.states[m.states[j]];
    float sum = gconst[static_cast<std::size_t>(j)];
    for (std::size_t d = 0; d < D; ++d) {
      const float xmm = x[d] - static_cast<float>(s.mean[d]);
      sum += xmm * xmm / static_cast<float>(s.var[d]);
    }
    return static_cast<float>(-0.5 * sum);
  };
  auto log_a = [&](int i, int j) { return static_cast<float>(std::log(tr.at(i, j))); };
  float p = log_a(0, path.front() + 1) + outp(path.front(), seg.feats->frame(seg.first));
  for (std::size_t t = 1; t < path.size(); ++t) {
    const float best = log_a(path[t - 1] + 1, path[t] + 1) + p;
    p = best + outp(path[t], seg.feats->frame(seg.first + t));
  }
  return log_a(path.back() + 1, n + 1) + p;
}

// HTK's SetVFloor: the set's varFloor1 where it has one, else the minimum variance.
double floor_of(const std::vector<double>* vfloor, double min_variance, std::size_t d) { return vfloor ? (*vfloor)[d] : min_variance; }

// Means and variances (and, with `transitions`, the transitions) from hard assignments.
void estimate(ModelSet& set, const Model& m, const std::vector<Segment>& segs, const std::vector<std::vector<int>>& paths,
              const InitOptions& o, bool transitions) {
  const std::size_t D = static_cast<std::size_t>(set.vecsize());
  const int n = static_cast<int>(m.states.size());
  std::vector<double> occ(static_cast<std::size_t>(n), 0), sum(static_cast<std::size_t>(n) * D, 0), sq(static_cast<std::size_t>(n) * D, 0);
  Transitions& tr = set.transitions[m.trans];
  std::vector<double> count(tr.a.size(), 0);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const std::vector<int>& p = paths[k];
    if (p.empty()) continue;
    count[p.front() + 1] += 1;
    for (std::size_t t = 0; t < p.size(); ++t) {
      const std::size_t j = static_cast<std::size_t>(p[t]);
      const float* x = segs[k].feats->frame(segs[k].first + t);
      occ[j] += 1;
      for (std::size_t d = 0; d < D; ++d) {
        sum[j * D + d] += x[d];
        sq[j * D + d] += static_cast<double>(x[d]) * x[d];
      }
      const int next = t + 1 < p.size() ? p[t + 1] + 1 : n + 1;
      count[(p[t] + 1) * tr.n + next] += 1;
    }
  }
  const std::vector<double>* vfloor = set.variance_floor();
  for (int j = 0; j < n; ++j) {
    if (occ[j] == 0) continue;  // no frames: keep
    State& s = set.states[m.states[j]];
    const double N = occ[j];
    for (std::size_t d = 0; d < D; ++d) {
      const double mu = sum[static_cast<std::size_t>(j) * D + d] / N;
      double v = sq[static_cast<std::size_t>(j) * D + d] / N - mu * mu;
      const double floor = floor_of(vfloor, o.min_variance, d);
      if (v < floor) v = floor;
      if (!(v > 0)) v = std::max(s.var[d] * 1e-3, 1e-10);  // a constant dimension and no floor: HTK would write 0
      s.mean[d] = mu;
      s.var[d] = v;
    }
  }
  if (!transitions) return;
  for (int i = 0; i < tr.n - 1; ++i) {
    double rowsum = 0;
    for (int j = 0; j < tr.n; ++j)
      if (tr.at(i, j) > 0) rowsum += count[i * tr.n + j];
    if (!(rowsum > 0)) continue;
    for (int j = 0; j < tr.n; ++j)
      if (tr.at(i, j) > 0) tr.at(i, j) = count[i * tr.n + j] / rowsum;
  }
}

}  // namespace

InitReport segmental_kmeans(ModelSet& set, int model, const std::vector<Segment>& segments, const InitOptions& o) {
  const Model& m = set.models[model];
  const Transitions& tr = set.transitions[m.trans];
  if (min_duration(tr) < 0) throw Error("model " + m.name + ": its exit cannot be reached");
  const int n = static_cast<int>(m.states.size());
  InitReport r;
  std::vector<Segment> usable;
  for (const Segment& s : segments) {
    if (static_cast<int>(s.length()) < std::max(n, 1)) {  // HInit: at least one frame per emitting state
      r.warnings.push_back(s.where + ": segment of " + std::to_string(s.length()) + " frames is shorter than the " +
                           std::to_string(std::max(n, 1)) + " model " + m.name + " needs: skipped");
      continue;
    }
    usable.push_back(s);
  }
  if (static_cast<int>(usable.size()) < o.min_examples)
    throw Error("phone " + m.name + ": " + std::to_string(usable.size()) + " usable examples, fewer than the " +
                std::to_string(o.min_examples) + " required (-m)");
  r.segments = static_cast<int>(usable.size());
  for (const Segment& s : usable) r.frames += static_cast<long long>(s.length());

  // Uniform segmentation, as HInit's float arithmetic cuts it: frame j goes to state
  // (int)(j / (L / n)).
  std::vector<std::vector<int>> paths(usable.size());
  for (std::size_t k = 0; k < usable.size(); ++k) {
    const std::size_t L = usable[k].length();
    const float per_state = static_cast<float>(L) / static_cast<float>(n);
    paths[k].resize(L);
    for (std::size_t t = 0; t < L; ++t) paths[k][t] = std::min(n - 1, static_cast<int>(static_cast<float>(t) / per_state));
  }
  estimate(set, m, usable, paths, o, false);
  ConvergenceTest test(o.convergence);
  for (int it = 1; it <= o.max_iterations; ++it) {
    double total = 0;
    std::vector<std::vector<int>> next(usable.size());
    for (std::size_t k = 0; k < usable.size(); ++k) {
      double ll = viterbi(set, m, usable[k], next[k]);
      if (ll == kNegInf) {
        next[k] = paths[k];  // keep the old assignment for a segment that no longer aligns
        continue;
      }
      total += ll;
      test.add_segment(o.convergence.exact ? ll : htk_path_score(set, m, usable[k], next[k]));
    }
    r.iterations = it;
    r.log_likelihood_per_frame = total / static_cast<double>(r.frames);
    r.history.push_back(r.log_likelihood_per_frame);
    const bool converged = test.end_pass(static_cast<long long>(usable.size()), r.log_likelihood_per_frame);
    r.per_segment.push_back(test.average());
    if (converged) break;  // HInit keeps the models of the pass before
    paths = std::move(next);
    estimate(set, m, usable, paths, o, true);
    ++r.updates;
  }
  return r;
}

GlobalStats global_stats(const std::vector<const io::ParamFile*>& data) {
  GlobalStats g;
  if (data.empty()) throw Error("no training data");
  const std::size_t D = static_cast<std::size_t>(data.front()->dim);
  std::vector<double> sum(D, 0), sq(D, 0);
  for (const io::ParamFile* p : data)
    for (std::size_t t = 0; t < p->frames(); ++t)
      for (std::size_t d = 0; d < D; ++d) {
        const double x = p->frame(t)[d];
        sum[d] += x;
        sq[d] += x * x;
      }
  for (const io::ParamFile* p : data) g.frames += static_cast<long long>(p->frames());
  if (g.frames < 2) throw Error("need at least two frames for a global variance");
  for (std::size_t d = 0; d < D; ++d) {
    const double mu = sum[d] / static_cast<double>(g.frames);
    g.mean.push_back(mu);
    g.var.push_back(std::max(sq[d] / static_cast<double>(g.frames) - mu * mu, 0.0));
    if (!(g.var.back() > 0)) throw Error("dimension " + std::to_string(d) + " is constant over the data: no variance");
  }
  return g;
}

void flat_start(ModelSet& set, const GlobalStats& g, double floor_fraction) {
  for (State& s : set.states) {
    s.mean = g.mean;
    s.var = g.var;
  }
  std::vector<double> floor(g.var);
  for (double& v : floor) v *= floor_fraction;
  set.variance_floors["varFloor1"] = floor;
}

}  // namespace glossa::hmm
