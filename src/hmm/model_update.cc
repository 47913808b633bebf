// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/model_update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glossa::hmm {

namespace {

// FloorMixes: weights at or below the floor are raised to it, the others scaled to sum to one
void floor_weights(Stream& st, double floor) {
  double sum = 0, fsum = 0;
  for (Component& c : st.components) {
    if (c.weight > floor) {
      sum += c.weight;
    } else {
      fsum += floor;
      c.weight = floor;
    }
  }
  if (fsum == 0 || sum == 0 || fsum > 1) return;  // HERest stops on the last two; glossa's -w is checked before
  const double scale = (1.0 - fsum) / sum;
  for (Component& c : st.components)
    if (c.weight > floor) c.weight *= scale;
}

// A state of mixtures or streams: HERest's UpdateWeights, then each Gaussian of weight above
// MINMIX (UpdateVars, UpdateMeans) from its own occupancy and sums
void update_mixture_state(ModelSet& set, std::size_t s, const Accumulators& acc, const UpdateOptions& o, bool mixtures, UpdateReport& r) {
  State& state = set.states[s];
  std::size_t g = acc.first[s];
  for (std::size_t k = 0; k < state.streams.size(); ++k) {
    Stream& st = state.streams[k];
    const std::size_t g0 = g;
    if (mixtures && o.weights && st.components.size() > 1) {
      double occ = 0;
      for (std::size_t c = 0; c < st.components.size(); ++c) occ += acc.gaussian_occ[g0 + c];
      if (occ > 0) {
        for (std::size_t c = 0; c < st.components.size(); ++c) {
          const double w = std::min(acc.gaussian_occ[g0 + c] / occ, 1.0);
          st.components[c].weight = w > kMinMix ? w : 0.0;
        }
        if (o.weight_floor > 0) floor_weights(st, o.weight_floor);
      }
    }
    const std::vector<double>* vfloor = set.variance_floor(static_cast<int>(k));
    for (Component& c : st.components) {
      const std::size_t gi = g++;
      Gaussian& p = c.pdf;
      const double occ = acc.gaussian_occ[gi];
      if (!(c.weight > kMinMix) || !(occ > 0) || p.size() == 0) continue;
      const double* sum = acc.sum.data() + acc.at[gi];
      const double* sq = acc.sq.data() + acc.at[gi];
      std::vector<double> mean = p.mean;
      const std::size_t D = p.mean.size();
      if (o.means)
        for (std::size_t d = 0; d < D; ++d) mean[d] = sum[d] / occ;
      if (o.variances)
        for (std::size_t d = 0; d < D; ++d) {
          double v = sq[d] / occ - 2 * mean[d] * sum[d] / occ + mean[d] * mean[d];
          const double floor = vfloor && d < vfloor->size() ? (*vfloor)[d] : o.min_variance;
          if (!(v > floor)) {
            v = floor > 0 ? floor : p.var[d];
            ++r.floored;
          }
          p.var[d] = v;
        }
      p.mean = std::move(mean);
    }
  }
}

}  // namespace

UpdateReport update_models(ModelSet& set, const Accumulators& acc, const UpdateOptions& o) {
  UpdateReport r;
  const std::size_t D = static_cast<std::size_t>(set.vecsize());
  // A state or matrix is updated if some model using it has enough examples.
  std::vector<char> state_ok(set.states.size(), 0), trans_ok(set.transitions.size(), 0);
  std::vector<std::string> state_owner(set.states.size());
  for (std::size_t mi = 0; mi < set.models.size(); ++mi) {
    const Model& m = set.models[mi];
    const bool enough = acc.examples[mi] >= o.min_examples;
    if (!enough && acc.examples[mi] > 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "model %s not updated: %.0f examples, fewer than %d (-m)", m.name.c_str(), acc.examples[mi],
                    o.min_examples);
      r.kept.emplace_back(buf);
    } else if (acc.examples[mi] == 0) {
      r.kept.push_back("model " + m.name + " not updated: no examples");
    }
    for (std::size_t k = 0; k < m.states.size(); ++k) {
      const std::size_t s = static_cast<std::size_t>(m.states[k]);
      if (enough) state_ok[s] = 1;
      if (state_owner[s].empty()) state_owner[s] = m.name + " state " + std::to_string(k + 2);
    }
    if (enough) trans_ok[m.trans] = 1;
  }
  const std::vector<double>* vfloor = set.variance_floor();
  bool mixtures = false;  // HERest updates weights only in a set with more than one Gaussian to a stream
  for (const State& st : set.states)
    for (const Stream& x : st.streams) mixtures = mixtures || x.components.size() > 1;
  for (std::size_t s = 0; s < set.states.size(); ++s) {
    if (!state_ok[s]) continue;
    const double occ = acc.occ[s];
    const double* sum = acc.sum_of(s);
    const double* sq = acc.sq_of(s);
    if (!(occ > std::max(o.min_occupancy, 0.0))) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s%s kept: occupancy %.3g", state_owner[s].c_str(),
                    set.states[s].macro.empty() ? "" : (" (~s \"" + set.states[s].macro + "\")").c_str(), occ);
      r.kept.emplace_back(buf);
      continue;
    }
    if (!acc.single_gaussians() && !is_plain_gaussian(set.states[s], set.options)) {
      update_mixture_state(set, s, acc, o, mixtures, r);
      ++r.states_updated;
      continue;
    }
    Gaussian& st = set.states[s].gaussian();
    std::vector<double> mean = st.mean;
    if (o.means)
      for (std::size_t d = 0; d < D; ++d) mean[d] = sum[d] / occ;
    if (o.variances)
      for (std::size_t d = 0; d < D; ++d) {
        double v = sq[d] / occ - 2 * mean[d] * sum[d] / occ + mean[d] * mean[d];
        const double floor = vfloor ? (*vfloor)[d] : o.min_variance;  // HTK: the varFloor1 macro, else -v
        if (!(v > floor)) {
          v = floor > 0 ? floor : st.var[d];
          ++r.floored;
        }
        st.var[d] = v;
      }
    st.mean = std::move(mean);
    ++r.states_updated;
  }
  if (o.transitions)
    for (std::size_t ti = 0; ti < set.transitions.size(); ++ti) {
      if (!trans_ok[ti]) continue;
      Transitions& t = set.transitions[ti];
      const std::vector<double>& x = acc.trans[ti];
      for (int i = 0; i < t.n - 1; ++i) {
        double sum = 0;
        for (int j = 0; j < t.n; ++j) sum += x[i * t.n + j];
        if (!(sum > 0)) continue;  // row never used: keep
        double total = 0;
        for (int j = 0; j < t.n; ++j) {
          double& p = t.at(i, j);
          if (p == 0) continue;  // the topology stays as it is
          p = std::max(x[i * t.n + j] / sum, o.trans_floor);
          total += p;
        }
        if (total > 0)
          for (int j = 0; j < t.n; ++j) t.at(i, j) /= total;
      }
    }
  return r;
}

}  // namespace glossa::hmm
