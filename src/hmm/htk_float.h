// SPDX-License-Identifier: GPL-3.0-or-later
// HTK's single-precision arithmetic (HMath.h, HModel.c), where glossa reproduces HInit and
// HRest step for step: float models, float sums, HTK's log zero and its log-add.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>

namespace glossa::hmm::htk {

constexpr double kLZero = -1.0e10;           // LZERO: ~log(0)
constexpr double kLSmall = -0.5e10;          // LSMALL: log values below are taken as log(0)
constexpr double kMinEArg = -708.3;          // MINEARG: the lowest argument of exp()
constexpr double kMinLArg = 2.45e-308;       // MINLARG: the lowest argument of log()
constexpr double kTwoPi = 6.28318530717959;  // TPI

// LAdd: log(e^x + e^y), a term more than log(-LZERO) below the other dropped
inline double log_add(double x, double y) {
  static const double min_log_exp = -std::log(-kLZero);
  if (x < y) std::swap(x, y);
  const double diff = y - x;
  if (diff < min_log_exp) return x < kLSmall ? kLZero : x;
  return x + std::log(1.0 + std::exp(diff));
}

// FixDiagGConst: D ln(2 pi) + sum ln var, summed in float
inline float diag_gconst(const float* var, std::size_t D) {
  float sum = static_cast<float>(static_cast<double>(D) * std::log(kTwoPi));
  for (std::size_t d = 0; d < D; ++d) sum += static_cast<float>(var[d] <= kMinLArg ? kLZero : std::log(static_cast<double>(var[d])));
  return sum;
}

// DOutP: the log density of x, summed in float from the float gConst
inline float diag_outp(float gconst, const float* mean, const float* var, const float* x, std::size_t D) {
  float sum = gconst;
  for (std::size_t d = 0; d < D; ++d) {
    const float xmm = x[d] - mean[d];
    sum += xmm * xmm / var[d];
  }
  return static_cast<float>(-0.5 * sum);
}

}  // namespace glossa::hmm::htk
