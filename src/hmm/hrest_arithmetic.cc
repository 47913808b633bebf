// SPDX-License-Identifier: GPL-3.0-or-later
#include "hrest_arithmetic.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "glossa/util/error.h"
#include "htk_float.h"

namespace glossa::hmm {
namespace {

using htk::kLSmall;
using htk::kLZero;
using htk::kMinEArg;
using htk::log_add;

// A value as HTK's text writer (" %e") leaves it, read back into a float.
float as_written(double x) {
  char buf[40];
  const auto w = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific, 6);
  float f = 0;
  std::from_chars(buf, w.ptr, f);
  return f;
}

// FixDiagGConst of the variances in float, as HTK computes it before it writes them
float htk_gconst(const Gaussian& s) {
  std::vector<float> v(s.var.begin(), s.var.end());
  return htk::diag_gconst(v.data(), v.size());
}

// A row of transition probabilities as HTK's writer leaves it (PutTransMat): each a float log
// turned back into a float probability, the row normalised in float, written with %e. A row
// that already is (an HTK file's) is taken as it stands.
std::vector<float> written_row(const double* p, int n) {
  std::vector<float> row(static_cast<std::size_t>(n));
  bool written = true;
  for (int j = 0; j < n; ++j) written = written && as_written(p[j]) == static_cast<float>(p[j]);
  if (written) {
    for (int j = 0; j < n; ++j) row[static_cast<std::size_t>(j)] = static_cast<float>(p[j]);
    return row;
  }
  float sum = 0;
  for (int j = 0; j < n; ++j) {
    const float x = static_cast<float>(p[j]);
    const float l = x <= htk::kMinLArg ? static_cast<float>(kLZero) : static_cast<float>(std::log(static_cast<double>(x)));
    row[static_cast<std::size_t>(j)] = l < kLSmall ? 0.0f : static_cast<float>(std::exp(static_cast<double>(l)));
    sum += row[static_cast<std::size_t>(j)];
  }
  for (float& x : row) x = sum > 0 ? as_written(x / sum) : 0.0f;
  return row;
}

// The model as HRest holds it. HTK's states 1..N are indices 0..N-1; emitting state j
// (0-based) is HTK's j+2.
struct FloatHmm {
  std::size_t D = 0;
  int N = 0, n = 0;
  std::vector<float> mean, var, gconst;  // n x D, n x D, n
  std::vector<float> a;                  // N x N log probabilities, LZERO where none

  float& at(int i, int j) { return a[static_cast<std::size_t>(i * N + j)]; }
  double log_a(int i, int j) const { return a[static_cast<std::size_t>(i * N + j)]; }
  const float* mu(int j) const { return &mean[static_cast<std::size_t>(j) * D]; }
  const float* v(int j) const { return &var[static_cast<std::size_t>(j) * D]; }
  float outp(int j, const float* x) const { return htk::diag_outp(gconst[static_cast<std::size_t>(j)], mu(j), v(j), x, D); }
};

FloatHmm float_hmm(const ModelSet& set, const Model& m) {
  FloatHmm h;
  h.D = static_cast<std::size_t>(set.vecsize());
  h.n = static_cast<int>(m.states.size());
  const Transitions& tr = set.transitions[m.trans];
  h.N = tr.n;
  for (int j = 0; j < h.n; ++j) {
    const Gaussian& s = set.states[m.states[j]].gaussian();
    for (std::size_t d = 0; d < h.D; ++d) {
      h.mean.push_back(as_written(s.mean[d]));
      h.var.push_back(as_written(s.var[d]));
    }
    // An HTK file carries the float gConst of the variances before they were written (%e), which
    // HRest computes with; glossa's MMFs carry the double one of the variances as they stand, for
    // which HTK's float one is taken, as HInit would have written it. A value that fits neither
    // (the model changed since it was read) is recomputed.
    const float fixed = htk::diag_gconst(h.v(j), h.D);
    const bool fits =
        s.written_gconst != s.gconst() && std::abs(s.written_gconst - fixed) <= 1e-4 * std::max(1.0, std::abs(static_cast<double>(fixed)));
    h.gconst.push_back(as_written(fits ? s.written_gconst : htk_gconst(s)));
  }
  for (int i = 0; i < h.N; ++i) {
    std::vector<float> row = written_row(&tr.a[static_cast<std::size_t>(i * h.N)], h.N);
    for (float x : row)
      h.a.push_back(x <= htk::kMinLArg ? static_cast<float>(kLZero) : static_cast<float>(std::log(static_cast<double>(x))));
  }
  return h;
}

struct FloatAccumulators {
  std::vector<float> tran, occ;                  // N x N, N (TrAcc)
  std::vector<float> mean_occ, mu, var_occ, va;  // per emitting state (MuAcc, VaAcc)
  explicit FloatAccumulators(const FloatHmm& h)
      : tran(static_cast<std::size_t>(h.N * h.N), 0),
        occ(static_cast<std::size_t>(h.N), 0),
        mean_occ(static_cast<std::size_t>(h.n), 0),
        mu(static_cast<std::size_t>(h.n) * h.D, 0),
        var_occ(static_cast<std::size_t>(h.n), 0),
        va(static_cast<std::size_t>(h.n) * h.D, 0) {}
};

// float += double, as C evaluates it
void add(float& acc, double y) { acc = static_cast<float>(static_cast<double>(acc) + y); }

class Pass {
 public:
  Pass(const FloatHmm& h, const UpdateOptions& u) : h_(h), u_(u), acc_(h) {}

