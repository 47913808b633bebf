// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/mixture_splitting.h"

#include <cmath>
#include <set>

#include "htk_float.h"

namespace glossa::hmm {
namespace {

// A component as HHEd holds it while it splits: float values, its split count (HHEd's hook)
struct Work {
  float weight;
  Gaussian pdf;
  float gconst;
  int splits = 0;
};

float htk_gconst(const Gaussian& g) {
  std::vector<float> v(g.var.begin(), g.var.end());
  return htk::diag_gconst(v.data(), v.size());
}

// SetGCStats: the mean and standard deviation of every Gaussian's gConst in the set, each
// shared state and named stream counted once
std::pair<double, double> gconst_stats(const ModelSet& set) {
  std::set<int> states;
  std::set<std::string> streams;
  double sum = 0, sumsq = 0;
  long count = 0;
  for (const Model& m : set.models)
    for (int s : m.states) {
      if (!states.insert(s).second) continue;
      for (const Stream& st : set.states[static_cast<std::size_t>(s)].streams) {
        if (!st.macro.empty() && !streams.insert(st.macro).second) continue;
        for (const Component& c : st.components) {
          const float x = htk_gconst(c.pdf);
          sum += x;
          sumsq += x * x;
          ++count;
        }
      }
    }
  if (count == 0) return {0.0, 0.0};
  const double mean = sum / static_cast<double>(count);
  return {mean, std::sqrt(sumsq / static_cast<double>(count) - mean * mean)};
}

// HeaviestMix
std::size_t heaviest(std::vector<Work>& w, float threshold) {
  std::size_t best = 0;
  float max = 0;
  for (std::size_t m = 0; m < w.size(); ++m) {
    float score = w[m].weight - static_cast<float>(w[m].splits);
    if (w[m].splits < 5000 && w[m].gconst < threshold) {
      score -= 5000.0f;
      w[m].splits = 5000;
    }
    if (m == 0 || score > max) max = score, best = m;
  }
  return best;
}

// SplitMix: the component at `m` and its copy, each of half the weight, moved 0.2 sigma apart
std::pair<Work, Work> split(const Work& c) {
  const float depth = 0.2f;
  Work a = c, b = c;
  a.weight = b.weight = static_cast<float>(c.weight / 2.0);
  a.splits = b.splits = c.splits + 1;
  for (Work* w : {&a, &b}) w->pdf.macro.clear(), w->pdf.mean_macro.clear();  // new Gaussians, not shared
  for (std::size_t k = 0; k < c.pdf.mean.size(); ++k) {
    const float x = static_cast<float>(std::sqrt(static_cast<double>(static_cast<float>(c.pdf.var[k]))) * depth);
    const float mu = static_cast<float>(c.pdf.mean[k]);
    a.pdf.mean[k] = mu + x;
    b.pdf.mean[k] = mu - x;
  }
  return {a, b};
}

}  // namespace

MixUpResult mix_up(ModelSet& set, const std::vector<StreamRef>& streams, int target, bool increment) {
  const auto [mean_gc, std_gc] = gconst_stats(set);
  const float threshold = static_cast<float>(mean_gc - 4.0 * std_gc);
  MixUpResult r;
  for (const StreamRef& ref : streams) {
    Stream& st = set.states[static_cast<std::size_t>(ref.state)].streams[static_cast<std::size_t>(ref.stream)];
    std::vector<Work> w;
    for (const Component& c : st.components) w.push_back({static_cast<float>(c.weight), c.pdf, htk_gconst(c.pdf)});
    const int M = static_cast<int>(w.size());
    int defunct = 0;
    for (const Work& c : w) defunct += c.weight <= kMinMix;
    const int want = increment ? M + target : target;
    // FixDefunctMix: each defunct component in turn becomes the copy of a split
    const int fix = want > M - defunct ? std::min(want - M + defunct, defunct) : 0;
    for (int n = 0; n < fix; ++n) {
      std::size_t l = 0;
      while (w[l].weight > kMinMix) ++l;
      const std::size_t m = heaviest(w, threshold);
      auto [a, b] = split(w[m]);
      w[m] = a;
      w[l] = b;
    }
    // UpMix: copies at the end
    while (static_cast<int>(w.size()) < want) {
      const std::size_t m = heaviest(w, threshold);
      auto [a, b] = split(w[m]);
      w[m] = a;
      w.push_back(b);
    }
    st.components.clear();
    for (const Work& c : w) st.components.push_back({static_cast<double>(c.weight), c.pdf});
    r.before += M;
    r.after += std::max(M, want);
    r.restored += fix;
  }
  return r;
}

}  // namespace glossa::hmm
