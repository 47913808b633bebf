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
  int n;                     // emitting states
  std::size_t offset;
  double tee;                // a_{1,N}: entry straight to exit
};

}  // namespace

std::optional<double> ForwardBackward::accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last,
                                                  const std::vector<int>& models, double beam,
                                                  Accumulators& acc) const {
  if (last <= first || models.empty()) return std::nullopt;
  const std::size_t T = last - first, Q = models.size();
  const std::size_t D = static_cast<std::size_t>(set_.vecsize());

  // The composite model and the distinct pooled states it uses.
  std::vector<Segment> seg(Q);
  std::vector<int> pool_of;   // composite state -> pool state
  std::vector<int> col_of;    // composite state -> emission column
  std::vector<int> cols;      // emission column -> pool state
  std::vector<int> col_index(set_.states.size(), -1);
  std::size_t S = 0;
  for (std::size_t q = 0; q < Q; ++q) {
    const Model& m = set_.models[static_cast<std::size_t>(models[q])];
    const Transitions& tr = set_.transitions[static_cast<std::size_t>(m.trans)];
    seg[q] = {&tr, static_cast<int>(m.states.size()), S, tr.at(0, tr.n - 1)};
    for (int p : m.states) {
      pool_of.push_back(p);
      if (col_index[static_cast<std::size_t>(p)] < 0) {
        col_index[static_cast<std::size_t>(p)] = static_cast<int>(cols.size());
        cols.push_back(p);
      }
      col_of.push_back(col_index[static_cast<std::size_t>(p)]);
    }
    S += m.states.size();
  }
  const std::size_t C = cols.size();

  // log b_j(o_t) per column.
  std::vector<double> logb(T * C);
  for (std::size_t t = 0; t < T; ++t) {
    const float* x = feats.frame(first + t);
    for (std::size_t c = 0; c < C; ++c) {
      const State& s = set_.states[static_cast<std::size_t>(cols[c])];
      const double* iv = inv_var_[static_cast<std::size_t>(cols[c])].data();
      double q = 0;
      for (std::size_t d = 0; d < D; ++d) {
        const double e = x[d] - s.mean[d];
        q += e * e * iv[d];
      }
      logb[t * C + c] = -0.5 * (gconst_[static_cast<std::size_t>(cols[c])] + q);
    }
  }

  // Forward. A[t*S + s] scaled so that each frame sums to 1; ent[t*(Q+1) + q] is the
  // probability of entering model q before frame t in frame t-1's scale (ent[.. + Q]: the end).
  std::vector<double> A(T * S, 0.0), ent((T + 1) * (Q + 1), 0.0), m(T), c(T);
  const double prune = beam > 0 ? std::exp(-beam) : 0.0;
  ent[0] = 1.0;
  for (std::size_t q = 1; q <= Q; ++q) ent[q] = ent[q - 1] * seg[q - 1].tee;
  std::vector<double> v(S);
  for (std::size_t t = 0; t < T; ++t) {
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < Q; ++q) {
      const Segment& g = seg[q];
      const double e = ent[t * (Q + 1) + q];
      for (int j = 1; j <= g.n; ++j) {
        double pred = e * g.t->at(0, j);
        if (t > 0)
          for (int i = 1; i <= g.n; ++i) pred += A[(t - 1) * S + g.offset + static_cast<std::size_t>(i - 1)] * g.t->at(i, j);
        const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
        v[s] = pred > 0 ? std::log(pred) + logb[t * C + static_cast<std::size_t>(col_of[s])]
                        : -std::numeric_limits<double>::infinity();
        best = std::max(best, v[s]);
      }
    }
    if (!std::isfinite(best)) return std::nullopt;
    double sum = 0;
    for (std::size_t s = 0; s < S; ++s) {
      double a = std::exp(v[s] - best);
      if (a < prune) a = 0;
      A[t * S + s] = a;
      sum += a;
    }
    m[t] = best;
    c[t] = sum;
    for (std::size_t s = 0; s < S; ++s) A[t * S + s] /= sum;
    // Exits after frame t become entries before frame t+1 (tees pass straight through).
    double* next = &ent[(t + 1) * (Q + 1)];
    next[0] = 0;
    for (std::size_t q = 0; q < Q; ++q) {
      const Segment& g = seg[q];
      double ex = 0;
      for (int i = 1; i <= g.n; ++i) ex += A[t * S + g.offset + static_cast<std::size_t>(i - 1)] * g.t->at(i, g.n + 1);
      next[q + 1] = ex + next[q] * g.tee;
    }
  }
  const double final = ent[T * (Q + 1) + Q];
  if (!(final > 0)) return std::nullopt;
  double log_like = std::log(final);
  for (std::size_t t = 0; t < T; ++t) log_like += m[t] + std::log(c[t]);

  // Backward, accumulating as we go. W(t, s) = b~_t(s) / c_t turns B_{t} into the next frame's scale.
  auto W = [&](std::size_t t, std::size_t s) {
    return std::exp(logb[t * C + static_cast<std::size_t>(col_of[s])] - m[t]) / c[t];
  };
  std::vector<double> B(S, 0.0), Bnext(S, 0.0), Wnext(S, 0.0), xB(Q), eB(Q + 1);
  const double inv_final = 1.0 / final;
  for (std::size_t t1 = T + 1; t1-- > 0;) {  // t1 = t + 1 runs T .. 0; t = t1 - 1 runs T-1 .. -1
    const bool has_next = t1 < T;            // frame t+1 exists
    if (has_next)
      for (std::size_t s = 0; s < S; ++s) Wnext[s] = A[t1 * S + s] > 0 ? W(t1, s) : 0.0;
    // Exit and entry values around the boundary between frame t and t+1.
    eB[Q] = 0;
    for (std::size_t q = Q; q-- > 0;) {
      const Segment& g = seg[q];
      xB[q] = q + 1 < Q ? eB[q + 1] : (t1 == T ? 1.0 : 0.0);
      double in = 0;
      if (has_next)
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
      std::vector<double>& ta = acc.trans[static_cast<std::size_t>(set_.models[static_cast<std::size_t>(models[q])].trans)];
      const int n = g.t->n;
      if (has_next)
        for (int j = 1; j <= g.n; ++j) {
          const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
          ta[static_cast<std::size_t>(j)] += e[q] * g.t->at(0, j) * Wnext[s] * Bnext[s] * inv_final;
        }
      if (g.tee > 0) ta[static_cast<std::size_t>(n - 1)] += e[q] * g.tee * xB[q] * inv_final;
    }
    if (t1 == 0) break;
    const std::size_t t = t1 - 1;
    for (std::size_t q = 0; q < Q; ++q) {
      const Segment& g = seg[q];
      std::vector<double>& ta = acc.trans[static_cast<std::size_t>(set_.models[static_cast<std::size_t>(models[q])].trans)];
      const int n = g.t->n;
      for (int i = 1; i <= g.n; ++i) {
        const std::size_t si = g.offset + static_cast<std::size_t>(i - 1);
        const double a = A[t * S + si];
        if (a == 0) { B[si] = 0; continue; }
        double b = g.t->at(i, n - 1) * xB[q];
        ta[static_cast<std::size_t>(i * n + n - 1)] += a * g.t->at(i, n - 1) * xB[q] * inv_final;
        if (has_next)
          for (int j = 1; j <= g.n; ++j) {
            const std::size_t sj = g.offset + static_cast<std::size_t>(j - 1);
            const double w = g.t->at(i, j) * Wnext[sj] * Bnext[sj];
            b += w;
            ta[static_cast<std::size_t>(i * n + j)] += a * w * inv_final;
          }
        B[si] = b;
        const double gamma = a * b * inv_final;
        if (gamma <= 0) continue;
        StateAcc& st = acc.states[static_cast<std::size_t>(pool_of[si])];
        st.occ += gamma;
        const float* x = feats.frame(first + t);
        for (std::size_t d = 0; d < D; ++d) {
          st.sum[d] += gamma * x[d];
          st.sq[d] += gamma * x[d] * x[d];
        }
      }
    }
    std::swap(B, Bnext);
  }
  for (int q : models) acc.examples[static_cast<std::size_t>(q)] += 1;
  acc.log_likelihood += log_like;
  acc.frames += static_cast<long long>(T);
  acc.utterances += 1;
  return log_like;
}

}  // namespace glossa::hmm