  // SetOutP, SetAlpha, SetBeta and UpdateCounters for one segment; false if it has no path.
  bool segment(const Segment& s, float& seg_prob) {
    T_ = static_cast<int>(s.length());
    const int N = h_.N;
    out_.assign(static_cast<std::size_t>(N * T_), 0.0f);
    alpha_.assign(static_cast<std::size_t>(N * T_), kLZero);
    beta_.assign(static_cast<std::size_t>(N * T_), kLZero);
    for (int t = 0; t < T_; ++t)
      for (int j = 1; j < N - 1; ++j) out(j, t) = h_.outp(j - 1, s.feats->frame(s.first + static_cast<std::size_t>(t)));
    const double ap = set_alpha();
    if (!(ap > kLSmall)) return false;
    const double bp = set_beta();
    seg_prob = static_cast<float>((ap + bp) / 2.0);  // "reduce numeric error"
    update_counters(seg_prob, s);
    return true;
  }
  FloatAccumulators& accumulators() { return acc_; }

 private:
  float& out(int j, int t) { return out_[static_cast<std::size_t>(j * T_ + t)]; }
  double& alpha(int j, int t) { return alpha_[static_cast<std::size_t>(j * T_ + t)]; }
  double& beta(int j, int t) { return beta_[static_cast<std::size_t>(j * T_ + t)]; }

  double set_alpha() {
    const int N = h_.N, T = T_;
    for (int j = 1; j < N - 1; ++j) {
      const double a = h_.log_a(0, j);
      alpha(j, 0) = a < kLSmall ? kLZero : a + out(j, 0);
    }
    for (int t = 1; t < T; ++t)
      for (int j = 1; j < N - 1; ++j) {
        double x = kLZero;
        for (int i = 1; i < N - 1; ++i) {
          const double a = h_.log_a(i, j);
          if (a > kLSmall) x = log_add(x, alpha(i, t - 1) + a);
        }
        alpha(j, t) = x + out(j, t);
      }
    double x = kLZero;
    for (int i = 1; i < N - 1; ++i) {
      const double a = h_.log_a(i, N - 1);
      if (a > kLSmall) x = log_add(x, alpha(i, T - 1) + a);
    }
    return x;
  }

  double set_beta() {
    const int N = h_.N, T = T_;
    for (int i = 1; i < N - 1; ++i) beta(i, T - 1) = h_.log_a(i, N - 1);
    for (int t = T - 2; t >= 0; --t)
      for (int j = 1; j < N - 1; ++j) {
        const double x = out(j, t + 1) + beta(j, t + 1);
        for (int i = 1; i < N - 1; ++i) {
          const double a = h_.log_a(i, j);
          if (a > kLSmall) beta(i, t) = log_add(beta(i, t), x + a);
        }
      }
    double x = kLZero;
    for (int j = 1; j < N - 1; ++j) {
      const double a = h_.log_a(0, j);
      if (a > kLSmall) x = log_add(x, beta(j, 0) + a + out(j, 0));
    }
    return x;
  }

