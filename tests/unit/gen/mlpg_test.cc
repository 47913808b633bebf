// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/mlpg.h"

#include <cmath>
#include <random>

#include "../test_util.h"
#include "glossa/gen/global_variance.h"
#include "glossa/gen/model_sequence.h"

namespace glossa::gen {
namespace {

PdfSequence random_pdfs(int T, int M, int W, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  PdfSequence p;
  p.frames = T;
  p.static_dim = M;
  p.windows = W;
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < W * M; ++j) {
      p.mean.push_back(4 * U(rng) - 2);
      p.precision.push_back(1.0 / (0.05 + U(rng)));
    }
  return p;
}

// Dense normal equations with the same edge rule, solved by Gaussian elimination.
std::vector<double> dense(const PdfSequence& p, const std::vector<io::Window>& w) {
  const int T = p.frames, M = p.static_dim;
  std::vector<double> out(static_cast<std::size_t>(T * M));
  for (int m = 0; m < M; ++m) {
    std::vector<std::vector<double>> A(T, std::vector<double>(T + 1, 0.0));
    for (int k = 0; k < p.windows; ++k) {
      const auto& c = w[k].coef;
      const int h = w[k].half();
      for (int t = 0; t < T; ++t) {
        std::vector<double> row(T, 0.0);
        bool ok = true;
        for (int j = 0; j < static_cast<int>(c.size()); ++j) {
          const int s = t + j - h;
          if (c[j] == 0) continue;
          if (s < 0 || s >= T) {
            ok = false;
            continue;
          }
          row[s] += c[j];
        }
        if (!ok && k > 0) continue;
        const double prec = p.precision[t * p.width() + k * M + m], mu = p.mean[t * p.width() + k * M + m];
        for (int a = 0; a < T; ++a) {
          if (row[a] == 0) continue;
          for (int b = 0; b < T; ++b) A[a][b] += prec * row[a] * row[b];
          A[a][T] += prec * row[a] * mu;
        }
      }
    }
    for (int i = 0; i < T; ++i)
      for (int r = i + 1; r < T; ++r) {
        const double f = A[r][i] / A[i][i];
        for (int c = i; c <= T; ++c) A[r][c] -= f * A[i][c];
      }
    for (int i = T - 1; i >= 0; --i) {
      double v = A[i][T];
      for (int c = i + 1; c < T; ++c) v -= A[i][c] * out[c * M + m];
      out[i * M + m] = v / A[i][i];
    }
  }
  return out;
}

TEST(Mlpg, EqualsADenseSolveOfTheSameEquations) {
  const std::vector<std::vector<io::Window>> window_sets = {
      io::default_windows(), regression_windows(2, 2, 3), {io::Window{{1.0}}, io::Window{{-1.0, 1.0, 0.0}}}};
  for (const auto& w : window_sets)
    for (int T : {1, 2, 5, 13, 40}) {
      PdfSequence p = random_pdfs(T, 3, static_cast<int>(w.size()), 11u + static_cast<unsigned>(T));
      auto fast = mlpg(p, w), ref = dense(p, w);
      for (std::size_t i = 0; i < fast.size(); ++i)
        EXPECT_NEAR(fast[i], ref[i], 1e-9 * std::max(1.0, std::abs(ref[i]))) << "T=" << T << " i=" << i;
    }
}

TEST(Mlpg, StaticOnlyGivesTheMeansAndZeroPrecisionIsNoInformation) {
  PdfSequence p = random_pdfs(7, 2, 1, 3);
  auto c = mlpg(p, {io::Window{{1.0}}});
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c[i], p.mean[i], 1e-12);
  p.precision[0] = 0;
  EXPECT_GLOSSA_ERROR(mlpg(p, {io::Window{{1.0}}}), "singular at frame 0, dimension 0");
}

TEST(Mlpg, RegressionWindowsAreSptks) {
  auto w = regression_windows(2, 1, 1);
  EXPECT_EQ(w[1].coef, (std::vector<double>{-0.5, 0.0, 0.5}));
  EXPECT_EQ(w[2].coef, (std::vector<double>{1.0, -2.0, 1.0}));
}

TEST(Durations, DurationModelSplitIsHtsRule) {
  // A phone as long as the means: the means. Longer or shorter: rho sigma^2 on top, summing.
  EXPECT_EQ(split_by_durations(11, {3, 5, 3}, {1, 1, 1}), (std::vector<int>{3, 5, 3}));
  EXPECT_EQ(split_by_durations(14, {3, 5, 3}, {1, 4, 1}), (std::vector<int>{4, 7, 3}));  // d = 3.5, 7, 3.5; a tie to the earlier
  std::vector<int> s = split_by_durations(4, {3, 5, 3}, {1, 4, 1});
  EXPECT_EQ(s[0] + s[1] + s[2], 4);
  for (int f : s) EXPECT_GE(f, 1);
  EXPECT_EQ(split_by_durations(2, {3, 5, 3}, {1, 1, 1}).size(), 3u);  // fewer frames than states: what fits
}

TEST(Durations, SplitKeepsTheFrameCountInProportion) {
  EXPECT_EQ(split_frames(10, {1, 1, 1, 1, 1}), (std::vector<int>{2, 2, 2, 2, 2}));
  EXPECT_EQ(split_frames(13, {1, 2, 1}), (std::vector<int>{3, 7, 3}));
  auto s = split_frames(23, {2.5, 5, 1.25, 3.3, 2});
  int sum = 0;
  for (int v : s) {
    sum += v;
    EXPECT_GE(v, 1);
  }
  EXPECT_EQ(sum, 23);
  EXPECT_EQ(split_frames(2, {1, 1, 1}), (std::vector<int>{1, 1, 0}));
}

TEST(GlobalVariance, RaisesTheTrajectoryVarianceTowardsItsMeanAndTheObjective) {
  PdfSequence p = random_pdfs(200, 2, 3, 5);
  for (int t = 0; t < 200; ++t)
    for (int m = 0; m < 2; ++m) p.mean_at(t, 0, m) = std::sin(t / 15.0 + m);
  auto w = io::default_windows();
  std::vector<double> c = mlpg(p, w);
  auto var_of = [&](int m) {
    double s = 0, q = 0;
    for (int t = 0; t < 200; ++t) s += c[t * 2 + m], q += c[t * 2 + m] * c[t * 2 + m];
    return q / 200 - (s / 200) * (s / 200);
  };
  const double v0 = var_of(0);
  GlobalVariance gv{{2 * v0, 2 * var_of(1)}, {1e-4, 1e-4}};
  GvReport r = apply_global_variance(p, w, gv, c);
  EXPECT_GT(r.objective_after[0], r.objective_before[0]);
  EXPECT_GT(var_of(0), 1.5 * v0);
}

}  // namespace
}  // namespace glossa::gen
