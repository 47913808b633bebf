// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/model_sequence.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "glossa/tree/context.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::gen {

ModelResolver::ModelResolver(const hmm::ModelSet& set, const std::vector<hmm::HmmListEntry>* list, const tree::TreeSet* trees)
    : set_(set), list_(list), trees_(trees) {}

ModelResolver::Resolved ModelResolver::resolve(const std::string& name) const {
  auto from_model = [](const hmm::Model& m) { return Resolved{m.states, m.trans}; };
  if (const hmm::Model* m = set_.find(name)) return from_model(*m);
  if (list_)
    for (const auto& e : *list_)
      if (e.logical == name) {
        if (const hmm::Model* m = set_.find(e.physical)) return from_model(*m);
        throw Error("the HMM list maps '" + name + "' to '" + e.physical + "', which the models lack");
      }
  if (trees_) {
    const std::string centre = tree::centre_phone(name);
    const hmm::Model* like = nullptr;
    for (const hmm::Model& m : set_.models)
      if (tree::centre_phone(m.name) == centre) {
        like = &m;
        break;
      }
    if (like) {
      Resolved r{{}, like->trans};
      for (int s = 2; s < like->num_states(); ++s) {
        const std::string* leaf = trees_->leaf_for(name, s);
        const int pool = leaf ? set_.state_macro(*leaf) : -1;
        if (pool < 0)
          throw Error("no model '" + name + "', and the trees " +
                      (leaf ? "lead state " + std::to_string(s) + " to ~s \"" + *leaf + "\", which the models lack"
                            : "do not cover its state " + std::to_string(s)));
        r.states.push_back(pool);
      }
      return r;
    }
  }
  throw Error("no model '" + name + "'" + (list_ ? " in the models or the HMM list" : " in the models") +
              (trees_ ? ", and no model with its centre phone for the trees" : ""));
}

std::vector<double> expected_durations(const hmm::Transitions& t) {
  std::vector<double> d;
  for (int i = 1; i < t.n - 1; ++i) {
    const double stay = t.at(i, i);
    d.push_back(stay < 1.0 ? 1.0 / (1.0 - stay) : 1e6);
  }
  return d;
}

std::vector<int> split_frames(int frames, const std::vector<double>& weights) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> out(weights.size(), 0);
  if (n == 0 || frames <= 0) return out;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<std::pair<double, int>> rem;
  int given = 0;
  for (int i = 0; i < n; ++i) {
    const double share = total > 0 ? frames * weights[i] / total : static_cast<double>(frames) / n;
    const int whole = static_cast<int>(std::floor(share));
    out[i] = whole;
    given += whole;
    rem.emplace_back(share - whole, -i);  // ties go to the earlier state
  }
  std::sort(rem.begin(), rem.end(), std::greater<>());
  for (int k = 0; k < frames - given; ++k) out[-rem[k].second] += 1;
  // A left-to-right model without skips visits every state: give each at least one frame,
  // taken from the longest, when the phone is long enough.
  if (frames >= n)
    for (int i = 0; i < n; ++i)
      while (out[i] == 0) {
        auto longest = std::max_element(out.begin(), out.end());
        --*longest;
        ++out[i];
      }
  return out;
}

int hts_default_durations(std::span<const double> mean, int* out) {
  int sum = 0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const double t = mean[i] + 0.5;
    out[i] = t < 1.0 ? 1 : static_cast<int>(t);
    sum += out[i];
  }
  return sum;
}

int hts_specified_durations(std::span<const double> mean, std::span<const double> var, double frame_length, int* out) {
  const int n = static_cast<int>(mean.size());
  const int target = frame_length + 0.5 < 1.0 ? 1 : static_cast<int>(frame_length + 0.5);
  if (target <= n) {
    for (int i = 0; i < n; ++i) out[i] = 1;
    return n;
  }
  const double sum_mean = std::accumulate(mean.begin(), mean.end(), 0.0), sum_var = std::accumulate(var.begin(), var.end(), 0.0);
  const double rho = (target - sum_mean) / sum_var;
  int sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = mean[i] + rho * var[i] + 0.5;
    out[i] = t < 1.0 ? 1 : static_cast<int>(t);
    sum += out[i];
  }
  while (sum != target) {
    const int step = target > sum ? 1 : -1;
    int best = -1;
    double nearest = 0;
    for (int i = 0; i < n; ++i) {
      if (step < 0 && out[i] <= 1) continue;
      const double d = std::fabs(rho - (out[i] + step - mean[i]) / var[i]);
      if (best < 0 || nearest > d) {
        best = i;
        nearest = d;
      }
    }
    out[best] += step;
    sum += step;
  }
  return target;
}

namespace {

int frames_of(long long start, long long end, long long period) {
  return static_cast<int>(std::llround(static_cast<double>(end) / static_cast<double>(period)) -
                          std::llround(static_cast<double>(start) / static_cast<double>(period)));
}

}  // namespace

