// Decision-tree state clustering (HHEd's TB), for single diagonal Gaussians.
//
// The states to cluster are pooled as one Gaussian whose log likelihood over its occupancy is
// L = -1/2 G (D (1 + ln 2pi) + sum ln var). Each node takes the question that raises L most;
// it splits while the gain exceeds the threshold — HHEd's TB threshold, or HTS's MDL rule
// alpha * 1/2 * (2D parameters per leaf) * ln(root occupancy) — and both children keep at
// least the minimum occupancy (HHEd's RO).
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/tree/decision_tree.h"

namespace glossa::tree {

struct ClusterItem {
  std::string model;              // the name the questions are asked of
  double occ = 0;
  std::vector<double> mean, var;
};

struct ClusterOptions {
  double threshold = 0;       // minimum log likelihood gain of a split
  bool mdl = false;           // use the MDL rule instead of the threshold
  double mdl_factor = 1.0;    // alpha
  double min_occupancy = 0;   // every leaf keeps at least this
  double var_floor = 1e-10;   // pooled variances below this are raised to it
};

struct ClusterResult {
  DecisionTree tree;
  std::vector<std::vector<std::size_t>> members;  // item indices per leaf, in leaf order
  std::vector<hmm::State> leaf_states;            // pooled Gaussian per leaf, named prefix + (k+1)
  double log_likelihood_root = 0, log_likelihood_leaves = 0;
};

// leaf_prefix names the leaves ("p2_s4_" -> "p2_s4_1", ...); the tree records patterns and
// state. Throws glossa::Error if no item has occupancy.
ClusterResult cluster(const std::vector<ClusterItem>& items, const std::vector<Question>& questions,
                      const ClusterOptions& options, const std::string& leaf_prefix,
                      const std::vector<std::string>& patterns, int state);

}  // namespace glossa::tree
