// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/mlpg.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glossa/util/error.h"
#include "glossa/util/zeroed_buffer.h"

namespace glossa::gen {

std::vector<io::Window> regression_windows(int count, int l1, int l2) {
  std::vector<io::Window> w{io::Window{{1.0}}};
  if (count >= 1) {
    io::Window d;
    double a1 = 0;
    for (int i = -l1; i <= l1; ++i) a1 += i * i;
    for (int i = -l1; i <= l1; ++i) d.coef.push_back(i / a1);
    w.push_back(d);
  }
  if (count >= 2) {
    io::Window a;
    double a0 = 2 * l2 + 1, a1 = 0, a2 = 0;
    for (int i = -l2; i <= l2; ++i) {
      a1 += i * i;
      a2 += static_cast<double>(i) * i * i * i;
    }
    for (int i = -l2; i <= l2; ++i) a.coef.push_back(2.0 * (a0 * i * i - a1) / (a2 * a0 - a1 * a1));
    w.push_back(a);
  }
  return w;
}

std::vector<double> mlpg(const PdfSequence& p, const std::vector<io::Window>& windows) {
  std::vector<double> out(static_cast<std::size_t>(std::max(p.frames, 0)) * static_cast<std::size_t>(std::max(p.static_dim, 0)));
  mlpg(PdfView{p.frames, p.static_dim, p.windows, p.mean.data(), p.precision.data()}, windows, out.data());
  return out;
}

namespace {

[[noreturn, gnu::cold, gnu::noinline]] void bad_stream_pdf(double b, int input_type, int t, std::size_t j, const std::string& source) {
  const std::string where = "frame " + std::to_string(t) + ", element " + std::to_string(j);
  if (input_type == 0) throw Error(source, where, "variance must be positive, found " + std::to_string(b));
  throw Error(source, where, "inverse variance must not be negative, found " + std::to_string(b));
}

// Element j of frame t of SPTK mlpg's input stream (a, b: its mean-side and variance-side
// values) as a mean and a precision, by input type; throws naming the frame and element.
inline void decode_stream_pdf(double a, double b, int input_type, int t, std::size_t j, const std::string& source, double& mean,
                              double& prec) {
  if (input_type == 0) {
    if (!(b > 0)) bad_stream_pdf(b, input_type, t, j, source);
    mean = a;
    prec = 1.0 / b;
  } else {
    if (b < 0) bad_stream_pdf(b, input_type, t, j, source);
    prec = b;
    mean = input_type == 1 ? a : (b > 0 ? a / b : 0.0);
  }
}

void check_stream(int static_dim, int windows, int input_type, const std::string& source) {
  if (static_dim < 1 || windows < 1) throw Error(source, "", "a pdf stream needs at least one static dimension and one window");
  if (input_type < 0 || input_type > 2) throw Error(source, "", "input type " + std::to_string(input_type) + " (expected 0, 1 or 2)");
}

// The banded normal equations of every static dimension at once: the band of W'U^-1W and the
// right-hand side are laid out dimension-fastest, so each step of the build, of the L D L'
// factorisation and of the substitutions runs over the M dimensions in one contiguous inner
// loop. A row is complete once the frames its windows reach (up to t + the widest half window)
// are in; it is then factored and forward-substituted, and only rows just before it are
// needed, still in cache. Ring: the rows live in `capacity` slots, reused (the look-ahead
// generation's bounded memory); else row t is slot t.
template <bool Ring>
class Equations {
 public:
  Equations(int M, const std::vector<io::Window>& windows, std::size_t capacity)
      : M_(M),
        windows_(windows),
        S_(static_cast<std::size_t>(M)),
        capacity_(capacity),
        L_(widest(windows)),
        B_(2 * L_),
        row_(static_cast<std::size_t>(B_ + 1) * S_),
        band_memory_(capacity * row_ * sizeof(double)),
        rhs_memory_(capacity * S_ * sizeof(double)),
        band_(band_memory_.as<double>()),
        rhs_(rhs_memory_.as<double>()),
        mean_(S_),
        prec_(S_),
        diagonal_(S_) {}
  int half() const { return L_; }
  int band() const { return B_; }
  // band: R(t, b) = A(t, t+b); Y(t): the right-hand side, then (forward-substituted) y
  double* R(int t, int b) { return &band_[slot(t) * row_ + static_cast<std::size_t>(b) * S_]; }
  double* Y(int t) { return &rhs_[slot(t) * S_]; }
  // a ring slot cleared before row t first takes a value
  void open(int t) {
    std::fill_n(R(t, 0), row_, 0.0);
    std::fill_n(Y(t), S_, 0.0);
  }
  // rows [first, last] put aside, and put back: a provisional end worked out in between
  void save(int first, int last, std::vector<double>& into) {
    into.clear();
    for (int t = first; t <= last; ++t) {
      into.insert(into.end(), R(t, 0), R(t, 0) + row_);
      into.insert(into.end(), Y(t), Y(t) + S_);
    }
  }
  void restore(int first, int last, const std::vector<double>& from) {
    const double* p = from.data();
    for (int t = first; t <= last; ++t, p += row_ + S_) {
      std::copy(p, p + row_, R(t, 0));
      std::copy(p + row_, p + row_ + S_, Y(t));
    }
  }
  // Window k of frame t of a sequence of T frames (T: rows past it are not touched);
  // pdf(j, mean, precision) gives element j of the frame.
  template <class Pdf>
  void add_frame(int t, int k, int T, const Pdf& pdf) {
    const auto& c = windows_[static_cast<std::size_t>(k)].coef;
    const int h = windows_[static_cast<std::size_t>(k)].half(), n = static_cast<int>(c.size());
    const int M = M_;
    bool any = false;
    for (int m = 0; m < M; ++m) {
      pdf(k * M + m, mean_[m], prec_[m]);
      if (!(prec_[m] >= 0) || std::isinf(prec_[m]))
        throw Error("mlpg: frame " + std::to_string(t) + ", element " + std::to_string(k * M + m) +
                    ": the variance is not a positive number");
      if (prec_[m] == 0)
        mean_[m] = 0;  // no information, whatever the mean says
      else if (!std::isfinite(mean_[m]))
        throw Error("mlpg: frame " + std::to_string(t) + ", element " + std::to_string(k * M + m) + ": the mean is not a finite number");
      any |= prec_[m] != 0;
    }
    if (!any) return;
    for (int a = 0; a < n; ++a) {
      const double wa = c[a];
      const int ta = t + a - h;
      if (wa == 0 || ta < 0 || ta >= T) continue;
      double* r = Y(ta);
      for (int m = 0; m < M; ++m) r[m] += wa * prec_[m] * mean_[m];
      for (int b = a; b < n; ++b) {
        const double wb = c[b];
        const int tb = t + b - h;
        if (wb == 0 || tb < 0 || tb >= T) continue;
        double* q = R(ta, tb - ta);
        const double w = wa * wb;
        for (int m = 0; m < M; ++m) q[m] += w * prec_[m];
      }
    }
  }
  // L D L' of row t in place (D(t) at 0, L(t+b, t) at b, for t+b < T), then L y = r at row t.
  // A pivot that elimination has cancelled to rounding (dynamics alone fix no offset) is
  // singular too: a well-posed system keeps at least its frame's static precision there.
  void factor(int t, int T) {
    constexpr double kCancelled = 1e-10;
    const int M = M_, B = B_;
    double* d = R(t, 0);
    std::copy(d, d + M, diagonal_.begin());
    for (int b = 1; b <= B && t - b >= 0; ++b) {
      const double *l = R(t - b, b), *e = R(t - b, 0);
      for (int m = 0; m < M; ++m) d[m] -= l[m] * l[m] * e[m];
    }
    for (int m = 0; m < M; ++m)
      if (!(d[m] > kCancelled * diagonal_[m]) || !std::isfinite(d[m]))
        throw Error("mlpg: the equations are singular at frame " + std::to_string(t) + ", dimension " + std::to_string(m) +
                    " (no static information there)");
    for (int b = 1; b <= B && t + b < T; ++b) {
      double* x = R(t, b);
      for (int j = 1; j + b <= B && t - j >= 0; ++j) {
        const double *l1 = R(t - j, j), *l2 = R(t - j, j + b), *e = R(t - j, 0);
        for (int m = 0; m < M; ++m) x[m] -= l1[m] * l2[m] * e[m];
      }
      for (int m = 0; m < M; ++m) x[m] /= d[m];
    }
    double* r = Y(t);
    for (int b = 1; b <= B && t - b >= 0; ++b) {
      const double *l = R(t - b, b), *y = Y(t - b);
      for (int m = 0; m < M; ++m) r[m] -= l[m] * y[m];
    }
  }
  // D z = y and L' c = z over rows [first, last], from the last, the rows past it taken as 0;
  // into `out` (M values a row, row first at out), or in place (out null).
  void back_substitute(int first, int last, double* out) {
    const int M = M_, B = B_;
    auto X = [&](int t) { return out ? out + static_cast<std::size_t>(t - first) * S_ : Y(t); };
    for (int t = last; t >= first; --t) {
      double *x = X(t), *d = R(t, 0);
      const double* y = Y(t);
      for (int m = 0; m < M; ++m) x[m] = y[m] / d[m];
      for (int b = 1; b <= B && t + b <= last; ++b) {
        const double *l = R(t, b), *z = X(t + b);
        for (int m = 0; m < M; ++m) x[m] -= l[m] * z[m];
      }
    }
  }

