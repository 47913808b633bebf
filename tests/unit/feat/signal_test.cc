// SPDX-License-Identifier: GPL-3.0-or-later
// Gap filling, resampling, smoothing and normalisation of tracks.
#include <cmath>
#include <numbers>

#include "../test_util.h"
#include "glossa/feat/channel_map.h"
#include "glossa/feat/gap_fill.h"
#include "glossa/feat/lowpass.h"
#include "glossa/feat/normalise.h"
#include "glossa/feat/resample.h"

namespace glossa::feat {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

io::Track one_channel(std::vector<double> v, double rate) {
  io::Track t;
  t.rate = rate;
  t.names = {"c"};
  t.data = std::move(v);
  return t;
}

io::Track sine(double freq, double rate, std::size_t n, double phase = 0.3) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 3.0 + 2.0 * std::sin(2 * std::numbers::pi * freq * static_cast<double>(i) / rate + phase);
  return one_channel(v, rate);
}

TEST(GapFill, InterpolatesInsideAndHoldsAtTheEnds) {
  io::Track t = one_channel({kNaN, 1, kNaN, kNaN, 4, kNaN}, 100);
  EXPECT_EQ(fill_gaps(t, 0.05, "g"), 4u);
  EXPECT_EQ(t.data, (std::vector<double>{1, 1, 2, 3, 4, 4}));
}

TEST(GapFill, LongGapIsAnErrorNamingTheSpan) {
  io::Track t = one_channel({1, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, 8}, 100);
  t.start_time = 1.0;
  EXPECT_GLOSSA_ERROR(fill_gaps(t, 0.05, "x.ema"), "x.ema: channel c, 1.010-1.070 s: 6 missing samples");
  io::Track all = one_channel({kNaN, kNaN}, 100);
  EXPECT_GLOSSA_ERROR(fill_gaps(all, 10, "y.ema"), "has no real samples");
}

TEST(Resample, KeepsASlowSineInPlace) {
  // 5 Hz sine at 500 Hz -> 200 Hz (MOCHA) and 100 Hz -> 200 Hz (Haskins): output frame k is
  // the signal at k / 200 s, away from the edges within the converter's accuracy.
  for (double in_rate : {500.0, 100.0, 145.645}) {
    io::Track in = sine(5, in_rate, static_cast<std::size_t>(in_rate * 2));
    io::Track out = resample(in, 200);
    EXPECT_EQ(out.frames(), resampled_length(in.frames(), in_rate, 200));
    EXPECT_EQ(out.rate, 200);
    double worst = 0;
    for (std::size_t k = 20; k + 20 < out.frames(); ++k) {
      double want = 3.0 + 2.0 * std::sin(2 * std::numbers::pi * 5 * static_cast<double>(k) / 200 + 0.3);
      worst = std::max(worst, std::abs(out.at(k, 0) - want));
    }
    EXPECT_LT(worst, 2e-3) << in_rate;
  }
}

TEST(Resample, RemovesWhatTheNewRateCannotCarry) {
  // 180 Hz at 500 Hz is above the 100 Hz Nyquist of 200 Hz: it must not alias into the output.
  io::Track in = sine(180, 500, 2000);
  io::Track out = resample(in, 200);
  double worst = 0;
  for (std::size_t k = 40; k + 40 < out.frames(); ++k) worst = std::max(worst, std::abs(out.at(k, 0) - 3.0));
  EXPECT_LT(worst, 0.02);
}

TEST(Resample, SameRateIsIdentity) {
  io::Track in = sine(5, 200, 50);
  EXPECT_EQ(resample(in, 200).data, in.data);
}

TEST(Lowpass, ZeroPhaseKeepsSlowAndRemovesFast) {
  io::Track slow = sine(2, 200, 400), fast = sine(60, 200, 400);
  io::Track s = slow, f = fast;
  lowpass_zero_phase(s, 15);
  lowpass_zero_phase(f, 15);
  double ws = 0, wf = 0;
  for (std::size_t k = 0; k < s.frames(); ++k) {
    ws = std::max(ws, std::abs(s.at(k, 0) - slow.at(k, 0)));
    // Odd reflection holds each end at its own sample, so judge the fast tone inside.
    if (k >= 20 && k + 20 < s.frames()) wf = std::max(wf, std::abs(f.at(k, 0) - 3.0));
  }
  EXPECT_LT(ws, 0.01);  // no delay, no droop at the ends
  EXPECT_LT(wf, 0.005);
  EXPECT_THROW(lowpass_zero_phase(s, 150), Error);
}

TEST(Normalise, StatisticsRoundTripAndApply) {
  test::TempDir dir;
  StatsAccumulator acc;
  acc.add(one_channel({1, 3}, 100));
  acc.add(one_channel({5, 7}, 100));
  ChannelStats s = acc.finish();
  EXPECT_DOUBLE_EQ(s.mean[0], 4);
  EXPECT_DOUBLE_EQ(s.stddev[0], std::sqrt(5.0));
  write_stats(dir.file("stats"), s);
  ChannelStats r = read_stats(dir.file("stats"));
  EXPECT_EQ(r.names, s.names);
  EXPECT_DOUBLE_EQ(r.stddev[0], s.stddev[0]);
  io::Track t = one_channel({4, 4 + std::sqrt(5.0)}, 100);
  normalise(t, r, "stats");
  EXPECT_NEAR(t.data[1], 1.0, 1e-12);
  io::Track other = one_channel({1}, 100);
  other.names = {"d"};
  EXPECT_GLOSSA_ERROR(normalise(other, r, "stats"), "other channels");
}

TEST(ChannelMap, NamesIndicesAlternativesScaleAndFlips) {
  io::Track in;
  in.rate = 100;
  in.names = {"a", "b", "c", "d", "e", "f", "g"};
  in.data = {1, 2, 3, 4, 5, 6, 7};
  ChannelMap m{parse_channel_list("g,0,zz|b,c,4,f"), 2.0, true, false};
  io::Track out = map_channels(in, m, "in.ema");
  EXPECT_EQ(out.names, kGlossaChannels);
  EXPECT_EQ(out.data, (std::vector<double>{-14, 2, -4, 6, -10, 12}));
  EXPECT_GLOSSA_ERROR(map_channels(in, {parse_channel_list("a,b,c,d,e,nope"), 1, false, false}, "in.ema"), "in.ema: no channel 'nope'");
  EXPECT_GLOSSA_ERROR(parse_channel_list("a,b"), "six channels");
  EXPECT_GLOSSA_ERROR(find_corpus_preset("timit"), "known: mocha, xrmb, haskins");
}

}  // namespace
}  // namespace glossa::feat
