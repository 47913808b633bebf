// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/forward_backward.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glossa/hmm/segments.h"
#include "glossa/util/error.h"

namespace glossa::hmm {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
const double kMinComponentOccupancy = std::exp(-10.0);

double safe_log(double p) { return p > 0 ? std::log(p) : kNegInf; }

}  // namespace

ForwardBackward::LogTransitions::LogTransitions(const Transitions& t) : n(t.n), shortest(min_duration(t)) {
  for (double v : t.a) la.push_back(safe_log(v));
  pred_at.push_back(0);
  succ_at.push_back(0);
  for (int s = 1; s <= n - 2; ++s) {
    if (t.at(0, s) > 0) entries.push_back(s);
    if (t.at(s, n - 1) > 0) exiting.push_back(s);
  }
  for (int s = 1; s <= n - 2; ++s) {
    for (int i = 1; i <= n - 2; ++i)
      if (t.at(i, s) > 0) pred.push_back(i);
    for (int j = 1; j <= n - 2; ++j)
      if (t.at(s, j) > 0) succ.push_back(j);
    pred_at.push_back(static_cast<int>(pred.size()));
    succ_at.push_back(static_cast<int>(succ.size()));
  }
}

ForwardBackward::ForwardBackward(const ModelSet& set, BeamKind kind) : set_(set), kind_(kind) {
  for (const Transitions& t : set.transitions) log_trans_.emplace_back(t);
  set.require_positive_variances("embedded re-estimation");
  const GlobalOptions& o = set.options;
  for (const State& s : set.states)
    for (const Stream& st : s.streams)
      for (const Component& c : st.components)
        if (!st.macro.empty() || !c.pdf.macro.empty() || !c.pdf.mean_macro.empty() || !c.pdf.var_macro.empty())
          throw Error("embedded re-estimation of streams or Gaussians tied below the state (~p, ~m, ~u, ~v) is not supported: " +
                      (!st.macro.empty() ? "~p \"" + st.macro + "\"" : "a Gaussian tied by macro"));
  for (const State& s : set.states) {
    if (is_plain_gaussian(s, o)) {
      const Gaussian& g = s.gaussian();
      gconst_.push_back(g.gconst());
      std::vector<double> iv(g.var.size());
      for (std::size_t d = 0; d < iv.size(); ++d) iv[d] = 1.0 / g.var[d];
      inv_var_.push_back(std::move(iv));
      first_stream_.push_back(-1);
      continue;
    }
    gconst_.push_back(0);
    inv_var_.emplace_back();
    first_stream_.push_back(static_cast<int>(streams_.size()));
    std::size_t n = 0;
    for (std::size_t k = 0; k < s.streams.size(); ++k) {
      const int sk = static_cast<int>(k);
      const Stream& st = s.streams[k];
      streams_.push_back({static_cast<int>(terms_.size()), static_cast<int>(st.components.size()), o.stream_offset(sk), o.stream_width(sk),
                          o.is_msd(sk), s.stream_weights.empty() ? 1.0 : s.stream_weights[k]});
      for (const Component& c : st.components) {
        Term t{c.pdf.mean.data(),
               {},
               c.pdf.gconst(),
               c.weight > kMinMix ? std::log(c.weight) : -std::numeric_limits<double>::infinity(),
               c.pdf.size()};
        for (double v : c.pdf.var) t.ivar.push_back(1.0 / v);
        terms_.push_back(std::move(t));
      }
      n += st.components.size();
    }
    widest_state_ = std::max(widest_state_, n);
  }
}

