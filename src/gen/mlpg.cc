// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/mlpg.h"

#include <algorithm>
#include <cmath>

#include "glossa/util/error.h"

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

void mlpg(const PdfView& p, const std::vector<io::Window>& windows, double* out) {
  if (static_cast<int>(windows.size()) != p.windows)
    throw Error("mlpg: " + std::to_string(windows.size()) + " windows for pdfs of " + std::to_string(p.windows));
  const int T = p.frames, M = p.static_dim;
  if (T <= 0 || M <= 0) return;
  int L = 0;
  for (const auto& w : windows) L = std::max(L, w.half());
  const int B = 2 * L;  // half-bandwidth of W'U^-1W
  const std::size_t width = static_cast<std::size_t>(p.windows) * static_cast<std::size_t>(M);
  // Which (window, frame) rows HTS's edge rule keeps.
  std::vector<char> keep(static_cast<std::size_t>(p.windows) * static_cast<std::size_t>(T), 1);
  for (int k = 1; k < p.windows; ++k) {
    const auto& c = windows[k].coef;
    const int h = windows[k].half();
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < static_cast<int>(c.size()); ++j)
        if (c[j] != 0 && (t + j - h < 0 || t + j - h >= T)) keep[k * T + t] = 0;
  }
  // band[t][b] = R(t, t+b), b = 0..B
  std::vector<double> band(static_cast<std::size_t>(T) * static_cast<std::size_t>(B + 1)), rhs(static_cast<std::size_t>(T));
  auto R = [&](int t, int b) -> double& {
    return band[static_cast<std::size_t>(t) * static_cast<std::size_t>(B + 1) + static_cast<std::size_t>(b)];
  };
  for (int m = 0; m < M; ++m) {
    std::fill(band.begin(), band.end(), 0.0);
    std::fill(rhs.begin(), rhs.end(), 0.0);
    for (int k = 0; k < p.windows; ++k) {
      const auto& c = windows[k].coef;
      const int h = windows[k].half(), n = static_cast<int>(c.size());
      for (int t = 0; t < T; ++t) {
        if (!keep[k * T + t]) continue;
        const std::size_t e = static_cast<std::size_t>(t) * width + static_cast<std::size_t>(k * M + m);
        // 1/variance here rather than in a copy of the pdfs: the same number either way
        const double prec = p.precision ? p.precision[e] : (std::isinf(p.variance[e]) ? 0.0 : 1.0 / p.variance[e]);
        if (prec == 0) continue;
        const double pm = prec * p.mean[e];
        for (int a = 0; a < n; ++a) {
          const double wa = c[a];
          const int ta = t + a - h;
          if (wa == 0 || ta < 0 || ta >= T) continue;
          rhs[ta] += wa * pm;
          for (int b = a; b < n; ++b) {
            const double wb = c[b];
            const int tb = t + b - h;
            if (wb == 0 || tb < 0 || tb >= T) continue;
            R(ta, tb - ta) += prec * wa * wb;
          }
        }
      }
    }
    // L D L' in place: band row t holds D(t) at 0 and L(t+b, t) at b.
    for (int t = 0; t < T; ++t) {
      for (int b = 1; b <= B && t - b >= 0; ++b) R(t, 0) -= R(t - b, b) * R(t - b, b) * R(t - b, 0);
      if (!(R(t, 0) > 0) || !std::isfinite(R(t, 0)))
        throw Error("mlpg: the equations are singular at frame " + std::to_string(t) + ", dimension " + std::to_string(m) +
                    " (no static information there)");
      for (int b = 1; b <= B && t + b < T; ++b) {
        double v = R(t, b);
        for (int j = 1; j + b <= B && t - j >= 0; ++j) v -= R(t - j, j) * R(t - j, j + b) * R(t - j, 0);
        R(t, b) = v / R(t, 0);
      }
    }
    // Forward (L y = r), scale (D z = y), backward (L' c = z).
    for (int t = 0; t < T; ++t)
      for (int b = 1; b <= B && t - b >= 0; ++b) rhs[t] -= R(t - b, b) * rhs[t - b];
    for (int t = 0; t < T; ++t) rhs[t] /= R(t, 0);
    for (int t = T - 1; t >= 0; --t)
      for (int b = 1; b <= B && t + b < T; ++b) rhs[t] -= R(t, b) * rhs[t + b];
    for (int t = 0; t < T; ++t) out[static_cast<std::size_t>(t) * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)] = rhs[t];
  }
}

PdfSequence pdfs_from_stream(const std::vector<float>& raw, int static_dim, int windows, int input_type, const std::string& source) {
  if (static_dim < 1 || windows < 1) throw Error(source, "", "a pdf stream needs at least one static dimension and one window");
  if (input_type < 0 || input_type > 2) throw Error(source, "", "input type " + std::to_string(input_type) + " (expected 0, 1 or 2)");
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
      auto where = [&] { return "frame " + std::to_string(t) + ", element " + std::to_string(j); };
      if (input_type == 0) {
        if (!(b > 0)) throw Error(source, where(), "variance must be positive, found " + std::to_string(b));
        p.mean[e] = a;
        p.precision[e] = 1.0 / b;
      } else {
        if (b < 0) throw Error(source, where(), "inverse variance must not be negative, found " + std::to_string(b));
        p.precision[e] = b;
        p.mean[e] = input_type == 1 ? a : (b > 0 ? a / b : 0.0);
      }
    }
  return p;
}

}  // namespace glossa::gen
