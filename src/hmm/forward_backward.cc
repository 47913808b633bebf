// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/forward_backward.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glossa/util/error.h"

namespace glossa::hmm {

ForwardBackward::ForwardBackward(const ModelSet& set) : set_(set) {
  for (const State& s : set.states) {
    gconst_.push_back(s.gconst());
    std::vector<double> iv(s.var.size());
    for (std::size_t d = 0; d < iv.size(); ++d) iv[d] = 1.0 / s.var[d];
    inv_var_.push_back(std::move(iv));
  }
}

namespace {

// One model's place in the composite: its emitting states occupy [offset, offset + n).
struct Segment {
  const Transitions* t;
  int n;  // emitting states
  std::size_t offset;
  double tee;  // a_{1,N}: entry straight to exit
};

}  // namespace

std::optional<double> ForwardBackward::accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last,
                                                  const std::vector<int>& models, double beam, Accumulators& acc) const {
  return accumulate(feats, first, last, models, beam, acc, {});
}

std::optional<double> ForwardBackward::accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last,
                                                  const std::vector<int>& models, double beam, Accumulators& acc,
                                                  const OccupancyObserver& observe) const {
  if (last <= first || models.empty()) return std::nullopt;
  const std::size_t T = last - first, Q = models.size();
  const std::size_t D = static_cast<std::size_t>(set_.vecsize());
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();

  // The composite model: model q's emitting states occupy [offset, offset + n).
  std::vector<Segment> seg(Q);
  std::vector<int> pool_of;  // composite state -> pool state
  std::size_t S = 0;
  for (std::size_t q = 0; q < Q; ++q) {
    const Model& m = set_.models[models[q]];
    const Transitions& tr = set_.transitions[m.trans];
    seg[q] = {&tr, static_cast<int>(m.states.size()), S, tr.at(0, tr.n - 1)};
    pool_of.insert(pool_of.end(), m.states.begin(), m.states.end());
    S += m.states.size();
  }
  auto log_density = [&](std::size_t t, std::size_t s) {
    const std::size_t p = static_cast<std::size_t>(pool_of[s]);
    const float* x = feats.frame(first + t);
    const State& st = set_.states[p];
    const double* iv = inv_var_[p].data();
    double q = 0;
    for (std::size_t d = 0; d < D; ++d) {
      const double e = x[d] - st.mean[d];
      q += e * e * iv[d];
    }
    return -0.5 * (gconst_[p] + q);
  };

  // Forward. A[t*S + s] scaled so that each frame sums to 1; ent[t*(Q+1) + q] is the
  // probability of entering model q before frame t in frame t-1's scale (ent[.. + Q]: the end).
  // Only models [lo[t], hi[t]] have forward mass at frame t: where the mass has underflowed
  // (or the beam cut it), nothing is computed, not even the state's output probability; A and
  // logb hold values only inside that band.
  std::vector<double> A(T * S), logb(T * S), ent((T + 1) * (Q + 1), 0.0), m(T), c(T);
  std::vector<std::size_t> lo(T), hi(T);
  const double prune = beam > 0 ? std::exp(-beam) : 0.0;
  ent[0] = 1.0;
  for (std::size_t q = 1; q <= Q; ++q) ent[q] = ent[q - 1] * seg[q - 1].tee;
  std::vector<double> v(S);
  auto in_band = [&](std::size_t t, std::size_t q) { return q >= lo[t] && q <= hi[t]; };
  for (std::size_t t = 0; t < T; ++t) {
    const double* e = &ent[t * (Q + 1)];
    std::size_t qlo = Q, qhi = 0;
    for (std::size_t q = 0; q < Q; ++q)
      if (e[q] > 0) {
        qlo = std::min(qlo, q);
        qhi = q;
      }
    if (t > 0 && lo[t - 1] <= hi[t - 1]) {
      qlo = std::min(qlo, lo[t - 1]);
      qhi = std::max(qhi, hi[t - 1]);
    }
    if (qlo > qhi) return std::nullopt;
    double best = kNegInf;
    for (std::size_t q = qlo; q <= qhi; ++q) {
      const Segment& g = seg[q];
      const bool had = t > 0 && in_band(t - 1, q);
      for (int j = 1; j <= g.n; ++j) {
        double pred = e[q] * g.t->at(0, j);
        if (had)
          for (int i = 1; i <= g.n; ++i) pred += A[(t - 1) * S + g.offset + static_cast<std::size_t>(i - 1)] * g.t->at(i, j);
        const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
        if (pred > 0) {
          logb[t * S + s] = log_density(t, s);
          v[s] = std::log(pred) + logb[t * S + s];
        } else {
          v[s] = kNegInf;
        }
        best = std::max(best, v[s]);
      }
    }
    if (!std::isfinite(best)) return std::nullopt;
    double sum = 0;
    std::size_t nlo = Q, nhi = 0;
    for (std::size_t q = qlo; q <= qhi; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) {
        double a = v[s] == kNegInf ? 0.0 : std::exp(v[s] - best);
        if (a < prune) a = 0;
        A[t * S + s] = a;
        sum += a;
        if (a > 0) {
          nlo = std::min(nlo, q);
          nhi = q;
        }
      }
    lo[t] = nlo;
    hi[t] = nhi;
    m[t] = best;
    c[t] = sum;
    for (std::size_t q = nlo; q <= nhi && nlo <= nhi; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) A[t * S + s] /= sum;
    // Exits after frame t become entries before frame t+1 (tees pass straight through).
    double* next = &ent[(t + 1) * (Q + 1)];
    next[0] = 0;
    for (std::size_t q = 0; q < Q; ++q) {
      const Segment& g = seg[q];
      double ex = 0;
      if (in_band(t, q))
        for (int i = 1; i <= g.n; ++i) ex += A[t * S + g.offset + static_cast<std::size_t>(i - 1)] * g.t->at(i, g.n + 1);
      next[q + 1] = ex + next[q] * g.tee;
    }
  }
  const double final = ent[T * (Q + 1) + Q];
  if (!(final > 0)) return std::nullopt;
  double log_like = std::log(final);
  for (std::size_t t = 0; t < T; ++t) log_like += m[t] + std::log(c[t]);

  // Backward, accumulating as we go. W(t, s) = b~_t(s) / c_t turns B_{t} into the next frame's
  // scale. Bnext and Wnext hold values for the models in frame t+1's band only.
  std::vector<double> B(S, 0.0), Bnext(S, 0.0), Wnext(S, 0.0), xB(Q), eB(Q + 1);
  const double inv_final = 1.0 / final;
  for (std::size_t t1 = T + 1; t1-- > 0;) {  // t1 = t + 1 runs T .. 0; t = t1 - 1 runs T-1 .. -1
    const bool has_next = t1 < T;            // frame t+1 exists
    if (has_next)
      for (std::size_t q = lo[t1]; q <= hi[t1]; ++q)
        for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s)
          Wnext[s] = A[t1 * S + s] > 0 ? std::exp(logb[t1 * S + s] - m[t1]) / c[t1] : 0.0;
    auto next_band = [&](std::size_t q) { return has_next && in_band(t1, q); };
    // Exit and entry values around the boundary between frame t and t+1.
    eB[Q] = 0;
    for (std::size_t q = Q; q-- > 0;) {
      const Segment& g = seg[q];
      xB[q] = q + 1 < Q ? eB[q + 1] : (t1 == T ? 1.0 : 0.0);
      double in = 0;
      if (next_band(q))
        for (int j = 1; j <= g.n; ++j) {
          const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
          in += g.t->at(0, j) * Wnext[s] * Bnext[s];
        }
      eB[q] = in + g.tee * xB[q];
    }
    // Entries before frame t+1 and tees between t and t+1.
    const double* e = &ent[t1 * (Q + 1)];
    for (std::size_t q = 0; q < Q; ++q) {
      const Segment& g = seg[q];
      if (e[q] == 0) continue;
      std::vector<double>& ta = acc.trans[set_.models[models[q]].trans];
      const int n = g.t->n;
      if (next_band(q))
        for (int j = 1; j <= g.n; ++j) {
          const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
          ta[j] += e[q] * g.t->at(0, j) * Wnext[s] * Bnext[s] * inv_final;
        }
      if (g.tee > 0) ta[n - 1] += e[q] * g.tee * xB[q] * inv_final;
    }
    if (t1 == 0) break;
    const std::size_t t = t1 - 1;
    const float* x = feats.frame(first + t);
    for (std::size_t q = lo[t]; q <= hi[t]; ++q) {
      const Segment& g = seg[q];
      std::vector<double>& ta = acc.trans[set_.models[models[q]].trans];
      const int n = g.t->n;
      const bool onward = next_band(q);
      for (int i = 1; i <= g.n; ++i) {
        const std::size_t si = g.offset + static_cast<std::size_t>(i - 1);
        const double a = A[t * S + si];
        if (a == 0) {
          B[si] = 0;
          continue;
        }
        double b = g.t->at(i, n - 1) * xB[q];
        ta[i * n + n - 1] += a * g.t->at(i, n - 1) * xB[q] * inv_final;
        if (onward)
          for (int j = 1; j <= g.n; ++j) {
            const std::size_t sj = g.offset + static_cast<std::size_t>(j - 1);
            const double w = g.t->at(i, j) * Wnext[sj] * Bnext[sj];
            b += w;
            ta[i * n + j] += a * w * inv_final;
          }
        B[si] = b;
        const double gamma = a * b * inv_final;
        if (gamma <= 0) continue;
        const std::size_t p = static_cast<std::size_t>(pool_of[si]);
        acc.occ[p] += gamma;
        if (observe) observe(first + t, static_cast<int>(p), gamma);
        double* sum = acc.sum_of(p);
        double* sq = acc.sq_of(p);
        for (std::size_t d = 0; d < D; ++d) {
          sum[d] += gamma * x[d];
          sq[d] += gamma * x[d] * x[d];
        }
      }
    }
    std::swap(B, Bnext);
  }
  for (int q : models) acc.examples[q] += 1;
  acc.log_likelihood += log_like;
  acc.frames += static_cast<long long>(T);
  acc.utterances += 1;
  return log_like;
}

}  // namespace glossa::hmm
