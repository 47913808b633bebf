// SPDX-License-Identifier: GPL-3.0-or-later
// The acoustic side of a joint acoustic-articulatory Gaussian per state: with the articulatory
// model's mean mu_x and diagonal variance (the MMF), each state also holds the mean mu_y and
// full covariance S_yy of the acoustic frames (MFCCs) it emits and their cross-covariance S_xy
// with the articulatory features. Conditioned on an acoustic frame y, the state's articulatory
// Gaussian is
//
//   mean  mu_x + G (y - mu_y),   variance  var_x - diag(G S_yx),   G = S_xy S_yy^-1
//
// (Ling, Richmond, Yamagishi 2010: the articulatory mean a linear function of the acoustics).
// With S_xy = 0 it is the articulatory state unchanged. The statistics are gathered along the
// articulatory models' forward-backward occupancies (the same E-step as hmmrest's) on
// frame-synchronous features.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/forward_backward.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/htk_param.h"

namespace glossa::hmm {

struct JointState {
  double occupancy = 0;               // 0: no acoustic side (the state is used unconditioned)
  std::vector<double> acoustic_mean;  // A
  std::vector<double> acoustic_cov;   // A x A, row-major (ridge included)
  std::vector<double> cross_cov;      // D x A, row-major: Cov(x_d, y_a)
};

struct JointModel {
  int dim = 0, acoustic_dim = 0;
  std::string acoustic_kind;       // e.g. MFCC_0_D_A
  std::vector<JointState> states;  // parallel to ModelSet::states
};

// Occupancy-weighted sums per pooled state: of x, y, x y^T and y y^T.
struct JointAccumulators {
  int dim = 0, acoustic_dim = 0;
  std::string acoustic_kind;
  std::vector<double> occ, sx, sy, sxy, syy;
  JointAccumulators(const ModelSet& set, int acoustic_dim, std::string acoustic_kind);
  void add(const float* x, const float* y, int state, double occupancy);
};

// Adds one utterance: `feats` (the models' features, labelled by `models`) and `acoustic`, its
// frame-synchronous acoustic features (frames past the shorter of the two are left out).
// Returns the log likelihood, or nullopt if no path survives (nothing added).
// fb must be over `set`.
std::optional<double> accumulate_joint(const ModelSet& set, const ForwardBackward& fb, const io::ParamFile& feats,
                                       const std::vector<int>& models, const io::ParamFile& acoustic, double beam, JointAccumulators& acc);

// Means and covariances from the sums; a state seen for less than min_occupancy frames gets no
// acoustic side. ridge adds ridge * its variance to each diagonal element of S_yy (shrinkage
// for states seen a few hundred times in 39 dimensions).
JointModel estimate_joint(const JointAccumulators& acc, double ridge, double min_occupancy);

// Text file, HTK-like tags (docs/formats/joint.md); states named as the MMF names them: the ~s
// macro, else "model[k]". Throws glossa::Error naming the file and line.
void write_joint(const std::string& path, const ModelSet& set, const JointModel& model);
JointModel read_joint(const std::string& path, const ModelSet& set);

// The conditional Gaussian's parts, precomputed per state: G (D x A) and diag(G S_yx).
struct JointConditioner {
  struct Part {
    std::vector<double> mu_y, gain, reduction;
  };
  std::vector<Part> parts;  // parallel to ModelSet::states; empty gain: unconditioned
  int dim = 0, acoustic_dim = 0;
  std::string acoustic_kind;
  explicit JointConditioner(const JointModel& model);
  JointConditioner() = default;
  // The state's conditional mean and variance given acoustic frame y (variance floored at a
  // tenth of var_x: S_yy is estimated, and a variance must stay positive).
  void condition(int state, const State& articulatory, const float* y, double* mean, double* var) const;
};

}  // namespace glossa::hmm
