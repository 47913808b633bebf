// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/hvite_output.h"

#include <cmath>

#include "htk_float.h"

namespace glossa::hmm {

namespace {
constexpr float kLMinMix = -11.5129254649702f;  // LMINMIX = log(MINMIX)
}  // namespace

HviteOutput::HviteOutput(const ModelSet& set) {
  const GlobalOptions& o = set.options;
  for (const State& st : set.states) {
    states_.push_back(
        {static_cast<int>(streams_.size()), static_cast<int>(st.streams.size()), !st.stream_weights.empty() || o.num_streams() > 1});
    for (std::size_t k = 0; k < st.streams.size(); ++k) {
      const int s = static_cast<int>(k);
      stream_weight_.push_back(st.stream_weights.empty() ? 1.0f : static_cast<float>(st.stream_weights[k]));
      streams_.push_back({static_cast<int>(gaussians_.size()), static_cast<int>(st.streams[k].components.size()), o.stream_offset(s),
                          o.stream_width(s), o.is_msd(s)});
      for (const Component& c : st.streams[k].components) {
        const Gaussian& g = c.pdf;
        const float w = static_cast<float>(c.weight);
        log_weight_.push_back(w <= kMinMix ? static_cast<float>(htk::kLZero) : static_cast<float>(std::log(w)));  // MixLogWeight
        gaussians_.push_back({mean_.size(), g.size(), static_cast<float>(std::isfinite(g.written_gconst) ? g.written_gconst : g.gconst())});
        for (int d = 0; d < g.size(); ++d) {
          mean_.push_back(static_cast<float>(g.mean[static_cast<std::size_t>(d)]));
          inv_var_.push_back(1.0f / static_cast<float>(g.var[static_cast<std::size_t>(d)]));
        }
      }
    }
  }
}

float HviteOutput::gaussian(const FloatGaussian& g, const float* x) const {  // IDOutP
  const float* mu = &mean_[g.at];
  const float* iv = &inv_var_[g.at];
  float sum = g.gconst;
  for (int d = 0; d < g.size; ++d) {
    const float xmm = x[d] - mu[d];
    sum += xmm * xmm * iv[d];
  }
  return static_cast<float>(-0.5 * static_cast<double>(sum));
}

float HviteOutput::stream(const FloatStream& s, const float* frame) const {  // cSOutP
  const float* x = frame + s.offset;
  if (s.count == 1 && !s.msd) return gaussian(gaussians_[static_cast<std::size_t>(s.first)], x);
  const int space = s.msd ? msd_space(x, s.width) : s.width;
  float bx = static_cast<float>(htk::kLZero);
  for (int m = s.first; m < s.first + s.count; ++m) {
    const float wt = log_weight_[static_cast<std::size_t>(m)];
    const FloatGaussian& g = gaussians_[static_cast<std::size_t>(m)];
    if (!(wt > kLMinMix) || (s.msd && g.size != space)) continue;
    const float px = g.size == 0 ? 0.0f : gaussian(g, x);
    bx = static_cast<float>(htk::log_add(bx, wt + px));
  }
  return bx;
}

double HviteOutput::log_output(int state, const float* x) const {  // cPOutP
  const FloatState& st = states_[static_cast<std::size_t>(state)];
  if (!st.weighted) return stream(streams_[static_cast<std::size_t>(st.first)], x);
  float outp = 0.0f;
  for (int s = st.first; s < st.first + st.count; ++s)
    outp += stream_weight_[static_cast<std::size_t>(s)] * stream(streams_[static_cast<std::size_t>(s)], x);
  return outp;
}

}  // namespace glossa::hmm