double ForwardBackward::mixture_log_output(std::size_t state, const float* x, double* logs, double* stream_logs) const {
  const State& s = set_.states[state];
  double total = 0;
  std::size_t g = 0;
  for (std::size_t k = 0; k < s.streams.size(); ++k) {
    const StreamTerms& st = streams_[static_cast<std::size_t>(first_stream_[state]) + k];
    const float* xs = x + st.offset;
    const int space = st.msd ? msd_space(xs, st.width) : st.width;
    double b = kNegInf;
    for (int c = st.first; c < st.first + st.count; ++c, ++g) {
      const Term& t = terms_[static_cast<std::size_t>(c)];
      const bool alone = st.count == 1 && !st.msd;  // HTK: one Gaussian's density, its weight aside
      if ((!alone && t.log_weight == kNegInf) || (st.msd && t.size != space)) {
        logs[g] = kNegInf;
        continue;
      }
      double q = t.gconst;
      for (int d = 0; d < t.size; ++d) {
        const double e = xs[d] - t.mean[d];
        q += e * e * t.ivar[static_cast<std::size_t>(d)];
      }
      const double l = (alone ? 0.0 : t.log_weight) + (t.size == 0 ? 0.0 : -0.5 * q);
      logs[g] = l;
      b = b == kNegInf ? l : std::max(b, l) + std::log1p(std::exp(-std::abs(b - l)));
    }
    stream_logs[k] = b;
    total += st.weight * b;
  }
  return total;
}

