// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/model_system.h"

#include "glossa/gen/mlpg.h"
#include "glossa/hmm/mmf.h"
#include "glossa/util/error.h"

namespace glossa::gen {

ModelSystem::ModelSystem(const SystemFiles& f) {
  if (f.mmfs.empty()) throw Error("a model system needs at least one MMF");
  source_ = f.mmfs.front();
  set_ = hmm::read_mmfs(f.mmfs);
  set_.require_single_gaussian("generation");
  if (!f.list.empty()) list_ = hmm::read_hmm_list(f.list);
  if (!f.trees.empty()) trees_ = tree::read_trees(f.trees);
  for (const auto& w : f.windows) windows_.push_back(io::read_window(w));
  if (windows_.empty()) windows_ = io::default_windows();
  // The models' kind says how many blocks a frame has when it names _D and _A (USER_D_A: 3).
  const io::ParamKind kind = io::ParamKind::parse(set_.options.kind);
  const int w = static_cast<int>(windows_.size());
  if ((kind.has(io::qual::D) || kind.has(io::qual::A)) && w != kind.blocks())
    throw Error(source_, "",
                "models of kind " + kind.to_string() + " have " + std::to_string(kind.blocks()) + " blocks a frame, but " +
                    std::to_string(w) + " windows were given");
  if (set_.vecsize() % w != 0)
    throw Error(source_, "",
                "vector size " + std::to_string(set_.vecsize()) + " is not a multiple of the " + std::to_string(w) + " windows");
  resolver_ = std::make_unique<ModelResolver>(set_, f.list.empty() ? nullptr : &list_, f.trees.empty() ? nullptr : &trees_);
  if ((!f.dur_tree.empty() || !f.dur_list.empty()) && f.dur_mmf.empty())
    throw Error("duration trees or a duration list go with duration models (an MMF)");
  if (!f.dur_mmf.empty()) {
    dur_set_ = hmm::read_mmfs({f.dur_mmf});
    dur_set_.require_single_gaussian("generation's duration models");
    if (!f.dur_list.empty()) dur_list_ = hmm::read_hmm_list(f.dur_list);
    if (!f.dur_tree.empty()) dur_trees_ = tree::read_trees(f.dur_tree);
    dur_resolver_ =
        std::make_unique<ModelResolver>(dur_set_, f.dur_list.empty() ? nullptr : &dur_list_, f.dur_tree.empty() ? nullptr : &dur_trees_);
  }
  if (!f.gv.empty()) {
    gv_ = read_global_variance(f.gv);
    has_gv_ = true;
  }
  if (!f.joint.empty()) joint_ = hmm::JointConditioner(hmm::read_joint(f.joint, set_));
}

namespace {

// Each frame's Gaussian conditioned on its acoustic frame (mlpg applies HTS's edge rule after).
void condition_on_acoustics(PdfSequence& pdfs, const std::vector<StateSpan>& spans, const hmm::ModelSet& set,
                            const hmm::JointConditioner& joint, const io::ParamFile& acoustic, const std::string& source) {
  if (acoustic.dim != joint.acoustic_dim || acoustic.kind.to_string() != joint.acoustic_kind)
    throw Error(source, "",
                "the acoustic features are " + acoustic.kind.to_string() + " with " + std::to_string(acoustic.dim) +
                    " values a frame; the joint model wants " + joint.acoustic_kind + " with " + std::to_string(joint.acoustic_dim));
  const std::size_t D = pdfs.width();
  std::vector<double> mean(D), var(D);
  std::size_t t = 0;
  for (const StateSpan& s : spans)
    for (int i = 0; i < s.frames; ++i, ++t) {
      if (t >= acoustic.frames()) return;
      joint.condition(s.pool, set.states[static_cast<std::size_t>(s.pool)], acoustic.frame(t), mean.data(), var.data());
      double* m = &pdfs.mean[t * D];
      double* p = &pdfs.precision[t * D];
      for (std::size_t d = 0; d < D; ++d) {
        m[d] = mean[d];
        p[d] = 1.0 / var[d];
      }
    }
}

}  // namespace

Trajectory ModelSystem::generate(const io::Labels& labels, const std::string& source, const GenerateOptions& o) const {
  if (labels.empty()) throw Error(source, "", "no labels");
  DurationModels durations;
  if (dur_resolver_ && !o.proportional) durations = {&dur_set_, dur_resolver_.get(), o.rate};
  Trajectory tr;
  tr.spans = assign_states(labels, *resolver_, set_, o.period, source, durations);
  PdfSequence pdfs = pdfs_of(tr.spans, set_, static_cast<int>(windows_.size()));
  if (pdfs.frames == 0) throw Error(source, "", "the labels last no frames");
  if (has_joint() != (o.acoustic != nullptr))
    throw Error(source, "", has_joint() ? "a joint model needs the utterance's acoustic features" : "acoustic features need a joint model");
  if (o.acoustic) condition_on_acoustics(pdfs, tr.spans, set_, joint_, *o.acoustic, source);
  tr.values = mlpg(pdfs, windows_);
  if (has_gv_ && o.global_variance) apply_global_variance(pdfs, windows_, gv_, tr.values, o.gv_iterations);
  tr.static_dim = pdfs.static_dim;
  tr.kind = io::ParamKind::parse(set_.options.kind).without(io::qual::D).without(io::qual::A);
  return tr;
}

io::Labels state_labels(const io::Labels& labels, const std::vector<StateSpan>& spans, long long period) {
  io::Labels st;
  long long t = 0;
  for (const auto& s : spans) {
    const std::string name = labels.at(s.label).name + "[" + std::to_string(s.state) + "]";
    io::Label l{t * period, (t + s.frames) * period, name, std::nullopt, {}};
    if (s.state == 2) l.aux.push_back({labels[s.label].name, std::nullopt});
    st.push_back(std::move(l));
    t += s.frames;
  }
  return st;
}

}  // namespace glossa::gen
