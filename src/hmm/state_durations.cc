// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/state_durations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "glossa/hmm/viterbi_align.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {
namespace {

// One example of a model: its states' frames added to the sums.
void add_example(DurationCounts& c, std::vector<double> frames) {
  if (c.sum.size() < frames.size()) {
    c.sum.resize(frames.size(), 0.0);
    c.sum_sq.resize(frames.size(), 0.0);
  }
  frames.resize(c.sum.size(), 0.0);
  c.examples += 1;
  for (std::size_t s = 0; s < frames.size(); ++s) {
    c.sum[s] += frames[s];
    c.sum_sq[s] += frames[s] * frames[s];
  }
}

long long frame_of(long long t, long long period) { return std::llround(static_cast<double>(t) / static_cast<double>(period)); }

}  // namespace

void add_state_durations(const io::Labels& states, long long period, DurationTable& table, const std::string& source) {
  if (period <= 0) throw Error(source, "", "the frame period must be positive");
  std::string model;
  int last_state = 0;
  std::vector<double> frames;  // of the phone being read, per state k - 2
  auto finish = [&] {
    if (model.empty()) return;
    add_example(table[model], frames);
    model.clear();
    frames.clear();
  };
  for (std::size_t i = 0; i < states.size(); ++i) {
    const io::Label& l = states[i];
    const std::string place = "label " + std::to_string(i + 1);
    const auto state = io::parse_state_name(l.name);
    if (!state) throw Error(source, place, "expected a state-level label 'model[k]', found '" + l.name + "' (hmmalign -f writes them)");
    const auto& [name, k] = *state;
    if (k < 2 || k > 1000) throw Error(source, place, "state " + std::to_string(k) + " of '" + name + "': emitting states are 2 to 1,000");
    if (!l.timed()) throw Error(source, place, "a state-level label needs its start and end times");
    const long long n = frame_of(l.end, period) - frame_of(l.start, period);
    if (n < 0) throw Error(source, place, "label ends before it starts");
    if (name != model || k <= last_state) finish();
    model = name;
    last_state = k;
    if (frames.size() < static_cast<std::size_t>(k - 1)) frames.resize(static_cast<std::size_t>(k - 1), 0.0);
    frames[k - 2] += static_cast<double>(n);
  }
  finish();
}

std::size_t add_aligned_durations(const ModelSet& set, const Utterance& u, DurationTable& table) {
  std::size_t skipped = 0;
  for (std::size_t k = 0; k < u.labels.size(); ++k) {
    if (u.models[k] < 0) continue;
    const Model& m = set.models[u.models[k]];
    auto [first, last] = u.frames_of(k);
    if (last - first < m.states.size() || last - first == 0) {
      ++skipped;
      continue;
    }
    io::ParamFile seg;
    seg.dim = u.feats.dim;
    seg.sample_period = u.feats.sample_period;
    seg.kind = u.feats.kind;
    seg.data.assign(u.feats.data.begin() + static_cast<long>(first * static_cast<std::size_t>(seg.dim)),
                    u.feats.data.begin() + static_cast<long>(last * static_cast<std::size_t>(seg.dim)));
    const Alignment a = viterbi_align(set, {{u.models[k], u.labels[k].name, false}}, seg, std::numeric_limits<double>::infinity(), u.path);
    std::vector<double> frames(m.states.size(), 0.0);
    for (const AlignedItem& it : a.items)
      for (std::size_t s = 0; s < it.states.size() && s < frames.size(); ++s)
        frames[s] += static_cast<double>(it.states[s].last - it.states[s].first);
    add_example(table[u.labels[k].name], std::move(frames));
  }
  return skipped;
}

ModelSet duration_models(const DurationTable& table, double var_floor) {
  ModelSet set;
  std::size_t dim = 0;
  for (const auto& [name, c] : table) dim = std::max(dim, c.sum.size());
  if (table.empty() || dim == 0) throw Error("no state durations to model");
  set.options.vecsize = static_cast<int>(dim);
  set.options.kind = "USER";
  Transitions t;  // one visit, shared by all: the durations are in the state's vector
  t.n = 3;
  t.a = {0, 1, 0, 0, 0, 1, 0, 0, 0};
  t.macro = "T_dur";
  set.transitions.push_back(t);
  for (const auto& [name, c] : table) {
    State state = State::of_gaussian({}, {});
    Gaussian& st = state.gaussian();
    for (std::size_t s = 0; s < dim; ++s) {
      const double sum = s < c.sum.size() ? c.sum[s] : 0.0, sq = s < c.sum_sq.size() ? c.sum_sq[s] : 0.0;
      const double mean = sum / c.examples;
      st.mean.push_back(mean);
      st.var.push_back(std::max(sq / c.examples - mean * mean, var_floor));
    }
    set.states.push_back(std::move(state));
    Model m;
    m.name = name;
    m.states = {static_cast<int>(set.states.size() - 1)};
    m.trans = 0;
    set.models.push_back(std::move(m));
  }
  return set;
}

void write_duration_stats(const std::string& path, const DurationTable& table) {
  std::string out;
  char buf[64];
  int index = 0;
  for (const auto& [name, c] : table) {
    std::snprintf(buf, sizeof buf, "%4d ", ++index);
    out += buf;
    out += "\"" + name + "\"";
    std::snprintf(buf, sizeof buf, " %4.0f %.6f\n", c.examples, c.examples);
    out += buf;
  }
  write_file(path, out);
}

}  // namespace glossa::hmm
