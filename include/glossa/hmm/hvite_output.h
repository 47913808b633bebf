// SPDX-License-Identifier: GPL-3.0-or-later
// HVite's state output probabilities (HRec's cPOutP and cSOutP over HModel's IDOutP), in the
// single precision HTK keeps: each Gaussian's gConst (the MMF's where it gave one), means and
// inverse variances as floats; a mixture's float log weights, those at or below MINMIX left
// out, log-added as HTK's LAdd does; streams added with their float weights. An MSD stream
// (HTS) counts only the components of the frame's space, a space of dimension 0 adding 0.
#pragma once

#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

class HviteOutput {
 public:
  explicit HviteOutput(const ModelSet& set);
  // log b(x) of the set's state `state` (a pool index) for a frame of vecsize floats
  double log_output(int state, const float* x) const;

 private:
  struct FloatGaussian {
    std::size_t at;  // its means and inverse variances in mean_, inv_var_
    int size;
    float gconst;
  };
  struct FloatStream {
    int first, count;  // its components in components_
    int offset, width;
    bool msd;
  };
  struct FloatState {
    int first, count;  // its streams in streams_
    bool weighted;     // HTK multiplies by the stream weights where the state has them or several streams
  };
  float gaussian(const FloatGaussian& g, const float* x) const;
  float stream(const FloatStream& s, const float* x) const;

  std::vector<float> mean_, inv_var_, log_weight_, stream_weight_;
  std::vector<FloatGaussian> gaussians_;  // one per component
  std::vector<FloatStream> streams_;
  std::vector<FloatState> states_;
};

}  // namespace glossa::hmm
