// SPDX-License-Identifier: GPL-3.0-or-later
// A trained system as an HTS voice (.htsvoice, hts_engine API 1.10's one-file format), so that
// hts_engine and everything built on it generate the trajectories glossa's mlpg generates.
//
// The voice holds one stream (the articulatory features, named `stream`, not MSD, no GV) with
// its windows, the state-duration models, and for each a set of trees. hts_engine finds a
// label's pdf only through the first tree whose patterns its name matches, so HTK-named trees
// (a[3]: state 3 of every model whose centre phone is a) become pattern trees ({*-a+*}[3]),
// and bare names (context-free models such as sil, every model of a monophone system) get
// trees of their own ({*sil*}[3]) after them, longest names first. Leaves are numbered per
// tree, as hts_engine reads a pdf's index from its name's last digits. Labels are the models'
// names: l-c+r or a bare name.
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/model_set.h"
#include "glossa/io/window.h"
#include "glossa/tree/decision_tree.h"

namespace glossa::gen {

// One set of models as the voice sees it: the MMF, and how a label finds its model (a tied
// list, trees, or neither: the model's own name). `source` names it in errors.
struct VoiceModels {
  const hmm::ModelSet* set = nullptr;
  const std::vector<hmm::HmmListEntry>* list = nullptr;
  const tree::TreeSet* trees = nullptr;
  std::string source;
};

struct VoiceSpec {
  VoiceModels stream, durations;
  std::vector<io::Window> windows;
  std::string stream_name = "EMA";
  long long period = 50000;  // frame period in 100 ns
  std::string comment;
};

// The .htsvoice bytes. Throws glossa::Error when the models cannot be one: states of
// different counts or sizes, a vector size the windows do not divide, a tree leaf that names
// no state, duration models whose vector is not the models' state count.
std::string format_hts_voice(const VoiceSpec& spec);

}  // namespace glossa::gen