  void update_counters(double pr, const Segment& s) {
    const int N = h_.N, T = T_;
    const std::size_t D = h_.D;
    auto tran = [&](int i, int j) -> float& { return acc_.tran[static_cast<std::size_t>(i * N + j)]; };
    if (u_.transitions) {
      for (int i = 1; i < N - 1; ++i) {  // SetOccr
        double x = kLZero;
        for (int t = 0; t < T; ++t) x = log_add(x, alpha(i, t) + beta(i, t));
        x -= pr;
        acc_.occ[static_cast<std::size_t>(i)] += x > kMinEArg ? static_cast<float>(std::exp(x)) : 0.0f;
      }
      for (int j = 1; j < N - 1; ++j) {  // UpTranCounts
        const double a = h_.log_a(0, j);
        if (a > kLSmall) {
          const double x = a + out(j, 0) + beta(j, 0) - pr;
          if (x > kMinEArg) {
            const double y = std::exp(x);
            add(tran(0, j), y);
            add(acc_.occ[0], y);
          }
        }
      }
      for (int i = 1; i < N - 1; ++i)
        for (int j = 1; j < N - 1; ++j) {
          const double a = h_.log_a(i, j);
          if (!(a > kLSmall)) continue;
          double x = kLZero;
          for (int t = 0; t < T - 1; ++t) x = log_add(x, alpha(i, t) + a + out(j, t + 1) + beta(j, t + 1));
          x -= pr;
          if (x > kMinEArg) add(tran(i, j), std::exp(x));
        }
      for (int i = 1; i < N - 1; ++i) {
        const double a = h_.log_a(i, N - 1);
        if (a > kLSmall) {
          const double x = a + alpha(i, T - 1) - pr;
          if (x > kMinEArg) add(tran(i, N - 1), std::exp(x));
        }
      }
    }
    if (!u_.means && !u_.variances) return;
    std::vector<float> zot(D);
    for (int j = 1; j < N - 1; ++j) {  // UpStreamCounts
      const std::size_t k = static_cast<std::size_t>(j - 1);
      const float* mu = h_.mu(j - 1);
      for (int t = 0; t < T; ++t) {
        const float* o = s.feats->frame(s.first + static_cast<std::size_t>(t));
        for (std::size_t d = 0; d < D; ++d) zot[d] = o[d] - mu[d];
        const double lr = alpha(j, t) + beta(j, t) - pr;
        if (!(lr > kMinEArg)) continue;
        const double y = std::exp(lr);
        if (u_.means) {
          add(acc_.mean_occ[k], y);
          for (std::size_t d = 0; d < D; ++d) add(acc_.mu[k * D + d], static_cast<double>(zot[d]) * y);
        }
        if (u_.variances) {
          add(acc_.var_occ[k], y);
          for (std::size_t d = 0; d < D; ++d) add(acc_.va[k * D + d], static_cast<double>(zot[d] * zot[d]) * y);
        }
      }
    }
  }

