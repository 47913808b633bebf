// SPDX-License-Identifier: GPL-3.0-or-later
// Applies HHEd edit commands (hhed_script.h) to a model set and its HMM list.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/hmm/stats_file.h"
#include "glossa/tree/cluster.h"
#include "glossa/tree/decision_tree.h"
#include "glossa/tree/hhed_script.h"
#include "glossa/tree/htk_name_table.h"

namespace glossa::tree {

struct EditorOptions {
  bool mdl = false;         // TB uses HTS's MDL rule instead of its threshold
  double mdl_factor = 1.0;  // alpha
  bool tree_merge = true;   // HHEd's TREEMERGE: TB merges similar leaves after growing a tree
  int trace = 0;
};

class HhedEditor {
 public:
  // Keeps only the models the list names (as HHEd loads them).
  HhedEditor(hmm::ModelSet& set, std::vector<hmm::HmmListEntry> list, EditorOptions options, std::ostream& log);

  // Runs the commands in order; throws glossa::Error naming the script and line.
  void run(const std::vector<Command>& commands, const std::string& script);

  const std::vector<hmm::HmmListEntry>& list() const { return list_; }
  const TreeSet& trees() const { return trees_; }
  // "state 2: 40 leaves from 700 states, ..." over the TB commands run so far ("" if none).
  std::string leaves_per_state() const;

 private:
  void apply(const Command& c);
  void mix_up(const std::string& target, const ItemList& items);
  void clone(const std::string& list_path);
  void tie(const std::string& macro, const ItemList& items);
  void tree_cluster(double threshold, const std::string& prefix, const ItemList& items);
  void add_unseen(const std::string& list_path);
  void compact_list(const std::string& list_path);
  void show() const;
  std::vector<int> matching(const ItemList& items) const;

  hmm::ModelSet& set_;
  std::vector<hmm::HmmListEntry> list_;
  EditorOptions options_;
  std::ostream& log_;
  TreeSet trees_;
  hmm::StatsTable stats_;
  double min_occupancy_ = -1;                                     // RO's threshold; none until RO
  HtkNameTable names_;                                            // HHEd's order of model names, for CO
  std::map<int, std::pair<std::size_t, std::size_t>> clustered_;  // state -> (states in, leaves out)
};

}  // namespace glossa::tree
