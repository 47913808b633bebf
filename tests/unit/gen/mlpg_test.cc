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

TEST(Durations, DurationModelsAreSharedAsHtsEngineDoes) {
  auto specified = [](double frames, std::vector<double> m, std::vector<double> v) {
    std::vector<int> d(m.size());
    const int given = hts_specified_durations(m, v, frames, d.data());
    d.push_back(given);
    return d;
  };
  // A phone as long as the means: the means. Longer: rho = 0.5, d = 4, 7.5, 4 rounded to 4, 7,
  // 4 (15), and the frame taken where (d - 1 - mu) / sigma^2 is nearest rho: the middle state.
  EXPECT_EQ(specified(11, {3, 5, 3}, {1, 1, 1}), (std::vector<int>{3, 5, 3, 11}));
  EXPECT_EQ(specified(14, {3, 5, 3}, {1, 4, 1}), (std::vector<int>{4, 6, 4, 14}));
  // Shorter: rho = -7/6, d = 2, 1 (floored), 2; one frame too many, taken from the first of the
  // two equally near.
  EXPECT_EQ(specified(4, {3, 5, 3}, {1, 4, 1}), (std::vector<int>{1, 1, 2, 4}));
  // Fewer frames than states: one each, and the span is as long as its states.
  EXPECT_EQ(specified(2, {3, 5, 3}, {1, 1, 1}), (std::vector<int>{1, 1, 1, 3}));
  EXPECT_EQ(specified(13.6, {3, 5, 3}, {1, 1, 1})[3], 14);  // the span is rounded first
  std::vector<int> d(3);
  const std::vector<double> means{2.4, 2.5, 0.3};
  EXPECT_EQ(hts_default_durations(means, d.data()), 6);
  EXPECT_EQ(d, (std::vector<int>{2, 3, 1}));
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