 private:
  std::size_t slot(int t) const {
    if constexpr (Ring)
      return static_cast<std::size_t>(t) % capacity_;
    else
      return static_cast<std::size_t>(t);
  }
  static int widest(const std::vector<io::Window>& windows) {
    int L = 0;
    for (const auto& w : windows) L = std::max(L, w.half());
    return L;
  }
  int M_;
  const std::vector<io::Window>& windows_;
  std::size_t S_, capacity_;
  int L_, B_;
  std::size_t row_;
  ZeroedBuffer band_memory_, rhs_memory_;
  double *band_, *rhs_;
  std::vector<double> mean_, prec_, diagonal_;
};

// HTS's edge rule: a dynamic window whose non-zero coefficients reach before the first frame or
// past the last of T is dropped there: window k counts at frames [lo[k], hi[k]).
void edge_rule(const std::vector<io::Window>& windows, int T, std::vector<int>& lo, std::vector<int>& hi) {
  const int W = static_cast<int>(windows.size());
  lo.assign(static_cast<std::size_t>(W), 0);
  hi.assign(static_cast<std::size_t>(W), T);
  for (int k = 1; k < W; ++k) {
    const auto& c = windows[static_cast<std::size_t>(k)].coef;
    const int h = windows[static_cast<std::size_t>(k)].half(), n = static_cast<int>(c.size());
    for (int j = 0; j < n; ++j)
      if (c[j] != 0) {
        lo[static_cast<std::size_t>(k)] = std::max(lo[static_cast<std::size_t>(k)], h - j);
        hi[static_cast<std::size_t>(k)] = std::min(hi[static_cast<std::size_t>(k)], T - (j - h));
      }
  }
}

// The exact solution: one sweep builds, factorises and forward-substitutes, a second
// substitutes backward. pdf(t, j, mean, precision) gives element j of frame t; put(t, m, c)
// takes the result.
template <class Pdf, class Put>
void solve(int T, int M, int W, const std::vector<io::Window>& windows, const Pdf& pdf, const Put& put) {
  if (static_cast<int>(windows.size()) != W)
    throw Error("mlpg: " + std::to_string(windows.size()) + " windows for pdfs of " + std::to_string(W));
  if (T <= 0 || M <= 0) return;
  Equations<false> eq(M, windows, static_cast<std::size_t>(T));
  const int L = eq.half();
  std::vector<int> lo, hi;
  edge_rule(windows, T, lo, hi);
  // Frame f's windows go in together (not window 0's frames, then window 1's, ...), so each
  // row is built in one visit; its terms are summed in frame order, the same sums to rounding.
  for (int f = 0; f < T + L; ++f) {
    if (f < T)
      for (int k = 0; k < W; ++k)
        if (f >= lo[k] && f < hi[k]) eq.add_frame(f, k, T, [&](int j, double& mean, double& prec) { pdf(f, j, mean, prec); });
    if (f - L >= 0) eq.factor(f - L, T);
  }
  eq.back_substitute(0, T - 1, nullptr);
  for (int t = T - 1; t >= 0; --t) {
    const double* c = eq.Y(t);
    for (int m = 0; m < M; ++m) put(t, m, c[m]);
  }
}

}  // namespace

void mlpg(const PdfView& p, const std::vector<io::Window>& windows, double* out) {
  const std::size_t width = static_cast<std::size_t>(p.windows) * static_cast<std::size_t>(p.static_dim);
  const std::size_t M = static_cast<std::size_t>(p.static_dim);
  solve(
      p.frames, p.static_dim, p.windows, windows,
      [&](int t, int j, double& mean, double& prec) {
        const std::size_t e = static_cast<std::size_t>(t) * width + static_cast<std::size_t>(j);
        mean = p.mean[e];
        // 1/variance here rather than in a copy of the pdfs: the same number either way
        prec = p.precision ? p.precision[e] : (std::isinf(p.variance[e]) ? 0.0 : 1.0 / p.variance[e]);
      },
      [&](int t, int m, double c) { out[static_cast<std::size_t>(t) * M + static_cast<std::size_t>(m)] = c; });
}

void mlpg_stream(const float* raw, std::size_t values, int static_dim, int windows, int input_type, const std::vector<io::Window>& w,
                 float* out, const std::string& source) {
  check_stream(static_dim, windows, input_type, source);
  const std::size_t width = static_cast<std::size_t>(static_dim) * static_cast<std::size_t>(windows), frame = 2 * width;
  const int T = static_cast<int>(values / frame);
  const std::size_t M = static_cast<std::size_t>(static_dim);
  solve(
      T, static_dim, windows, w,
      [&](int t, int j, double& mean, double& prec) {
        const float* f = raw + static_cast<std::size_t>(t) * frame;
        decode_stream_pdf(f[j], f[width + static_cast<std::size_t>(j)], input_type, t, static_cast<std::size_t>(j), source, mean, prec);
      },
      [&](int t, int m, double c) { out[static_cast<std::size_t>(t) * M + static_cast<std::size_t>(m)] = static_cast<float>(c); });
}

void mlpg_lookahead(int static_dim, int windows, int input_type, const std::vector<io::Window>& w, int lookahead,
                    const std::function<bool(float*)>& next, const std::function<void(const float*)>& put, const std::string& source) {
  check_stream(static_dim, windows, input_type, source);
  if (static_cast<int>(w.size()) != windows)
    throw Error("mlpg: " + std::to_string(w.size()) + " windows for pdfs of " + std::to_string(windows));
  if (lookahead < 0) throw Error(source, "", "a look-ahead of " + std::to_string(lookahead) + " frames");
  const int M = static_dim, W = windows;
  int L = 0;
  for (const auto& x : w) L = std::max(L, x.half());
  // the rows from the oldest still to write (or to factor against) to the newest a frame touches
  Equations<true> eq(M, w, static_cast<std::size_t>(lookahead + 4 * L + 2));
  const std::size_t width = static_cast<std::size_t>(M) * static_cast<std::size_t>(W), frame = 2 * width;
  std::vector<float> raw(static_cast<std::size_t>(L + 1) * frame);  // the newest frames, not all in for good
  auto raw_of = [&](int f) { return raw.data() + static_cast<std::size_t>(f % (L + 1)) * frame; };
  std::vector<int> lo, hi, end_lo, end_hi;
  edge_rule(w, std::numeric_limits<int>::max() / 2, lo, hi);  // the start's rule; the end's waits for an end
  int opened = 0;
  // frame f's windows into the equations of a sequence of T frames, by the rule hi
  auto add = [&](int f, int T, const std::vector<int>& rule) {
    for (; opened <= std::min(f + L, T - 1); ++opened) eq.open(opened);
    const float* x = raw_of(f);
    for (int k = 0; k < W; ++k)
      if (f >= lo[static_cast<std::size_t>(k)] && f < rule[static_cast<std::size_t>(k)])
        eq.add_frame(f, k, T, [&](int j, double& mean, double& prec) {
          decode_stream_pdf(x[j], x[width + static_cast<std::size_t>(j)], input_type, f, static_cast<std::size_t>(j), source, mean, prec);
        });
  };
  std::vector<double> solution(static_cast<std::size_t>(lookahead + 1) * static_cast<std::size_t>(M)), aside;
  std::vector<float> out(static_cast<std::size_t>(M));
  auto emit = [&](const double* c) {
    for (int m = 0; m < M; ++m) out[static_cast<std::size_t>(m)] = static_cast<float>(c[m]);
    put(out.data());
  };
  int n = 0, written = 0;  // frames read, frames written
  while (next(raw_of(n))) {
    ++n;
    // for good: the frame whose windows reach the newest at most, and the row it completes
    const int f = n - 1 - L;
    if (f >= 0) {
      add(f, std::numeric_limits<int>::max(), hi);
      if (f - L >= 0) eq.factor(f - L, std::numeric_limits<int>::max());
    }
    if (written + lookahead > n - 1) continue;
    // frame n-1-lookahead as the batch solution of the n frames so far gives it: the rows not
    // yet done for good are completed with the newest frames under the end's rule, factored,
    // and the whole substituted back from the provisional end; then put back as they were
    const int first = std::max(0, n - 2 * L);
    eq.save(first, n - 1, aside);
    edge_rule(w, n, end_lo, end_hi);
    for (int g = std::max(0, n - L); g < n; ++g) add(g, n, end_hi);
    for (int r = first; r < n; ++r) eq.factor(r, n);
    eq.back_substitute(written, n - 1, solution.data());
    eq.restore(first, n - 1, aside);
    emit(solution.data());
    ++written;
  }
  // the end: the last frames' windows with the end's rule, the rows to the last, and the frames
  // not yet written from the whole equations (the batch solution's values)
  const int T = n;
  if (T == 0) return;
  edge_rule(w, T, end_lo, end_hi);
  for (int g = std::max(0, T - L); g < T + L; ++g) {
    if (g < T) add(g, T, end_hi);
    if (g - L >= 0 && g - L >= T - 2 * L) eq.factor(g - L, T);
  }
  eq.back_substitute(written, T - 1, nullptr);
  for (; written < T; ++written) emit(eq.Y(written));
}

PdfSequence pdfs_from_stream(const std::vector<float>& raw, int static_dim, int windows, int input_type, const std::string& source) {
  check_stream(static_dim, windows, input_type, source);
  PdfSequence p;
  p.static_dim = static_dim;
  p.windows = windows;
  const std::size_t frame = 2 * p.width();
  p.frames = static_cast<int>(raw.size() / frame);
  p.mean.resize(static_cast<std::size_t>(p.frames) * p.width());
  p.precision.resize(p.mean.size());
  for (int t = 0; t < p.frames; ++t)
    for (std::size_t j = 0; j < p.width(); ++j) {
      const double a = raw[static_cast<std::size_t>(t) * frame + j];
      const double b = raw[static_cast<std::size_t>(t) * frame + p.width() + j];
      const std::size_t e = static_cast<std::size_t>(t) * p.width() + j;
      decode_stream_pdf(a, b, input_type, t, j, source, p.mean[e], p.precision[e]);
    }
  return p;
}

}  // namespace glossa::gen
