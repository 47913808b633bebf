// SPDX-License-Identifier: GPL-3.0-or-later
// Training data for HMMs: feature files from a script file, labels from an MLF (-I) or a
// label folder (-L, -X), checked against the model set before any statistics are gathered.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/io/byte_order.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/label.h"
#include "glossa/io/mlf.h"

namespace glossa::hmm {

// Where the labels of a feature file are.
class LabelSource {
 public:
  LabelSource(const std::string& mlf, const std::string& label_dir, const std::string& label_ext);
  // The labels of a feature file and the name to blame for them. Throws glossa::Error.
  io::Labels labels_for(const std::string& feature_path, std::string& source) const;

 private:
  std::optional<io::Mlf> mlf_;
  std::string mlf_path_, dir_, ext_;
};

struct Utterance {
  std::string path;          // the feature file
  std::string label_source;  // the MLF or label file, for messages
  io::ParamFile feats;
  io::Labels labels;
  std::vector<int> models;  // model index of each label, in order
  io::ByteOrder order = io::ByteOrder::big;
  std::size_t frame_count = 0;  // the file's frames, also after release_frames()

  // Frames of label k: [first, last) by HTK's rounding of 100 ns times to frames.
  std::pair<std::size_t, std::size_t> frames_of(std::size_t k) const;
  // Drops the frames (the checks are done): embedded training reads each file again when it
  // comes to it, as HERest does, so a corpus is never held in memory whole.
  void release_frames();
  // The frames: `feats`, or the file read again into `scratch` (and checked to be the same size).
  const io::ParamFile& frames(io::ParamFile& scratch) const;
};

// The models training may use, by the names labels give them: an HMM list maps logical
// names to physical models ("a-b+c a-b+c_tied"); without a list every model of the set.
class ModelList {
 public:
  ModelList(const ModelSet& set, const std::vector<HmmListEntry>& list);  // throws if a model is missing
  explicit ModelList(const ModelSet& set);
  // Labels naming other models are let through (index -1): HInit's -l looks at one phone.
  ModelList& allow_unknown() {
    allow_unknown_ = true;
    return *this;
  }
  bool allows_unknown() const { return allow_unknown_; }
  // Model index for a label name, or -1.
  int find(const std::string& logical) const;
  // Physical models in list order, each once.
  const std::vector<int>& models() const { return models_; }

 private:
  std::map<std::string, int> index_;
  std::vector<int> models_;
  bool allow_unknown_ = false;
};

// HERest's CheckData: the features' parameter kind (storage qualifiers _C and _K aside) and
// vector size must be the models'. Throws glossa::Error naming the file and both kinds.
void check_features(const io::ParamFile& feats, const ModelSet& set, const std::string& path);

// Loads and checks one utterance: kind and vector size against the set's (check_features), every label a model of the
// list, no label past the end of the features (one frame of slack). Throws glossa::Error.
Utterance load_utterance(const std::string& path, const LabelSource& labels, const ModelSet& set, const ModelList& list,
                         io::ByteOrder order);

}  // namespace glossa::hmm
