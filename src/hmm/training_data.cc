// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/training_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <unordered_map>

#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {

LabelSource::LabelSource(const std::string& mlf, const std::string& label_dir, const std::string& label_ext)
    : mlf_path_(mlf), dir_(label_dir), ext_(label_ext) {
  if (!mlf.empty()) mlf_ = io::read_mlf(mlf);
}

io::Labels LabelSource::labels_for(const std::string& feature_path, std::string& source) const {
  const std::string stem = stem_of(feature_path);
  if (!dir_.empty()) {
    std::string p = (std::filesystem::path(dir_) / (stem + "." + ext_)).string();
    if (std::filesystem::exists(p)) {
      source = p;
      return io::read_htk_labels(p);
    }
  }
  if (mlf_) {
    if (const io::Labels* l = mlf_->find(feature_path, ext_)) {
      source = mlf_path_;
      return *l;
    }
  }
  if (!mlf_ && dir_.empty()) {
    // HTK's default: the label file beside the feature file.
    std::string p = (std::filesystem::path(feature_path).parent_path() / (stem + "." + ext_)).string();
    source = p;
    return io::read_htk_labels(p);
  }
  throw Error(feature_path, "", "no labels for this file in " + (mlf_ ? mlf_path_ : dir_));
}

std::pair<std::size_t, std::size_t> Utterance::frames_of(std::size_t k) const {
  const double p = feats.sample_period;
  const io::Label& l = labels[k];
  auto first = static_cast<std::size_t>(std::llround(static_cast<double>(l.start) / p));
  auto last = static_cast<std::size_t>(std::llround(static_cast<double>(l.end) / p));
  last = std::min(last, feats.frames());
  return {std::min(first, last), last};
}

ModelList::ModelList(const ModelSet& set, const std::vector<HmmListEntry>& list) {
  // A tied list has thousands of entries: look names up once, not entry by model.
  std::unordered_map<std::string_view, int> by_name;
  for (std::size_t i = 0; i < set.models.size(); ++i) by_name.emplace(set.models[i].name, static_cast<int>(i));
  std::vector<bool> listed(set.models.size(), false);
  for (const HmmListEntry& e : list) {
    auto it = by_name.find(e.physical);
    if (it == by_name.end()) throw Error("model '" + e.physical + "' of the HMM list is not in the loaded models");
    const int i = it->second;
    index_[e.logical] = i;
    if (!listed[static_cast<std::size_t>(i)]) models_.push_back(i);
    listed[static_cast<std::size_t>(i)] = true;
  }
}

ModelList::ModelList(const ModelSet& set) {
  for (std::size_t i = 0; i < set.models.size(); ++i) {
    index_[set.models[i].name] = static_cast<int>(i);
    models_.push_back(static_cast<int>(i));
  }
}

int ModelList::find(const std::string& logical) const {
  auto it = index_.find(logical);
  return it == index_.end() ? -1 : it->second;
}

void Utterance::release_frames() {
  feats.data.clear();
  feats.data.shrink_to_fit();
}

const io::ParamFile& Utterance::frames(io::ParamFile& scratch) const {
  if (!feats.data.empty() || frame_count == 0) return feats;
  scratch = io::read_param_file(path, {order});
  if (scratch.frames() != frame_count || scratch.dim != feats.dim)
    throw Error(path, "",
                "the file changed while training: " + std::to_string(scratch.frames()) + " frames, " + std::to_string(frame_count) +
                    " when it was checked");
  return scratch;
}

void check_features(const io::ParamFile& feats, const ModelSet& set, const std::string& path) {
  const io::ParamKind models = io::ParamKind::parse(set.options.kind).without(io::qual::C).without(io::qual::K);
  const io::ParamKind data = feats.kind.without(io::qual::C).without(io::qual::K);
  if (!(data == models) || feats.dim != set.vecsize())
    throw Error(path, at_byte(feats.dim != set.vecsize() ? 8 : 10),
                "features of kind " + data.to_string() + " with " + std::to_string(feats.dim) + " values a frame, the models " +
                    models.to_string() + " with " + std::to_string(set.vecsize()));
}

Utterance load_utterance(const std::string& path, const LabelSource& labels, const ModelSet& set, const ModelList& list,
                         io::ByteOrder order) {
  Utterance u;
  u.path = path;
  u.feats = io::read_param_file(path, {order});
  u.order = order;
  u.frame_count = u.feats.frames();
  check_features(u.feats, set, path);
  if (u.feats.frames() == 0) throw Error(path, at_byte(0), "no frames");
  u.labels = labels.labels_for(path, u.label_source);
  if (u.labels.empty()) throw Error(u.label_source, "", "no labels for " + path);
  const long long end = static_cast<long long>(u.feats.frames()) * u.feats.sample_period;
  for (std::size_t k = 0; k < u.labels.size(); ++k) {
    const io::Label& l = u.labels[k];
    const std::string place = "label " + std::to_string(k + 1) + " of " + stem_of(path);
    const int m = list.find(l.name);
    if (m < 0 && !list.allows_unknown()) throw Error(u.label_source, place, "phone '" + l.name + "' is not in the HMM list");
    u.models.push_back(m);
    if (l.timed() && l.end > end + u.feats.sample_period)
      throw Error(u.label_source, place,
                  "label '" + l.name + "' ends at " + std::to_string(static_cast<double>(l.end) * 1e-7) +
                      " s, past the end of the features (" + std::to_string(static_cast<double>(end) * 1e-7) + " s)");
  }
  return u;
}

}  // namespace glossa::hmm
