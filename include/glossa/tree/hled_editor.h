// SPDX-License-Identifier: GPL-3.0-or-later
// HLEd edit scripts: the label edits HTK and HTS setups use to make context-dependent labels.
//
//   TC [X [Y]]   triphones l-c+r. Without X the first label keeps its name and the last no
//                right context: HLEd's edge rule ("sil m a sil" -> "sil sil-m+a m-a+sil sil");
//                with X the first becomes X-a+b and the last y-z+Y (Y defaults to X)
//   LC [X] / RC [X]   left / right context only, with the same edge rule
//   WB X         X is a word boundary: it takes no context and gives none
//   NB X         X is looked through when finding a neighbour (a short pause)
//   DE A B ..    delete every A, B, ...          RE X A B ..   rename every A, B, ... to X
//   ME X A B ..  merge each run "A B ..." into one X spanning them
//   IS A B       insert A at the start and B at the end
//   DC A B C ..  define context A = {B, C, ...} for CH;  SB X: X is what lies beyond the ends
//   CH X A Y B   Y with left context in A and right in B (a DC name or *) becomes X; a run of
//                CH lines sees the labels as they were before the run
//   EX           split A_B_C into A B C, sharing the time equally
//   IT           toggle: DE, RE and CH compare base phones (a-b+c as b)
//   SO           as the first command: sort the labels by time first (HLEd ignores it later)
// DC, WB, NB and SB hold for the whole script, wherever they stand. '#' starts a comment.
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "glossa/io/label.h"

namespace glossa::tree {

struct HledCommand {
  std::string name;  // TC, DE, ...
  std::vector<std::string> args;
  long line = 0;
};

struct HledScript {
  std::vector<HledCommand> commands;
  std::set<std::string> word_bounds, looked_through;         // WB, NB
  std::map<std::string, std::vector<std::string>> contexts;  // DC
  std::string sentence_marker;                               // SB
  bool sort_first = false;
};

// Throws glossa::Error naming `name` and the line.
HledScript parse_hled_script(std::string_view text, const std::string& name);
HledScript read_hled_script(const std::string& path);

// Applies the script to one transcription, as HLEd does. Throws glossa::Error.
io::Labels apply_hled(const HledScript& script, io::Labels labels);

}  // namespace glossa::tree
