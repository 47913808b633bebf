// SPDX-License-Identifier: GPL-3.0-or-later
// Decision-tree state clustering (HHEd's TB), for single diagonal Gaussians.
//
// The states to cluster are pooled as one Gaussian whose log likelihood over its occupancy is
// L = -1/2 G sum_d (1 + ln(2pi var_d)). A node's best question is the one that raises L most;
// a node splits while that gain exceeds the threshold — HHEd's TB threshold, or HTS's MDL rule
// alpha * 1/2 * (2D parameters per leaf) * ln(root occupancy) — and both children keep at
// least the minimum occupancy (HHEd's RO).
//
// The tree grows best first, so its node numbers, its leaf names and the question chosen where
// two questions split a node the same way are those of the HHEd that has the rule:
// - threshold: HTK 3.4.1's HHEd. The node with the largest gain anywhere splits next; then,
//   unless `merge` is off (TREEMERGE = F), each leaf in turn absorbs the later leaf whose
//   merge costs least, if that costs less than the threshold (the merged leaf then hangs
//   under two parents). Ties go to the question defined first.
// - MDL: HTS's HHEd (which never merges with MDL). The leaves are kept sorted by their gain
//   and the first splits; ties go to the question defined last, as HTS lists them.
// Leaves are numbered along HHEd's leaf chain, from the number of leaves down to 1.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/tree/decision_tree.h"

namespace glossa::tree {

struct ClusterItem {
  std::string model;  // the name the questions are asked of
  double occ = 0;
  std::vector<double> mean, var;
};

struct ClusterOptions {
  double threshold = 0;           // minimum log likelihood gain of a split
  bool mdl = false;               // use HTS's MDL rule instead of the threshold
  double mdl_factor = 1.0;        // alpha
  double min_occupancy = -1;      // every leaf keeps at least this (< 0: no limit)
  bool merge = true;              // HHEd's TREEMERGE (threshold rule only)
  std::vector<double> var_floor;  // per dimension (the MMF's ~v varFloor1), may be empty
};

struct ClusterResult {
  DecisionTree tree;
  std::vector<std::vector<std::size_t>> members;  // item indices per leaf; leaf k is named prefix + (k+1)
  std::vector<hmm::State> leaf_states;            // pooled Gaussian per leaf
  double log_likelihood_root = 0, log_likelihood_leaves = 0;
  std::size_t merged = 0;  // leaves merged after growing
};

// leaf_prefix names the leaves ("p2_s4_" -> "p2_s4_1", ...); the caller names the tree
// (base or patterns) and its state. Throws glossa::Error if no item has occupancy.
ClusterResult cluster(const std::vector<ClusterItem>& items, const std::vector<Question>& questions, const ClusterOptions& options,
                      const std::string& leaf_prefix);

}  // namespace glossa::tree
