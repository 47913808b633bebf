// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/initialise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "glossa/util/error.h"
#include "htk_float.h"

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
      delta[t * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = best + set.states[m.states[j]].gaussian().log_density(x);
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

// HInit's arithmetic (HInit.c), single precision throughout: the model as HInit holds it, in
// floats, with a float gConst per state and float log transitions. Made once per pass.
struct FloatModel {
  std::size_t D = 0;
  int n = 0, N = 0;  // emitting states; all states (HTK's numbering less one)
  std::vector<float> mean, var, gconst, log_a;

  FloatModel(const ModelSet& set, const Model& m) : D(static_cast<std::size_t>(set.vecsize())), n(static_cast<int>(m.states.size())) {
    const Transitions& tr = set.transitions[m.trans];
    N = tr.n;
    for (int j = 0; j < n; ++j) {
      const Gaussian& s = set.states[m.states[j]].gaussian();
      for (std::size_t d = 0; d < D; ++d) {
        mean.push_back(static_cast<float>(s.mean[d]));
        var.push_back(static_cast<float>(s.var[d]));
      }
      gconst.push_back(htk::diag_gconst(&var[var.size() - D], D));
    }
    for (double a : tr.a)
      log_a.push_back(a > 0 ? static_cast<float>(std::log(static_cast<double>(static_cast<float>(a))))
                            : -std::numeric_limits<float>::infinity());
  }
  float a(int i, int j) const { return log_a[static_cast<std::size_t>(i * N + j)]; }
  float outp(int j, const float* x) const {
    const std::size_t k = static_cast<std::size_t>(j) * D;
    return htk::diag_outp(gconst[static_cast<std::size_t>(j)], &mean[k], &var[k], x, D);
  }
};

// A segment's score and its best path in HInit's float Viterbi, the predecessor with the lower
// state winning a tie, as HInit's loop finds it; -inf if no path fits.
float float_viterbi(const FloatModel& fm, const Segment& seg, std::vector<int>& path) {
  const float neg_inf = -std::numeric_limits<float>::infinity();
  const int n = fm.n;
  const std::size_t T = seg.length(), N = static_cast<std::size_t>(n);
  std::vector<float> last(N), here(N);
  std::vector<int> from(T * N, -1);
  // the best emitting predecessor of `to` (HTK's state number) from the scores in `last`
  auto best_into = [&](int to, int& arg) {
    float best = neg_inf;
    arg = -1;
    for (int i = 0; i < n; ++i) {
      const float a = fm.a(i + 1, to);
      const float v = a == neg_inf || last[static_cast<std::size_t>(i)] == neg_inf ? neg_inf : a + last[static_cast<std::size_t>(i)];
      if (arg < 0 || v > best) {
        best = v;
        arg = i;
      }
    }
    return best;
  };
  for (int j = 0; j < n; ++j) {
    const float a = fm.a(0, j + 1);
    last[static_cast<std::size_t>(j)] = a == neg_inf ? neg_inf : a + fm.outp(j, seg.feats->frame(seg.first));
  }
  for (std::size_t t = 1; t < T; ++t) {
    const float* x = seg.feats->frame(seg.first + t);
    for (int j = 0; j < n; ++j) {
      int arg;
      const float best = best_into(j + 1, arg);
      here[static_cast<std::size_t>(j)] = best == neg_inf ? neg_inf : best + fm.outp(j, x);
      from[t * N + static_cast<std::size_t>(j)] = arg;
    }
    std::swap(last, here);
  }
  int arg;
  const float best = best_into(n + 1, arg);
  if (best == neg_inf) return best;
  path.assign(T, 0);
  for (std::size_t t = T; t-- > 0;) {
    path[t] = arg;
    arg = from[t * N + static_cast<std::size_t>(arg)];
  }
  return best;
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
    Gaussian& s = set.states[m.states[j]].gaussian();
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

// HInit's estimates from hard assignments, in its float arithmetic: the uniform start a state's
// mean as a float sum over its count and its variance the double sum of squared deviations
// from that mean over the count; later passes accumulate deviations from the old mean in float
// (new mean = old + sum/n, variance = sum of squares/n - (new - old)^2), and transitions are
// the counts over each row's.
void estimate_float(ModelSet& set, const Model& m, const std::vector<Segment>& segs, const std::vector<std::vector<int>>& paths,
                    const InitOptions& o, bool uniform) {
  const std::size_t D = static_cast<std::size_t>(set.vecsize());
  const int n = static_cast<int>(m.states.size());
  const std::size_t N = static_cast<std::size_t>(n);
  std::vector<float> occ(N, 0), mu(N * D, 0), va(N * D, 0);
  std::vector<double> sq(N * D, 0);
  Transitions& tr = set.transitions[m.trans];
  std::vector<float> count(tr.a.size(), 0), row(static_cast<std::size_t>(tr.n), 0);
  std::vector<float> mean(N * D);
  for (std::size_t j = 0; j < N; ++j)
    for (std::size_t d = 0; d < D; ++d) mean[j * D + d] = static_cast<float>(set.states[m.states[j]].gaussian().mean[d]);
  auto frames = [&](auto&& visit) {
    for (std::size_t k = 0; k < segs.size(); ++k)
      for (std::size_t t = 0; t < paths[k].size(); ++t)
        visit(static_cast<std::size_t>(paths[k][t]), segs[k].feats->frame(segs[k].first + t));
  };
  if (uniform) {
    frames([&](std::size_t j, const float* x) {
      occ[j] += 1;
      for (std::size_t d = 0; d < D; ++d) mu[j * D + d] += x[d];
    });
    for (std::size_t j = 0; j < N; ++j)
      if (occ[j] > 0)
        for (std::size_t d = 0; d < D; ++d) mean[j * D + d] = mu[j * D + d] / occ[j];
    frames([&](std::size_t j, const float* x) {
      for (std::size_t d = 0; d < D; ++d) {
        const double e = static_cast<double>(x[d]) - mean[j * D + d];
        sq[j * D + d] += e * e;
      }
    });
  } else {
    frames([&](std::size_t j, const float* x) {
      occ[j] += 1;
      for (std::size_t d = 0; d < D; ++d) {
        const float e = x[d] - mean[j * D + d];
        mu[j * D + d] += e;
        va[j * D + d] += e * e;
      }
    });
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const std::vector<int>& p = paths[k];
      if (p.empty()) continue;
      int last = 0;
      for (std::size_t t = 0; t < p.size(); ++t) {
        const int s = p[t] + 1;
        row[static_cast<std::size_t>(last)] += 1;
        count[static_cast<std::size_t>(last * tr.n + s)] += 1;
        last = s;
      }
      row[static_cast<std::size_t>(last)] += 1;
      count[static_cast<std::size_t>(last * tr.n + tr.n - 1)] += 1;
    }
  }
  const std::vector<double>* vfloor = set.variance_floor();
  for (std::size_t j = 0; j < N; ++j) {
    if (occ[j] == 0) continue;  // no frames: keep
    Gaussian& s = set.states[m.states[j]].gaussian();
    for (std::size_t d = 0; d < D; ++d) {
      const float floor = static_cast<float>(floor_of(vfloor, o.min_variance, d));
      float mean_new = mean[j * D + d], v;
      if (uniform) {
        v = static_cast<float>(sq[j * D + d] / occ[j]);
      } else {
        mean_new = mean[j * D + d] + mu[j * D + d] / occ[j];
        const float shift = mean_new - mean[j * D + d];
        v = va[j * D + d] / occ[j] - shift * shift;
      }
      if (v < floor) v = floor;
      if (!(v > 0)) v = static_cast<float>(std::max(s.var[d] * 1e-3, 1e-10));  // a constant dimension and no floor
      s.mean[d] = mean_new;
      s.var[d] = v;
    }
  }
  if (uniform) return;
  for (int i = 0; i < tr.n - 1; ++i) {
    const float occi = row[static_cast<std::size_t>(i)];
    if (!(occi > 0)) continue;
    float sum = 0;
    std::vector<float> x(static_cast<std::size_t>(tr.n), 0);
    for (int j = 1; j < tr.n; ++j) {
      x[static_cast<std::size_t>(j)] = count[static_cast<std::size_t>(i * tr.n + j)] / occi;
      sum += x[static_cast<std::size_t>(j)];
    }
    for (int j = 1; j < tr.n; ++j) tr.at(i, j) = x[static_cast<std::size_t>(j)] / sum;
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
  // HInit's own arithmetic, unless glossa's double-precision alternatives are asked for
  const bool htk = !o.convergence.exact && !(o.convergence.relative_epsilon > 0);
  if (htk)
    estimate_float(set, m, usable, paths, o, true);
  else
    estimate(set, m, usable, paths, o, false);
  ConvergenceTest test(o.convergence);
  for (int it = 1; it <= o.max_iterations; ++it) {
    double total = 0;
    std::vector<std::vector<int>> next(usable.size());
    const std::optional<FloatModel> fm = htk ? std::optional<FloatModel>(std::in_place, set, m) : std::nullopt;
    for (std::size_t k = 0; k < usable.size(); ++k) {
      double ll = htk ? static_cast<double>(float_viterbi(*fm, usable[k], next[k])) : viterbi(set, m, usable[k], next[k]);
      if (ll == kNegInf) {
        next[k] = paths[k];  // keep the old assignment for a segment that no longer aligns
        continue;
      }
      total += ll;
      test.add_segment(ll);
    }
    r.iterations = it;
    r.log_likelihood_per_frame = total / static_cast<double>(r.frames);
    r.history.push_back(r.log_likelihood_per_frame);
    const bool converged = test.end_pass(static_cast<long long>(usable.size()), r.log_likelihood_per_frame);
    r.per_segment.push_back(test.average());
    if (converged) break;  // HInit keeps the models of the pass before
    paths = std::move(next);
    if (htk)
      estimate_float(set, m, usable, paths, o, false);
    else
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
    s.gaussian().mean = g.mean;
    s.gaussian().var = g.var;
  }
  std::vector<double> floor(g.var);
  for (double& v : floor) v *= floor_fraction;
  set.variance_floors["varFloor1"] = floor;
}

}  // namespace glossa::hmm
