// SPDX-License-Identifier: GPL-3.0-or-later
// HTK's analysis formulas on known signals (HTK Book ch. 5): frame count, raw log energy,
// energy normalisation, C0, lifter, regression deltas and _Z.
#include "glossa/audio/mfcc.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace glossa::audio {
namespace {

MfccConfig config(const std::string& kind) {
  io::HtkConfig c;
  c.values = {{"TARGETKIND", kind}, {"WINDOWSIZE", "250000.0"}, {"TARGETRATE", "100000.0"},
              {"NUMCHANS", "26"},   {"NUMCEPS", "12"},          {"ENORMALISE", "F"}};
  return mfcc_config(c, "test");
}

std::vector<float> sine(double hz, double amp, std::size_t n, double rate = 16000) {
  std::vector<float> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<float>(amp * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate));
  return s;
}

TEST(Mfcc, FrameCountIsHtks) {
  // (n - window) / shift + 1 whole frames: 16000 samples, 400-sample window, 160 shift -> 98
  auto p = compute_mfcc(sine(440, 1000, 16000), 16000, config("MFCC"), "t");
  EXPECT_EQ(p.frames(), 98u);
  EXPECT_EQ(p.dim, 12);
  EXPECT_EQ(p.sample_period, 100000);
}

TEST(Mfcc, RawEnergyIsLogSumOfSquares) {
  // A constant 100 over 400 samples: sum of squares 4e6 (before pre-emphasis and window).
  std::vector<float> dc(4000, 100.0f);
  auto p = compute_mfcc(dc, 16000, config("MFCC_E"), "t");
  EXPECT_NEAR(p.frame(3)[12], std::log(400 * 100.0 * 100.0), 1e-5);
}

TEST(Mfcc, EnergyNormalisationPutsTheLoudestFrameAtOne) {
  io::HtkConfig c;
  c.values = {{"TARGETKIND", "MFCC_E"}, {"WINDOWSIZE", "250000.0"}, {"TARGETRATE", "100000.0"}, {"NUMCHANS", "26"}};
  MfccConfig m = mfcc_config(c, "test");  // ENORMALISE defaults to T, ESCALE 0.1, SILFLOOR 50
  std::vector<float> s = sine(300, 3000, 16000);
  for (std::size_t i = 0; i < 8000; ++i) s[i] *= 0.001f;  // a quiet first half, 60 dB down
  auto p = compute_mfcc(s, 16000, m, "t");
  double max = -1e9, min = 1e9;
  for (std::size_t t = 0; t < p.frames(); ++t) {
    max = std::max<double>(max, p.frame(t)[12]);
    min = std::min<double>(min, p.frame(t)[12]);
  }
  EXPECT_NEAR(max, 1.0, 1e-6);
  // floored 50 dB below the maximum: 1 - 0.1 * 50 ln(10) / 10
  EXPECT_NEAR(min, 1.0 - 0.1 * 50 * std::log(10.0) / 10, 1e-5);
}

TEST(Mfcc, C0IsTheScaledSumOfLogFilterbank) {
  auto fb = compute_mfcc(sine(1000, 2000, 4000), 16000, config("FBANK"), "t");
  auto c0 = compute_mfcc(sine(1000, 2000, 4000), 16000, config("MFCC_0"), "t");
  double sum = 0;
  for (int k = 0; k < 26; ++k) sum += fb.frame(5)[k];
  EXPECT_NEAR(c0.frame(5)[12], sum * std::sqrt(2.0 / 26), 1e-4);
}

TEST(Mfcc, LifterScalesCepstraByHtksSine) {
  auto plain = config("MFCC");
  plain.lifter = 0;
  auto p0 = compute_mfcc(sine(700, 2000, 4000), 16000, plain, "t");
  auto p22 = compute_mfcc(sine(700, 2000, 4000), 16000, config("MFCC"), "t");
  for (int j = 1; j <= 12; ++j) EXPECT_NEAR(p22.frame(4)[j - 1], p0.frame(4)[j - 1] * (1 + 11 * std::sin(std::numbers::pi * j / 22)), 1e-3);
}

TEST(Mfcc, DeltasAreHtksRegressionWithEdgesRepeated) {
  auto p = compute_mfcc(sine(500, 1000, 8000), 16000, config("MFCC_D_A"), "t");
  ASSERT_EQ(p.dim, 36);
  const auto n = static_cast<long>(p.frames());
  auto c = [&](long t, int d) { return static_cast<double>(p.frame(static_cast<std::size_t>(std::clamp(t, 0L, n - 1)))[d]); };
  for (long t : {0L, 1L, 10L, n - 1}) {
    double want = 0;
    for (int th = 1; th <= 2; ++th) want += th * (c(t + th, 0) - c(t - th, 0));
    EXPECT_NEAR(p.frame(static_cast<std::size_t>(t))[12], want / 10.0, 1e-4) << "frame " << t;
  }
}

TEST(Mfcc, ZeroMeanRemovesTheCepstralMean) {
  auto p = compute_mfcc(sine(900, 1500, 8000), 16000, config("MFCC_E_Z"), "t");
  for (int d = 0; d < 12; ++d) {
    double m = 0;
    for (std::size_t t = 0; t < p.frames(); ++t) m += p.frame(t)[d];
    EXPECT_NEAR(m / static_cast<double>(p.frames()), 0.0, 1e-4);
  }
}

TEST(Mfcc, BadConfigurationsAndShortAudioAreErrors) {
  io::HtkConfig c;
  c.values = {{"TARGETKIND", "LPC"}};
  EXPECT_THROW(mfcc_config(c, "x"), Error);
  c.values = {{"TARGETKIND", "MFCC_E_N_D"}};
  EXPECT_THROW(mfcc_config(c, "x"), Error);
  c.values = {{"NUMCHANS", "abc"}};
  EXPECT_THROW(mfcc_config(c, "x"), Error);
  EXPECT_THROW(compute_mfcc(std::vector<float>(100, 1.0f), 16000, config("MFCC"), "t"), Error);
}

}  // namespace
}  // namespace glossa::audio