  const FloatHmm& h_;
  const UpdateOptions& u_;
  FloatAccumulators acc_;
  int T_ = 0;
  std::vector<float> out_;
  std::vector<double> alpha_, beta_;
};

// UpdateTheModel: RestTransP, RestMean, RestCoVar and FixAllGConsts.
void update(FloatHmm& h, const FloatAccumulators& acc, const UpdateOptions& u, const std::vector<float>& floor, const std::string& name) {
  const int N = h.N;
  const std::size_t D = h.D;
  if (u.transitions)
    for (int i = 0; i < N - 1; ++i) {
      h.at(i, 0) = static_cast<float>(kLZero);
      const float occ = acc.occ[static_cast<std::size_t>(i)];
      if (occ == 0.0f) throw Error("phone " + name + ": state " + std::to_string(i + 1) + " has no occupation (HRest's RestTransP)");
      float sum = 0;
      for (int j = 1; j < N; ++j) {
        const float x = acc.tran[static_cast<std::size_t>(i * N + j)] / occ;
        h.at(i, j) = x;
        sum += x;
      }
      for (int j = 1; j < N; ++j) {
        const float x = h.at(i, j) / sum;
        h.at(i, j) = x < htk::kMinLArg ? static_cast<float>(kLZero) : static_cast<float>(std::log(static_cast<double>(x)));
      }
    }
  std::vector<float> old(D);
  for (int j = 0; j < h.n; ++j) {
    const std::size_t k = static_cast<std::size_t>(j);
    float* mean = &h.mean[k * D];
    float* var = &h.var[k * D];
    for (std::size_t d = 0; d < D; ++d) old[d] = mean[d];
    if (u.means) {
      if (acc.mean_occ[k] == 0.0f)
        throw Error("phone " + name + ": state " + std::to_string(j + 2) + " has no mean occupation (HRest's RestMean)");
      for (std::size_t d = 0; d < D; ++d) mean[d] = mean[d] + acc.mu[k * D + d] / acc.mean_occ[k];
    }
    if (u.variances) {
      if (acc.var_occ[k] == 0.0f)
        throw Error("phone " + name + ": state " + std::to_string(j + 2) + " has no variance occupation (HRest's RestCoVar)");
      for (std::size_t d = 0; d < D; ++d) {
        const float shift = mean[d] - old[d];
        float x = acc.va[k * D + d] / acc.var_occ[k] - shift * shift;
        if (x < floor[d]) x = floor[d];
        if (x < 0.0f) throw Error("phone " + name + ": state " + std::to_string(j + 2) + " has a negative variance (HRest's RestCoVar)");
        var[d] = x;
      }
      h.gconst[k] = htk::diag_gconst(var, D);
    }
  }
}

// The float model back into the set, each value exactly.
void store(const FloatHmm& h, ModelSet& set, const Model& m) {
  for (int j = 0; j < h.n; ++j) {
    Gaussian& s = set.states[m.states[j]].gaussian();
    for (std::size_t d = 0; d < h.D; ++d) {
      s.mean[d] = h.mu(j)[d];
      s.var[d] = h.v(j)[d];
    }
  }
  Transitions& tr = set.transitions[m.trans];
  for (std::size_t k = 0; k < tr.a.size(); ++k) tr.a[k] = h.a[k] < kLSmall ? 0.0 : std::exp(static_cast<double>(h.a[k]));
}

}  // namespace

IsolatedReport hrest_reestimate(ModelSet& set, int model, const std::vector<Segment>& usable, const UpdateOptions& update_options,
                                int max_iterations, const Convergence& convergence) {
  IsolatedReport r;
  const Model& m = set.models[model];
  FloatHmm h = float_hmm(set, m);
  std::vector<float> floor(h.D, static_cast<float>(update_options.min_variance));  // SetVFloor
  if (const std::vector<double>* vf = set.variance_floor())
    for (std::size_t d = 0; d < h.D; ++d) floor[d] = static_cast<float>((*vf)[d]);
  ConvergenceTest test(convergence);
  for (int it = 1; it <= max_iterations; ++it) {
    Pass pass(h, update_options);
    long long used = 0, frames = 0;
    double total = 0;
    for (const Segment& s : usable) {
      float p = 0;
      if (!pass.segment(s, p)) continue;
      test.add_segment(p);
      total += p;
      ++used;
      frames += static_cast<long long>(s.length());
    }
    if (used == 0) throw Error("phone " + m.name + ": no segment aligns to the model");
    update(h, pass.accumulators(), update_options, floor, m.name);
    r.iterations = it;
    r.frames = frames;
    r.log_likelihood_per_frame = total / static_cast<double>(frames);
    r.history.push_back(r.log_likelihood_per_frame);
    r.converged = test.end_pass(used, r.log_likelihood_per_frame);
    r.per_segment.push_back(test.average());
    if (r.converged) break;
  }
  store(h, set, m);
  return r;
}

}  // namespace glossa::hmm
