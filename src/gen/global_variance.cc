// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/global_variance.h"

#include <cmath>

#include "glossa/hmm/mmf.h"
#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::gen {

GlobalVariance read_global_variance(const std::string& path) {
  std::string text = read_file(path);
  GlobalVariance g;
  if (text.find("~h") != std::string::npos || text.find("<BEGINHMM>") != std::string::npos || text.find("~o") != std::string::npos) {
    hmm::ModelSet set;
    hmm::parse_mmf(text, path, set);
    if (set.models.size() != 1 || set.models[0].states.size() != 1)
      throw Error(path, "", "a global variance MMF holds one model with one emitting state");
    const hmm::Gaussian& s = set.states[set.models[0].states[0]].gaussian();
    g.mean = s.mean;
    g.var = s.var;
    return g;
  }
  io::TextLines lines(text, path);
  while (lines.next()) {
    const char* expected = "expected 'mean variance' of the utterance variance, both positive";
    if (lines.size() != 2) lines.fail(expected);
    const auto m = parse_double(lines[0]), v = parse_double(lines[1]);
    if (!m || !v || !(*m > 0) || !(*v > 0)) lines.fail(expected);
    g.mean.push_back(*m);
    g.var.push_back(*v);
  }
  if (g.mean.empty()) throw Error(path, "", "no global variance in the file");
  return g;
}

namespace {

// Per dimension m: W c for every window row, and the ML objective pieces.
struct Dim {
  const PdfSequence& p;
  const std::vector<io::Window>& w;
  int m;

  // -1/2 (Wc - mu)' U^-1 (Wc - mu) over kept rows, and its gradient W' U^-1 (mu - Wc).
  double ml(const std::vector<double>& c, std::vector<double>* grad) const {
    const int T = p.frames;
    double obj = 0;
    if (grad) grad->assign(static_cast<std::size_t>(T), 0.0);
    for (int k = 0; k < p.windows; ++k) {
      const auto& coef = w[k].coef;
      const int h = w[k].half(), n = static_cast<int>(coef.size());
      for (int t = 0; t < T; ++t) {
        bool inside = true;
        double o = 0;
        for (int j = 0; j < n; ++j) {
          const int s = t + j - h;
          if (coef[j] == 0) continue;
          if (s < 0 || s >= T) {
            inside = false;
            break;
          }
          o += coef[j] * c[s];
        }
        if (!inside && k > 0) continue;  // HTS's edge rule, as in mlpg()
        const std::size_t e = static_cast<std::size_t>(t) * p.width() + static_cast<std::size_t>(k * p.static_dim + m);
        const double prec = p.precision[e], d = p.mean[e] - o;
        obj -= 0.5 * prec * d * d;
        if (grad)
          for (int j = 0; j < n; ++j) {
            const int s = t + j - h;
            if (s >= 0 && s < T) (*grad)[s] += coef[j] * prec * d;
          }
      }
    }
    return obj;
  }
};

void moments(const std::vector<double>& c, double& mean, double& var) {
  mean = 0;
  for (double x : c) mean += x;
  mean /= static_cast<double>(c.size());
  var = 0;
  for (double x : c) var += (x - mean) * (x - mean);
  var /= static_cast<double>(c.size());
}

}  // namespace

GvReport apply_global_variance(const PdfSequence& p, const std::vector<io::Window>& windows, const GlobalVariance& gv,
                               std::vector<double>& c, int iterations) {
  if (static_cast<int>(gv.mean.size()) != p.static_dim)
    throw Error("global variance has " + std::to_string(gv.mean.size()) + " dimensions, the trajectory " + std::to_string(p.static_dim));
  GvReport r;
  const int T = p.frames, M = p.static_dim;
  if (T < 2) return r;
  const double w = 1.0 / (static_cast<double>(p.windows) * T);
  for (int m = 0; m < M; ++m) {
    Dim dim{p, windows, m};
    std::vector<double> x(static_cast<std::size_t>(T));
    for (int t = 0; t < T; ++t) x[t] = c[static_cast<std::size_t>(t) * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)];
    const double gm = gv.mean[m], gvv = gv.var[m];
    auto objective = [&](const std::vector<double>& y) {
      double mu, v;
      moments(y, mu, v);
      return w * dim.ml(y, nullptr) - 0.5 * (v - gm) * (v - gm) / gvv;
    };
    r.objective_before.push_back(objective(x));
    // Start from the ML trajectory scaled to the GV mean.
    double mu, v;
    moments(x, mu, v);
    std::vector<double> y = x;
    if (v > 0)
      for (double& e : y) e = mu + std::sqrt(gm / v) * (e - mu);
    if (objective(y) < objective(x)) y = x;
    double best = objective(y), step = 1.0;
    std::vector<double> grad, trial(static_cast<std::size_t>(T));
    for (int it = 0; it < iterations; ++it) {
      moments(y, mu, v);
      dim.ml(y, &grad);
      for (int t = 0; t < T; ++t) {
        const double dev = y[t] - mu;
        grad[t] = w * grad[t] - (v - gm) / gvv * 2.0 * dev / T;
      }
      // Precondition by the diagonal of the ML term's curvature.
      bool improved = false;
      for (int tries = 0; tries < 12 && !improved; ++tries) {
        for (int t = 0; t < T; ++t) {
          double h = 0;
          for (int k = 0; k < p.windows; ++k)
            for (double cf : windows[k].coef)
              h += cf * cf * p.precision[static_cast<std::size_t>(t) * p.width() + static_cast<std::size_t>(k * M + m)];
          h = w * h + 2.0 / (T * gvv) * std::abs(v - gm) + 1e-12;
          trial[t] = y[t] + step * grad[t] / h;
        }
        const double f = objective(trial);
        if (f > best) {
          best = f;
          y.swap(trial);
          step *= 1.2;
          improved = true;
        } else {
          step *= 0.5;
        }
      }
      if (!improved) break;
    }
    r.objective_after.push_back(best);
    for (int t = 0; t < T; ++t) c[static_cast<std::size_t>(t) * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)] = y[t];
  }
  return r;
}

}  // namespace glossa::gen
