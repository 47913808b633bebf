// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/delta.h"

#include <algorithm>

#include "glossa/util/error.h"

namespace glossa::feat {

namespace {

template <typename T>
std::vector<T> windowed(const std::vector<T>& x, int dim, const std::vector<io::Window>& windows) {
  if (dim <= 0 || x.size() % static_cast<std::size_t>(dim) != 0) throw Error("apply_windows: data is not a whole number of frames");
  if (windows.empty()) throw Error("apply_windows: no windows");
  const long frames = static_cast<long>(x.size() / static_cast<std::size_t>(dim));
  const std::size_t D = static_cast<std::size_t>(dim), K = windows.size(), out_dim = D * K;
  std::vector<T> out(static_cast<std::size_t>(frames) * out_dim);
  std::vector<double> acc(D);
  for (std::size_t k = 0; k < K; ++k) {
    const auto& w = windows[k].coef;
    const long L = windows[k].half();
    for (long t = 0; t < frames; ++t) {
      std::fill(acc.begin(), acc.end(), 0.0);
      for (long j = 0; j < static_cast<long>(w.size()); ++j) {
        if (w[j] == 0.0) continue;
        const long s = std::clamp(t + j - L, 0L, frames - 1);
        const T* src = x.data() + static_cast<std::size_t>(s) * D;
        const double c = w[j];
        for (std::size_t d = 0; d < D; ++d) acc[d] += c * src[d];
      }
      T* dst = out.data() + static_cast<std::size_t>(t) * out_dim + k * D;
      for (std::size_t d = 0; d < D; ++d) dst[d] = static_cast<T>(acc[d]);
    }
  }
  return out;
}

}  // namespace

std::vector<float> apply_windows(const std::vector<float>& x, int dim, const std::vector<io::Window>& windows) {
  return windowed(x, dim, windows);
}

std::vector<double> apply_windows(const std::vector<double>& x, int dim, const std::vector<io::Window>& windows) {
  return windowed(x, dim, windows);
}

}  // namespace glossa::feat
