// SPDX-License-Identifier: GPL-3.0-or-later
// Baum-Welch statistics for an utterance aligned to a sequence of models (HERest's embedded
// re-estimation; with a one-model sequence, HRest's isolated re-estimation).
//
// The models are joined through their non-emitting states: model q's exit leads to model
// q+1's entry in no time, and a model with a_{1,N} > 0 (a "tee" model such as sp) can be
// skipped. Probabilities are kept in logs, as HERest keeps them: a path far below a frame's
// best that later becomes the only one left (a speaker at rest gives such peaked states) is
// followed, not lost to underflow.
//
// The beam (HERest's -t) is HERest's: a backward pass keeps at each frame the run of models
// whose best state's log beta lies within `beam` of the frame's best (cut from the run's edges,
// inside what the models' shortest durations allow), and the forward pass and the statistics
// follow every path inside it. BeamKind::forward is glossa's other beam: states whose forward
// probability falls more than `beam` (at most kDeepestPath) below the frame's best are dropped:
// fast, and safe where no path that falls that far behind is later the only one left (a
// variance-floored silence in 78 dimensions breaks that). Without a beam every path is
// followed, as HERest does without -t.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/htk_param.h"

namespace glossa::hmm {

enum class BeamKind { backward, forward };

class ForwardBackward {
 public:
  explicit ForwardBackward(const ModelSet& set, BeamKind kind = BeamKind::backward);

  // The widest forward beam: far below the paths that matter on the paper's data, and it keeps
  // the work on the likely alignments rather than on every state the label sequence could reach.
  static constexpr double kDeepestPath = 2000;

  // Adds the statistics of frames [first, last) aligned to `models` (indices into the set)
  // to acc and returns the log likelihood; nullopt (acc untouched) if no path survives.
  // beam <= 0: no pruning. Throws glossa::Error if the occupancies of the frames do not sum
  // to their number (arithmetic gone wrong; acc is then not to be used).
  std::optional<double> accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last, const std::vector<int>& models,
                                   double beam, Accumulators& acc) const;
  // The same, and every occupancy it adds is also handed to `observe` (frame index in the
  // file, pooled state, occupancy): statistics of other features along the same posteriors.
  using OccupancyObserver = std::function<void(std::size_t frame, int state, double occupancy)>;
  std::optional<double> accumulate(const io::ParamFile& feats, std::size_t first, std::size_t last, const std::vector<int>& models,
                                   double beam, Accumulators& acc, const OccupancyObserver& observe) const;

  // A transition matrix in logs, with the emitting states each emitting state comes from and
  // goes to (a left-to-right model has two of each, a full matrix N-2), as CSR lists, and the
  // states the model is entered by and left from (a left-to-right model: one of each). A sum
  // over transitions runs over the ones there are: a term of log 0 adds nothing.
  struct LogTransitions {
    int n = 0;
    int shortest = 0;        // the fewest frames from entry to exit (min_duration; -1: none)
    std::vector<double> la;  // n x n, log a_ij
    std::vector<int> pred_at, pred, succ_at, succ;
    std::vector<int> entries, exiting;  // emitting states j with a_1j > 0, i with a_iN > 0
    explicit LogTransitions(const Transitions& t);
    double at(int i, int j) const { return la[static_cast<std::size_t>(i * n + j)]; }
    bool enters(int j) const { return at(0, j) > -std::numeric_limits<double>::infinity(); }
    bool exits(int i) const { return at(i, n - 1) > -std::numeric_limits<double>::infinity(); }
  };

 private:
  // A state of mixtures or streams: its Gaussians ready for many frames, stream by stream.
  struct Term {
    const double* mean;
    std::vector<double> ivar;
    double gconst, log_weight;  // log_weight -inf: at most HTK's MINMIX, no part in the sum
    int size;
  };
  struct StreamTerms {
    int first, count, offset, width;
    bool msd;
    double weight;
  };
  // log b(x) of such a state, as log_output computes it; each Gaussian's log weighted density
  // (-inf: not of the frame's space) into logs, each stream's log b into stream_logs
  double mixture_log_output(std::size_t state, const float* x, double* logs, double* stream_logs) const;
  void accumulate_mixtures(std::size_t state, const float* x, double gamma, Accumulators& acc, double* logs, double* stream_logs) const;

  const ModelSet& set_;
  BeamKind kind_;
  std::vector<LogTransitions> log_trans_;
  std::vector<double> gconst_;                // one Gaussian per state: its gconst and 1/variances
  std::vector<std::vector<double>> inv_var_;  // (empty for the others)
  std::vector<int> first_stream_;             // per state: its first in streams_, -1 for one Gaussian
  std::vector<StreamTerms> streams_;
  std::vector<Term> terms_;
  std::size_t widest_state_ = 0;  // the most Gaussians of a state
};

}  // namespace glossa::hmm
