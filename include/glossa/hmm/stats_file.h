// SPDX-License-Identifier: GPL-3.0-or-later
// HERest's statistics files (-s): one line per model, "index "name" examples occ_2 ... occ_{N-1}".
// hmmrest writes them; HHEd's LS (hhed-cluster) reads them for clustering.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

struct ModelStats {
  double examples = 0;
  std::vector<double> occupancy;  // per emitting state
};

using StatsTable = std::map<std::string, ModelStats>;

// models: indices of the models to list, in order.
void write_stats_file(const std::string& path, const ModelSet& set, const std::vector<int>& models, const Accumulators& acc);
StatsTable read_stats_file(const std::string& path);

}  // namespace glossa::hmm