namespace {

// One model's place in the composite: its emitting states occupy [offset, offset + n).
struct ModelSpan {
  const ForwardBackward::LogTransitions* lt;
  int trans;  // pool index of its matrix
  int n;      // emitting states
  std::size_t offset;
  double log_tee;  // log a_{1,N}: entry straight to exit
};

// Below this, exp gives exactly 0 (the smallest subnormal is exp(-744.44)): the terms of an
// absent transition (-inf) and those too far below the largest are not worth a call.
constexpr double kExpZero = -746;

// log(sum exp(x[k])) over terms that are not -inf; the largest is factored out, so nothing
// overflows. Also leaves each exp(x[k] - top) in x, for the callers that need the shares.
inline double share_of(double d) { return d == 0 ? 1.0 : d < kExpZero ? 0.0 : std::exp(d); }

inline double log_sum_shares(double* x, int k, double& top, double& total) {
  if (k == 2) {  // a left-to-right state's two ways in or out: the same sums, unrolled
    top = std::max(x[0], x[1]);
    if (top == kNegInf) {
      total = 0;
      return kNegInf;
    }
    x[0] = share_of(x[0] - top);
    x[1] = share_of(x[1] - top);
    total = x[0] + x[1];
    return total == 1.0 ? top : top + std::log(total);
  }
  top = kNegInf;
  for (int i = 0; i < k; ++i) top = std::max(top, x[i]);
  total = 0;
  if (top == kNegInf) return kNegInf;
  for (int i = 0; i < k; ++i) {
    total += (x[i] = share_of(x[i] - top));
  }
  return total == 1.0 ? top : top + std::log(total);  // log 1 is exactly 0
}

// HERest's beam (HFB.c's SetBeta): a backward pass that keeps, at each frame, the run of models
// [lo[t], hi[t]] whose best state's log beta is within `width` of the frame's best, cut from
// the run's edges, and no later than the models' shortest durations allow from the start (the
// taper; as HERest, the frame's best is taken before the taper cuts). The output probabilities
// it needs are left in logb. Returns false if the band closes: no path within the beam.
template <class Density>
bool beta_band(const std::vector<ModelSpan>& seg, std::size_t T, std::size_t S, double width, const Density& log_density,
               std::vector<double>& logb, std::vector<std::size_t>& blo, std::vector<std::size_t>& bhi, std::vector<double>& terms) {
  const std::size_t Q = seg.size();
  auto shortest = [&](std::size_t q) { return seg[q].lt->shortest; };
  // HERest's taper (SetBeamTaper): at frame t, no model later than latest[t] (the models before
  // it have their shortest durations in t frames) and none earlier than earliest[t] (the same
  // towards the end); tees take no frame
  std::vector<std::size_t> latest(T), earliest(T);
  {
    std::size_t q = 0, i = 0;
    long d = shortest(0);
    for (std::size_t t = 0; t < T; ++t) {
      while (static_cast<long>(i) == d) {
        i = 0;
        d = q + 1 < Q ? shortest(++q) : -1;
      }
      latest[t] = q;
      ++i;
    }
    q = Q - 1, i = 0, d = shortest(Q - 1);
    for (std::size_t t = T; t-- > 0;) {
      while (static_cast<long>(i) == d) {
        i = 0;
        d = q > 0 ? shortest(--q) : -1;
      }
      earliest[t] = q;
      ++i;
    }
  }
  std::vector<double> cur(S, kNegInf), nxt(S, kNegInf), best_in(Q, kNegInf), xB(Q), eB(Q + 1);
  double top = 0, total = 0;
  std::size_t nlo = 0, nhi = 0;  // frame t+1's band
  bool have_next = false;
  for (std::size_t t = T; t-- > 0;) {
    // the run to compute: frame t+1's band and one model earlier (its exit leads into the band),
    // and past each model there that can be skipped (a tee) the one before it; at the last
    // frame, every model from the taper's earliest
    std::size_t hi = Q - 1, lo = earliest[t];
    if (have_next) {
      hi = nhi;
      lo = nlo == 0 ? 0 : earliest[t] >= nlo ? earliest[t] : nlo - 1;
      while (lo > 0 && (seg[lo].log_tee > kNegInf || shortest(lo - 1) == 0)) --lo;
    }
    // entries before frame t+1, from frame t+1's betas (tees straight through); above frame
    // t+1's band there are none, so only the run's exits need them
    eB[Q] = kNegInf;
    const std::size_t top_q = have_next ? hi : Q - 1;
    if (have_next) eB[top_q + 1] = kNegInf;
    for (std::size_t q = top_q + 1; q-- > lo;) {
      const ModelSpan& g = seg[q];
      xB[q] = q + 1 < Q ? eB[q + 1] : (t + 1 == T ? 0.0 : kNegInf);
      int k = 0;
      terms[k++] = g.log_tee + xB[q];
      if (have_next && q >= nlo && q <= nhi)
        for (int j : g.lt->entries) {
          const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
          if (nxt[s] > kNegInf) terms[k++] = g.lt->at(0, j) + logb[(t + 1) * S + s] + nxt[s];
        }
      eB[q] = log_sum_shares(terms.data(), k, top, total);
    }
    double gmax = kNegInf;
    for (std::size_t q = lo; q <= hi; ++q) {
      const ModelSpan& g = seg[q];
      const ForwardBackward::LogTransitions& lt = *g.lt;
      const bool onward = have_next && q >= nlo && q <= nhi;
      best_in[q] = kNegInf;
      for (int i = 1; i <= g.n; ++i) {
        const std::size_t s = g.offset + static_cast<std::size_t>(i - 1);
        int k = 0;
        if (lt.exits(i)) terms[k++] = lt.at(i, lt.n - 1) + xB[q];
        if (onward)
          for (int p = lt.succ_at[i - 1]; p < lt.succ_at[i]; ++p) {
            const std::size_t sj = g.offset + static_cast<std::size_t>(lt.succ[p] - 1);
            if (nxt[sj] > kNegInf) terms[k++] = lt.at(i, lt.succ[p]) + logb[(t + 1) * S + sj] + nxt[sj];
          }
        cur[s] = log_sum_shares(terms.data(), k, top, total);
        best_in[q] = std::max(best_in[q], cur[s]);
      }
      gmax = std::max(gmax, best_in[q]);
    }
    if (!(gmax > kNegInf)) return false;
    if (have_next) {  // HERest prunes every frame but the last
      while (hi > lo && gmax - best_in[hi] > width) --hi;
      while (hi > lo && latest[t] < hi) --hi;
      if (latest[t] < hi) return false;
      while (gmax - best_in[lo] > width)
        if (++lo > hi) return false;
    }
    // the frame's output probabilities, for the band (the next frame back and the forward pass)
    for (std::size_t q = lo; q <= hi; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) logb[t * S + s] = log_density(t, s);
    // frame t+1's betas are done with; frame t's outside the band are no paths
    if (have_next)
      for (std::size_t q = nlo; q <= nhi; ++q)
        for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) nxt[s] = kNegInf;
    for (std::size_t q = lo; q <= hi; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) nxt[s] = cur[s];
    blo[t] = nlo = lo;
    bhi[t] = nhi = hi;
    have_next = true;
  }
  return true;
}

}  // namespace

