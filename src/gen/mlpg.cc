// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/mlpg.h"

#include <algorithm>
#include <cmath>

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

// The exact solution for every static dimension at once: the band of W'U^-1W and the
// right-hand side are laid out dimension-fastest, so each step of the build, of the L D L'
// factorisation and of the substitutions runs over the M dimensions in one contiguous inner
// loop. One sweep builds, factorises and forward-substitutes: row t is complete once the
// frames its windows reach (up to t + the widest half window) are in, and then only rows just
// before it are needed, still in cache; a second sweep substitutes backward.
// pdf(t, j, mean, precision) gives element j of frame t; put(t, m, c) takes the result.
template <class Pdf, class Put>
void solve(int T, int M, int W, const std::vector<io::Window>& windows, const Pdf& pdf, const Put& put) {
  if (static_cast<int>(windows.size()) != W)
    throw Error("mlpg: " + std::to_string(windows.size()) + " windows for pdfs of " + std::to_string(W));
  if (T <= 0 || M <= 0) return;
  int L = 0;
  for (const auto& w : windows) L = std::max(L, w.half());
  const int B = 2 * L;  // half-bandwidth of W'U^-1W
  const std::size_t S = static_cast<std::size_t>(M), row = static_cast<std::size_t>(B + 1) * S;
  // band[(t (B+1) + b) M + m] = R_m(t, t+b); rhs[t M + m]
  const ZeroedBuffer band_memory(static_cast<std::size_t>(T) * row * sizeof(double)),
      rhs_memory(static_cast<std::size_t>(T) * S * sizeof(double));
  double *const band = band_memory.as<double>(), *const rhs = rhs_memory.as<double>();
  auto R = [&](int t, int b) { return &band[static_cast<std::size_t>(t) * row + static_cast<std::size_t>(b) * S]; };
  auto Y = [&](int t) { return &rhs[static_cast<std::size_t>(t) * S]; };
  // HTS's edge rule: a dynamic row whose window reaches past either end is dropped
  std::vector<int> lo(W, 0), hi(W, T);
  for (int k = 1; k < W; ++k) {
    const auto& c = windows[k].coef;
    const int h = windows[k].half(), n = static_cast<int>(c.size());
    for (int j = 0; j < n; ++j)
      if (c[j] != 0) {
        lo[k] = std::max(lo[k], h - j);
        hi[k] = std::min(hi[k], T - (j - h));
      }
  }
  std::vector<double> mean(S), prec(S);
  auto add_frame = [&](int t, int k) {
    const auto& c = windows[k].coef;
    const int h = windows[k].half(), n = static_cast<int>(c.size());
    bool any = false;
    for (int m = 0; m < M; ++m) {
      pdf(t, k * M + m, mean[m], prec[m]);
      if (!(prec[m] >= 0) || std::isinf(prec[m]))
        throw Error("mlpg: frame " + std::to_string(t) + ", element " + std::to_string(k * M + m) +
                    ": the variance is not a positive number");
      if (prec[m] == 0)
        mean[m] = 0;  // no information, whatever the mean says
      else if (!std::isfinite(mean[m]))
        throw Error("mlpg: frame " + std::to_string(t) + ", element " + std::to_string(k * M + m) + ": the mean is not a finite number");
      any |= prec[m] != 0;
    }
    if (!any) return;
    for (int a = 0; a < n; ++a) {
      const double wa = c[a];
      const int ta = t + a - h;
      if (wa == 0 || ta < 0 || ta >= T) continue;
      double* r = Y(ta);
      for (int m = 0; m < M; ++m) r[m] += wa * prec[m] * mean[m];
      for (int b = a; b < n; ++b) {
        const double wb = c[b];
        const int tb = t + b - h;
        if (wb == 0 || tb < 0 || tb >= T) continue;
        double* q = R(ta, tb - ta);
        const double w = wa * wb;
        for (int m = 0; m < M; ++m) q[m] += w * prec[m];
      }
    }
  };
  // L D L' of row t in place (D(t) at 0, L(t+b, t) at b), then L y = r at row t.
  // A pivot that elimination has cancelled to rounding (dynamics alone fix no offset) is singular
  // too: a well-posed system keeps at least its frame's static precision there.
  constexpr double kCancelled = 1e-10;
  std::vector<double> diagonal(S);
  auto factor_row = [&](int t) {
    double* d = R(t, 0);
    std::copy(d, d + M, diagonal.begin());
    for (int b = 1; b <= B && t - b >= 0; ++b) {
      const double *l = R(t - b, b), *e = R(t - b, 0);
      for (int m = 0; m < M; ++m) d[m] -= l[m] * l[m] * e[m];
    }
    for (int m = 0; m < M; ++m)
      if (!(d[m] > kCancelled * diagonal[m]) || !std::isfinite(d[m]))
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
  };
  // Frame f's windows go in together (not window 0's frames, then window 1's, ...), so each
  // row is built in one visit; its terms are summed in frame order, the same sums to rounding.
  for (int f = 0; f < T + L; ++f) {
    if (f < T)
      for (int k = 0; k < W; ++k)
        if (f >= lo[k] && f < hi[k]) add_frame(f, k);
    if (f - L >= 0) factor_row(f - L);
  }
  // D z = y and L' c = z, from the last frame.
  for (int t = T - 1; t >= 0; --t) {
    double *r = Y(t), *d = R(t, 0);
    for (int m = 0; m < M; ++m) r[m] /= d[m];
    for (int b = 1; b <= B && t + b < T; ++b) {
      const double *l = R(t, b), *z = Y(t + b);
      for (int m = 0; m < M; ++m) r[m] -= l[m] * z[m];
    }
    for (int m = 0; m < M; ++m) put(t, m, r[m]);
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