std::vector<StateSpan> assign_states(const io::Labels& labels, const ModelResolver& resolver, const hmm::ModelSet& set, long long period,
                                     const std::string& source, const DurationModels& durations) {
  std::vector<StateSpan> out;
  // States with duration models get their frames after the loop, as hts_engine gives them:
  // per label, its states' means and variances and (timed) its end in frames.
  std::vector<double> dur_mean, dur_var;
  std::vector<std::size_t> dur_span;                 // the span of each of those states
  std::vector<std::pair<std::size_t, double>> ends;  // (states so far, end frame) per timed label
  const bool state_level = !labels.empty() && std::all_of(labels.begin(), labels.end(),
                                                          [](const io::Label& l) { return io::parse_state_name(l.name) && l.timed(); });
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const io::Label& l = labels[k];
    const std::string place = "label " + std::to_string(k + 1);
    const auto named = state_level ? io::parse_state_name(l.name) : std::nullopt;
    const std::string name = named ? named->model : l.name;
    const int state = named ? named->state : -1;
    ModelResolver::Resolved r;
    try {
      r = resolver.resolve(state_level ? name : l.name);
    } catch (const Error& e) {
      throw Error(source, place, e.what());
    }
    const hmm::Transitions& tr = set.transitions[r.trans];
    if (state_level) {
      if (state < 2 || state > static_cast<int>(r.states.size()) + 1)
        throw Error(source, place, "model '" + name + "' has no state " + std::to_string(state));
      out.push_back({k, state, r.states[state - 2], frames_of(l.start, l.end, period)});
      continue;
    }
    const std::vector<double> expected = expected_durations(tr);
    std::vector<int> split;
    if (durations.set) {
      ModelResolver::Resolved d;
      try {
        d = durations.resolver->resolve(l.name);
      } catch (const Error& e) {
        throw Error(source, place, std::string("duration models: ") + e.what());
      }
      const hmm::Gaussian& ds = durations.set->states[d.states.front()].gaussian();
      if (ds.mean.size() != r.states.size())
        throw Error(source, place,
                    "the duration model of '" + l.name + "' has " + std::to_string(ds.mean.size()) + " state durations, the model " +
                        std::to_string(r.states.size()) + " states");
      for (std::size_t s = 0; s < r.states.size(); ++s) {
        if (!(ds.var[s] > 0)) throw Error(source, place, "the duration model of '" + l.name + "' has a variance that is not positive");
        dur_mean.push_back(ds.mean[s]);
        dur_var.push_back(ds.var[s]);
        dur_span.push_back(out.size() + s);
      }
      // As hts_engine reads labels: an untimed label just before a timed one ends where that
      // one starts (so it is a phone of no length there, one frame a state).
      const bool next_timed = k + 1 < labels.size() && labels[k + 1].timed();
      if (l.timed()) {
        if (l.end < l.start) throw Error(source, place, "label ends before it starts");
        ends.emplace_back(dur_mean.size(), static_cast<double>(l.end) / static_cast<double>(period));
      } else if (next_timed) {
        ends.emplace_back(dur_mean.size(), static_cast<double>(labels[k + 1].start) / static_cast<double>(period));
      }
      split.assign(r.states.size(), 0);
    } else if (l.timed()) {
      const int frames = frames_of(l.start, l.end, period);
      if (frames < 0) throw Error(source, place, "label ends before it starts");
      split = split_frames(frames, expected);
    } else if (tr.at(0, tr.n - 1) >= 0.5) {
      split.assign(expected.size(), 0);  // a tee model (sp) more likely skipped than visited: skipped
    } else {
      for (double d : expected) split.push_back(std::max(1, static_cast<int>(std::lround(d))));
    }
    for (std::size_t s = 0; s < r.states.size(); ++s) out.push_back({k, static_cast<int>(s) + 2, r.states[s], split[s]});
  }
  if (!dur_mean.empty()) {
    std::vector<int> frames(dur_mean.size());
    const std::span<const double> means(dur_mean), vars(dur_var);
    if (ends.empty()) {  // synthesis from text: the means, or the sentence at another rate
      if (!(durations.rate > 0)) throw Error(source, "", "the speaking rate must be positive");
      if (durations.rate == 1.0) {
        hts_default_durations(dur_mean, frames.data());
      } else {
        const double total = std::accumulate(dur_mean.begin(), dur_mean.end(), 0.0);
        hts_specified_durations(dur_mean, dur_var, total / durations.rate, frames.data());
      }
    } else {  // phone alignment: each timed label ends its span, untimed ones before it join it
      const io::Label& first = labels.front();
      double next_time = first.timed() ? std::round(static_cast<double>(first.start) / static_cast<double>(period)) : 0.0;
      std::size_t next_state = 0;
      for (const auto& [upto, end] : ends) {
        next_time += hts_specified_durations(means.subspan(next_state, upto - next_state), vars.subspan(next_state, upto - next_state),
                                             end - next_time, &frames[next_state]);
        next_state = upto;
      }
      if (next_state < dur_mean.size()) hts_default_durations(means.subspan(next_state), &frames[next_state]);
    }
    for (std::size_t i = 0; i < frames.size(); ++i) out[dur_span[i]].frames = frames[i];
  }
  return out;
}

PdfSequence pdfs_of(const std::vector<StateSpan>& spans, const hmm::ModelSet& set, int windows) {
  const int D = set.vecsize();
  if (windows <= 0 || D % windows != 0)
    throw Error("models of vector size " + std::to_string(D) + " do not split into " + std::to_string(windows) + " windows");
  PdfSequence p;
  p.windows = windows;
  p.static_dim = D / windows;
  for (const StateSpan& s : spans) p.frames += s.frames;
  p.mean.reserve(static_cast<std::size_t>(p.frames) * static_cast<std::size_t>(D));
  p.precision.reserve(p.mean.capacity());
  for (const StateSpan& s : spans) {
    const hmm::Gaussian& st = set.states[s.pool].gaussian();
    for (int f = 0; f < s.frames; ++f)
      for (int d = 0; d < D; ++d) {
        p.mean.push_back(st.mean[d]);
        p.precision.push_back(1.0 / st.var[d]);
      }
  }
  return p;
}

}  // namespace glossa::gen
