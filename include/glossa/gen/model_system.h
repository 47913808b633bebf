// SPDX-License-Identifier: GPL-3.0-or-later
// A trained system, ready to generate: the models, how a label finds its model (by name, a
// tied list, or decision trees), the windows, and optionally state-duration models and a
// global variance. generate() is what `mlpg -H` does: labels -> state spans -> pdfs -> the
// maximum-likelihood static trajectory (eq. 4).
//
//   gen::ModelSystem sys({.mmfs = {"tied/hmmdefs"}, .trees = "tied/trees"});
//   gen::Trajectory tr = sys.generate(tree::expand_triphones(io::read_htk_labels("utt.lab"), {}), "utt.lab");
//   // tr.values: tr.frames() x tr.static_dim, mm
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glossa/gen/global_variance.h"
#include "glossa/gen/model_sequence.h"
#include "glossa/hmm/joint_model.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/label.h"
#include "glossa/io/param_kind.h"
#include "glossa/io/window.h"
#include "glossa/tree/decision_tree.h"

namespace glossa::gen {

// Where a system's parts are. Empty strings are parts it does not have.
struct SystemFiles {
  std::vector<std::string> mmfs;            // one or more MMFs (at least one)
  std::string list, trees;                  // tied HMM list; decision trees (HHEd's ST format)
  std::vector<std::string> windows;         // HTS window files, static first (none: eq. 1-2)
  std::string dur_mmf, dur_list, dur_tree;  // state-duration models (hmmdur) and how to find them
  std::string gv;                           // global variance pdf
  std::string joint;                        // acoustic side of joint Gaussians (hmmjoint)
};

struct GenerateOptions {
  long long period = 50000;     // frame period, 100 ns: label times to frames
  bool proportional = false;    // share timed phones by 1/(1 - a_ii) even with duration models
  double rate = 1.0;            // speaking rate of untimed phones with duration models (hts_engine's -r)
  bool global_variance = true;  // apply the system's GV when it has one
  int gv_iterations = 20;
  // With a joint model: the utterance's frame-synchronous acoustic features; each frame's
  // state Gaussian is conditioned on its acoustic frame (frames beyond them stay as they are).
  const io::ParamFile* acoustic = nullptr;
};

struct Trajectory {
  std::vector<double> values;  // frames x static_dim
  int static_dim = 0;
  io::ParamKind kind;            // the models' kind without _D and _A (USER for eq. 1-2 features)
  std::vector<StateSpan> spans;  // the state durations used, in label order
  std::size_t frames() const { return static_dim ? values.size() / static_cast<std::size_t>(static_dim) : 0; }
};

class ModelSystem {
 public:
  // Throws glossa::Error naming the file that is bad, or the MMF when the parts disagree
  // (windows against the models' kind or vector size).
  explicit ModelSystem(const SystemFiles& files);
  ModelSystem(const ModelSystem&) = delete;  // the resolvers point into the members
  ModelSystem& operator=(const ModelSystem&) = delete;

  // `labels` name the models (already expanded to the trees' contexts); `source` names them in
  // errors. Throws glossa::Error for a label no model serves or labels that last no frames.
  Trajectory generate(const io::Labels& labels, const std::string& source, const GenerateOptions& options = {}) const;

  const hmm::ModelSet& models() const { return set_; }
  const std::vector<io::Window>& windows() const { return windows_; }
  bool has_durations() const { return dur_resolver_ != nullptr; }
  bool has_global_variance() const { return has_gv_; }
  bool has_joint() const { return !joint_.parts.empty(); }

 private:
  hmm::ModelSet set_, dur_set_;
  std::vector<hmm::HmmListEntry> list_, dur_list_;
  tree::TreeSet trees_, dur_trees_;
  std::vector<io::Window> windows_;
  GlobalVariance gv_;
  hmm::JointConditioner joint_;
  bool has_gv_ = false;
  std::unique_ptr<ModelResolver> resolver_, dur_resolver_;
  std::string source_;  // the first MMF, for errors
};

// The spans as HSMMAlign-style state labels: "name[k]" per state, the phone's name beside its
// first state (what `mlpg --state-labels` writes and a state-level label reads back).
io::Labels state_labels(const io::Labels& labels, const std::vector<StateSpan>& spans, long long period);

}  // namespace glossa::gen
