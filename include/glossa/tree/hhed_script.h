// SPDX-License-Identifier: GPL-3.0-or-later
// HHEd edit scripts, the subset that builds triphones and clusters them:
//
//   CL list              clone monophones into the triphones of the list
//   TI macro {items}     tie the items (transition matrices or states) to one macro
//   LS stats             load HERest statistics
//   RO f [stats]         minimum occupancy of a cluster (and optionally load statistics)
//   QS name {patterns}   define a question
//   TB f prefix {items}  cluster the items' states by decision tree, splitting while the gain
//                        exceeds f (with -m: the MDL rule), leaves named prefix1, prefix2, ...
//   AU list              synthesise the list's missing models from the trees
//   CO list              compact: identical models become one, the list maps names to it
//   ST file / LT file    save / load the trees (with their questions)
//   SH                   show a summary;   TR n   trace level
//
// Item lists: {pattern,...} or {(pattern,...).state[N]} or {(...).transP}; '//' and '#'
// start comments.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::tree {

struct ItemList {
  std::vector<std::string> patterns;
  enum class Target { model, state, transitions } target = Target::model;
  std::vector<int> states;   // for Target::state
  std::vector<int> streams;  // .stream[...] after the states (1-based); empty: every stream
  bool mixtures = false;     // .mix at the end: the states' (streams') mixtures, as MU takes them
};

struct Command {
  std::string name;               // CL, TI, ...
  std::vector<std::string> args;  // plain arguments
  ItemList items;                 // TI, QS, TB
  long line = 0;
};

std::vector<Command> parse_hhed_script(std::string_view text, const std::string& name);
std::vector<Command> read_hhed_script(const std::string& path);

// "{(a,*-a+*).state[2-4]}", "{*.state[2].stream[2-4]}", "{*.state[2-6].mix}" -> ItemList;
// throws glossa::Error naming `where`.
ItemList parse_item_list(std::string_view text, const std::string& where);

}  // namespace glossa::tree