// A frame's occupancy gamma of a state of mixtures or streams, shared among each stream's
// Gaussians in proportion to their weighted densities (HERest's component occupancies)
void ForwardBackward::accumulate_mixtures(std::size_t state, const float* x, double gamma, Accumulators& acc, double* logs,
                                          double* stream_logs) const {
  mixture_log_output(state, x, logs, stream_logs);
  const State& s = set_.states[state];
  std::size_t g = 0;
  for (std::size_t k = 0; k < s.streams.size(); ++k) {
    const StreamTerms& st = streams_[static_cast<std::size_t>(first_stream_[state]) + k];
    const float* xs = x + st.offset;
    for (int c = 0; c < st.count; ++c, ++g) {
      if (logs[g] == kNegInf || stream_logs[k] == kNegInf) continue;
      const double share = gamma * std::exp(logs[g] - stream_logs[k]);
      if (share < kMinComponentOccupancy) continue;  // HERest's MINFORPROB: below e^-10 a frame adds nothing
      const std::size_t gi = acc.first[state] + g;
      acc.gaussian_occ[gi] += share;
      double* sum = acc.sum.data() + acc.at[gi];
      double* sq = acc.sq.data() + acc.at[gi];
      const std::size_t n = acc.at[gi + 1] - acc.at[gi];
      for (std::size_t d = 0; d < n; ++d) {
        sum[d] += share * xs[d];
        sq[d] += share * xs[d] * xs[d];
      }
    }
  }
}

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
  // With a beam, HERest's: the backward pass chooses the band, the forward runs inside it
  // unpruned; or (BeamKind::forward) the forward pass prunes at the beam, at most
  // kDeepestPath. Without one, as HERest without -t: every path, a band of infinite width.
  const bool exact = !(beam > 0);
  const bool backward_beam = exact || kind_ == BeamKind::backward;
  const double band = exact ? std::numeric_limits<double>::infinity() : beam;
  const double width = backward_beam ? std::numeric_limits<double>::infinity() : std::min(beam, kDeepestPath);

  // The composite model: model q's emitting states occupy [offset, offset + n).
  std::vector<ModelSpan> seg(Q);
  std::vector<int> pool_of;  // composite state -> pool state
  std::size_t S = 0, widest = 1;
  for (std::size_t q = 0; q < Q; ++q) {
    const Model& m = set_.models[models[q]];
    const Transitions& tr = set_.transitions[m.trans];
    seg[q] = {&log_trans_[static_cast<std::size_t>(m.trans)], m.trans, static_cast<int>(m.states.size()), S, safe_log(tr.at(0, tr.n - 1))};
    pool_of.insert(pool_of.end(), m.states.begin(), m.states.end());
    S += m.states.size();
    widest = std::max(widest, m.states.size());
  }
  std::vector<double> terms(widest + 1);
  std::vector<double> gaussian_logs(widest_state_), stream_logs(set_.options.num_streams());
  auto log_density = [&](std::size_t t, std::size_t s) {
    const std::size_t p = static_cast<std::size_t>(pool_of[s]);
    const float* x = feats.frame(first + t);
    if (first_stream_[p] >= 0) return mixture_log_output(p, x, gaussian_logs.data(), stream_logs.data());
    const double* mean = set_.states[p].streams[0].components[0].pdf.mean.data();  // one Gaussian: the constructor saw to it
    const double* iv = inv_var_[p].data();
    double q = 0;
    for (std::size_t d = 0; d < D; ++d) {
      const double e = x[d] - mean[d];
      q += e * e * iv[d];
    }
    return -0.5 * (gconst_[p] + q);
  };

  // Forward, in logs as HERest does. LA[t*S + s] = log alpha_t(s); ent[t*(Q+1) + q] = log
  // probability of entering model q before frame t (ent[.. + Q]: the end), for q in
  // [elo[t], ehi[t]] (elsewhere it is 0). Only models [lo[t], hi[t]] have forward mass at frame
  // t: outside that band (or where the beam cut it) nothing is computed, not even the state's
  // output probability; LA and logb hold values only inside it. Every loop over models runs
  // over these runs only: an utterance's models are many, a frame's few. The arrays are this
  // thread's, kept from one utterance to the next, and never cleared: what is read was written.
  thread_local std::vector<double> LA, logb, ent;
  thread_local std::vector<std::size_t> lo, hi, blo, bhi, elo, ehi;
  if (LA.size() < T * S) LA.resize(T * S), logb.resize(T * S);
  if (ent.size() < (T + 1) * (Q + 1)) ent.resize((T + 1) * (Q + 1));
  for (auto* v : {&lo, &hi, &elo, &ehi}) v->resize(T + 1);
  if (backward_beam) {
    blo.resize(T);
    bhi.resize(T);
    if (!beta_band(seg, T, S, band, log_density, logb, blo, bhi, terms)) return std::nullopt;
  }
  auto entry = [&](std::size_t t, std::size_t q) { return q >= elo[t] && q <= ehi[t] ? ent[t * (Q + 1) + q] : kNegInf; };
  // before frame 0: model 0's entry, and past the tees after it
  ent[0] = 0.0;
  elo[0] = ehi[0] = 0;
  while (ehi[0] < Q && seg[ehi[0]].log_tee > kNegInf) ent[ehi[0] + 1] = ent[ehi[0]] + seg[ehi[0]].log_tee, ++ehi[0];
  auto in_band = [&](std::size_t t, std::size_t q) { return q >= lo[t] && q <= hi[t]; };
  double top = 0, total = 0;
  for (std::size_t t = 0; t < T; ++t) {
    std::size_t qlo = Q, qhi = 0;
    for (std::size_t q = elo[t]; q <= std::min(ehi[t], Q - 1); ++q)
      if (entry(t, q) > kNegInf) {
        qlo = std::min(qlo, q);
        qhi = q;
      }
    if (t > 0 && lo[t - 1] <= hi[t - 1]) {
      qlo = std::min(qlo, lo[t - 1]);
      qhi = std::max(qhi, hi[t - 1]);
    }
    if (backward_beam) {  // inside the backward pass's band only
      qlo = std::max(qlo, blo[t]);
      qhi = std::min(qhi, bhi[t]);
    }
    if (qlo > qhi) return std::nullopt;
    double best = kNegInf;
    for (std::size_t q = qlo; q <= qhi; ++q) {
      const ModelSpan& g = seg[q];
      const LogTransitions& lt = *g.lt;
      const bool had = t > 0 && in_band(t - 1, q);
      const double* prev = had ? &LA[(t - 1) * S + g.offset] : nullptr;  // by state 1..n, from prev[0]
      for (int j = 1; j <= g.n; ++j) {
        int k = 0;
        if (lt.enters(j)) terms[k++] = entry(t, q) + lt.at(0, j);
        if (had)
          for (int p = lt.pred_at[j - 1]; p < lt.pred_at[j]; ++p) terms[k++] = prev[lt.pred[p] - 1] + lt.at(lt.pred[p], j);
        const double pred = log_sum_shares(terms.data(), k, top, total);
        const std::size_t s = g.offset + static_cast<std::size_t>(j - 1);
        if (pred > kNegInf) {
          if (!backward_beam) logb[t * S + s] = log_density(t, s);  // else the band pass has it
          LA[t * S + s] = pred + logb[t * S + s];
          best = std::max(best, LA[t * S + s]);
        } else {
          LA[t * S + s] = kNegInf;
        }
      }
    }
    if (!std::isfinite(best)) return std::nullopt;
    std::size_t nlo = Q, nhi = 0;
    for (std::size_t q = qlo; q <= qhi; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s) {
        double& v = LA[t * S + s];
        if (v < best - width) v = kNegInf;  // never with the backward beam (width is infinite)
        if (v > kNegInf) {
          nlo = std::min(nlo, q);
          nhi = q;
        }
      }
    lo[t] = nlo;
    hi[t] = nhi;
    // Exits after frame t become entries before frame t+1 (tees pass straight through): none
    // before the band, and past it only through tees.
    double* next = &ent[(t + 1) * (Q + 1)];
    next[nlo] = kNegInf;
    for (std::size_t q = nlo; q <= nhi; ++q) {
      const ModelSpan& g = seg[q];
      const LogTransitions& lt = *g.lt;
      int k = 0;
      terms[k++] = next[q] + g.log_tee;
      for (int i : lt.exiting) terms[k++] = LA[t * S + g.offset + static_cast<std::size_t>(i - 1)] + lt.at(i, lt.n - 1);
      next[q + 1] = log_sum_shares(terms.data(), k, top, total);
    }
    std::size_t end = nhi + 1;
    while (end < Q && next[end] > kNegInf && seg[end].log_tee > kNegInf) next[end + 1] = next[end] + seg[end].log_tee, ++end;
    elo[t + 1] = nlo;
    ehi[t + 1] = end;
  }
  const double log_like = entry(T, Q);
  if (!std::isfinite(log_like)) return std::nullopt;

  // Backward, accumulating as we go. LB[s] = log beta_t(s); WB[s] = log b_{t+1}(s) + log
  // beta_{t+1}(s), the only way frame t+1 enters the sums, for frame t+1's band only. An
  // occupancy is exp(log alpha + log beta - log_like); a transition's count shares its
  // source's occupancy in proportion to the terms of that source's beta.
  std::vector<double> LB(S, kNegInf), WB(S, kNegInf), xB(Q), eB(Q + 1);
  double occupancy = 0;                      // over all frames: T, up to rounding
  for (std::size_t t1 = T + 1; t1-- > 0;) {  // t1 = t + 1 runs T .. 0; t = t1 - 1 runs T-1 .. -1
    const bool has_next = t1 < T;            // frame t+1 exists
    auto next_band = [&](std::size_t q) { return has_next && in_band(t1, q); };
    // Exit and entry values around the boundary between frame t and t+1, for the models with
    // mass at frame t or entered before t+1: above frame t+1's band there are none.
    std::size_t need_lo = std::min(elo[t1], Q - 1), need_hi = std::min(ehi[t1], Q - 1);
    if (t1 > 0) need_lo = std::min(need_lo, lo[t1 - 1]), need_hi = std::max(need_hi, hi[t1 - 1]);
    const std::size_t top_q = has_next ? std::max(need_hi, hi[t1]) : Q - 1;
    eB[top_q + 1] = kNegInf;
    for (std::size_t q = top_q + 1; q-- > need_lo;) {
      const ModelSpan& g = seg[q];
      const LogTransitions& lt = *g.lt;
      xB[q] = q + 1 < Q ? eB[q + 1] : (t1 == T ? 0.0 : kNegInf);
      int k = 0;
      terms[k++] = g.log_tee + xB[q];
      if (next_band(q))
        for (int j : lt.entries) terms[k++] = lt.at(0, j) + WB[g.offset + static_cast<std::size_t>(j - 1)];
      eB[q] = log_sum_shares(terms.data(), k, top, total);
    }
    // Entries before frame t+1 and tees between t and t+1.
    for (std::size_t q = elo[t1]; q <= std::min(ehi[t1], Q - 1); ++q) {
      const ModelSpan& g = seg[q];
      const double eq = entry(t1, q);
      if (eq == kNegInf) continue;
      const LogTransitions& lt = *g.lt;
      std::vector<double>& ta = acc.trans[static_cast<std::size_t>(g.trans)];
      const double from = eq - log_like;
      if (next_band(q))
        for (int j : lt.entries) {
          const double w = lt.at(0, j) + WB[g.offset + static_cast<std::size_t>(j - 1)];
          if (w > kNegInf) ta[static_cast<std::size_t>(j)] += std::exp(from + w);
        }
      if (g.log_tee > kNegInf && xB[q] > kNegInf) ta[static_cast<std::size_t>(lt.n - 1)] += std::exp(from + g.log_tee + xB[q]);
    }
    if (t1 == 0) break;
    const std::size_t t = t1 - 1;
    const float* x = feats.frame(first + t);
    for (std::size_t q = lo[t]; q <= hi[t]; ++q) {
      const ModelSpan& g = seg[q];
      const LogTransitions& lt = *g.lt;
      const int n = lt.n;
      std::vector<double>& ta = acc.trans[static_cast<std::size_t>(g.trans)];
      const bool onward = next_band(q);
      const double* wb = &WB[g.offset];  // by state 1..n, from wb[0]
      for (int i = 1; i <= g.n; ++i) {
        const std::size_t si = g.offset + static_cast<std::size_t>(i - 1);
        const double a = LA[t * S + si];
        LB[si] = kNegInf;
        if (a == kNegInf) continue;
        int k = 0;
        const bool exits = lt.exits(i);
        if (exits) terms[k++] = lt.at(i, n - 1) + xB[q];
        if (onward)
          for (int p = lt.succ_at[i - 1]; p < lt.succ_at[i]; ++p) terms[k++] = lt.at(i, lt.succ[p]) + wb[lt.succ[p] - 1];
        LB[si] = log_sum_shares(terms.data(), k, top, total);
        if (LB[si] == kNegInf) continue;
        const double gamma = std::exp(a + LB[si] - log_like);
        const double share = gamma / total;  // the occupancy of a term whose exp(x - top) is 1
        const std::size_t row = static_cast<std::size_t>(i * n);
        k = 0;
        if (exits) ta[row + static_cast<std::size_t>(n - 1)] += share * terms[k++];
        if (onward)
          for (int p = lt.succ_at[i - 1]; p < lt.succ_at[i]; ++p) ta[row + static_cast<std::size_t>(lt.succ[p])] += share * terms[k++];
        occupancy += gamma;
        if (gamma <= 0) continue;
        const std::size_t pool = static_cast<std::size_t>(pool_of[si]);
        acc.occ[pool] += gamma;
        if (observe) observe(first + t, static_cast<int>(pool), gamma);
        if (first_stream_[pool] >= 0) {
          accumulate_mixtures(pool, x, gamma, acc, gaussian_logs.data(), stream_logs.data());
          continue;
        }
        double* sum = acc.sum_of(pool);
        double* sq = acc.sq_of(pool);
        for (std::size_t d = 0; d < D; ++d) {
          sum[d] += gamma * x[d];
          sq[d] += gamma * x[d] * x[d];
        }
      }
    }
    for (std::size_t q = lo[t]; q <= hi[t]; ++q)
      for (std::size_t s = seg[q].offset; s < seg[q].offset + static_cast<std::size_t>(seg[q].n); ++s)
        WB[s] = LB[s] == kNegInf ? kNegInf : logb[t * S + s] + LB[s];
  }
  // Each frame's occupancies sum to 1; anything else is arithmetic gone wrong, never a model.
  if (!(std::abs(occupancy - static_cast<double>(T)) <= 1e-6 * static_cast<double>(T)))
    throw Error("forward-backward: the occupancies of " + std::to_string(T) + " frames sum to " + std::to_string(occupancy));
  for (int q : models) acc.examples[q] += 1;
  acc.log_likelihood += log_like;
  acc.frames += static_cast<long long>(T);
  acc.utterances += 1;
  return log_like;
}

}  // namespace glossa::hmm
