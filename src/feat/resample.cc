// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/resample.h"

#include <algorithm>
#include <cmath>

#include <samplerate.h>

#include "glossa/util/error.h"

namespace glossa::feat {
namespace {

// Hermite cubic on [0, T-1] matching a channel's first and last values and end slopes.
struct EdgeCubic {
  double x0 = 0, x1 = 0, s0 = 0, s1 = 0, len = 1;

  static double slope(const io::Track& t, std::size_t c, std::size_t from, std::size_t n) {
    double mt = 0, mx = 0;
    for (std::size_t i = 0; i < n; ++i) mt += static_cast<double>(i), mx += t.at(from + i, c);
    mt /= static_cast<double>(n);
    mx /= static_cast<double>(n);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double dt = static_cast<double>(i) - mt;
      num += dt * (t.at(from + i, c) - mx);
      den += dt * dt;
    }
    return den > 0 ? num / den : 0.0;
  }

  static EdgeCubic fit(const io::Track& t, std::size_t c, std::size_t window) {
    const std::size_t T = t.frames();
    EdgeCubic e;
    e.x0 = t.at(0, c);
    e.x1 = t.at(T - 1, c);
    if (T < 2) return e;
    const std::size_t n = std::min(window, T);
    e.s0 = slope(t, c, 0, n);
    e.s1 = slope(t, c, T - n, n);
    e.len = static_cast<double>(T - 1);
    return e;
  }

  double operator()(double t) const {
    const double u = t / len, h = len;
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * x0 + (u3 - 2 * u2 + u) * h * s0 + (-2 * u3 + 3 * u2) * x1 + (u3 - u2) * h * s1;
  }
};

}  // namespace

bool same_rate(double a, double b) { return std::abs(a - b) <= 1e-9 * b; }

std::size_t resampled_length(std::size_t frames, double in_rate, double out_rate) {
  return static_cast<std::size_t>(std::llround(static_cast<double>(frames) * out_rate / in_rate));
}

io::Track resample(const io::Track& in, double out_rate) {
  if (!(in.rate > 0) || !(out_rate > 0)) throw Error("resample: rates must be positive");
  if (same_rate(in.rate, out_rate)) return in;
  const double ratio = out_rate / in.rate;
  if (ratio > 256.0 || ratio < 1.0 / 256.0)
    throw Error("resample: ratio " + std::to_string(ratio) + " is outside libsamplerate's 1/256..256");
  const std::size_t T = in.frames(), C = in.channels();
  const std::size_t out_frames = resampled_length(T, in.rate, out_rate);
  if (out_frames == 0) throw Error("resample: too few frames to resample");

  // Per-channel cubic through the end values with the end slopes (least squares over about
  // 20 ms): the residual starts and ends at zero with zero slope, so the converter's implicit
  // zeros beyond the ends meet it smoothly instead of ringing from a kink.
  std::vector<EdgeCubic> trend(C);
  for (std::size_t c = 0; c < C; ++c) trend[c] = EdgeCubic::fit(in, c, std::max<std::size_t>(3, static_cast<std::size_t>(in.rate * 0.02)));
  // Zero tail so the converter has input past the last output frame's filter support.
  const std::size_t pad = static_cast<std::size_t>(std::ceil(64.0 / std::min(ratio, 1.0))) + 8;
  std::vector<float> src((T + pad) * C, 0.0f);
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t c = 0; c < C; ++c) src[t * C + c] = static_cast<float>(in.at(t, c) - trend[c](static_cast<double>(t)));
  const std::size_t capacity = static_cast<std::size_t>(std::ceil(static_cast<double>(T + pad) * ratio)) + 16;
  std::vector<float> dst(capacity * C);

  SRC_DATA job{};
  job.data_in = src.data();
  job.input_frames = static_cast<long>(T + pad);
  job.data_out = dst.data();
  job.output_frames = static_cast<long>(capacity);
  job.end_of_input = 1;
  job.src_ratio = ratio;
  int err = src_simple(&job, SRC_SINC_BEST_QUALITY, static_cast<int>(C));
  if (err != 0) throw Error(std::string("resample: libsamplerate: ") + src_strerror(err));
  if (static_cast<std::size_t>(job.output_frames_gen) < out_frames)
    throw Error("resample: libsamplerate produced " + std::to_string(job.output_frames_gen) + " frames, " + std::to_string(out_frames) +
                " expected");

  io::Track out;
  out.rate = out_rate;
  out.start_time = in.start_time;
  out.names = in.names;
  out.data.resize(out_frames * C);
  for (std::size_t k = 0; k < out_frames; ++k) {
    const double t_in = static_cast<double>(k) / ratio;  // position in input frames
    for (std::size_t c = 0; c < C; ++c) out.at(k, c) = dst[k * C + c] + trend[c](t_in);
  }
  return out;
}

}  // namespace glossa::feat
