// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/lowpass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "glossa/util/error.h"

namespace glossa::feat {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Bilinear-transform Butterworth low-pass (Q = 1/sqrt 2).
Biquad butterworth(double cutoff, double rate) {
  const double w = std::tan(std::numbers::pi * cutoff / rate);
  const double q = std::numbers::sqrt2;  // 1/Q
  const double n = 1.0 / (1.0 + q * w + w * w);
  return {w * w * n, 2.0 * w * w * n, w * w * n, 2.0 * (w * w - 1.0) * n, (1.0 - q * w + w * w) * n};
}

void run(const Biquad& f, std::vector<double>& x) {
  // Direct form II transposed, started in the steady state of the first sample.
  const double x0 = x.front();
  double z1 = x0 * (1.0 - f.b0), z2 = x0 * (f.b2 - f.a2);
  for (double& v : x) {
    const double y = f.b0 * v + z1;
    z1 = f.b1 * v - f.a1 * y + z2;
    z2 = f.b2 * v - f.a2 * y;
    v = y;
  }
}

}  // namespace

void lowpass_zero_phase(io::Track& track, double cutoff_hz) {
  if (!(cutoff_hz > 0) || cutoff_hz >= track.rate / 2)
    throw Error("low-pass cut-off " + std::to_string(cutoff_hz) + " Hz must be between 0 and " + std::to_string(track.rate / 2) +
                " Hz (half the rate)");
  const Biquad f = butterworth(cutoff_hz, track.rate);
  const std::size_t T = track.frames();
  if (T < 2) return;
  // About three time constants of the filter, within the signal's length.
  const std::size_t pad = std::min(T - 1, static_cast<std::size_t>(std::ceil(3.0 * track.rate / cutoff_hz)));
  std::vector<double> x(T + 2 * pad);
  for (std::size_t c = 0; c < track.channels(); ++c) {
    const double first = track.at(0, c), last = track.at(T - 1, c);
    for (std::size_t i = 0; i < pad; ++i) x[i] = 2 * first - track.at(pad - i, c);
    for (std::size_t t = 0; t < T; ++t) x[pad + t] = track.at(t, c);
    for (std::size_t i = 0; i < pad; ++i) x[pad + T + i] = 2 * last - track.at(T - 2 - i, c);
    run(f, x);
    std::reverse(x.begin(), x.end());
    run(f, x);
    std::reverse(x.begin(), x.end());
    for (std::size_t t = 0; t < T; ++t) track.at(t, c) = x[pad + t];
  }
}

}  // namespace glossa::feat
