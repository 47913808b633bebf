// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/model_update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glossa::hmm {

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
