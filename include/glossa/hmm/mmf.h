// SPDX-License-Identifier: GPL-3.0-or-later
// HTK text master macro files (MMFs) and single-model HMM definition files.
//
// Reads ~o (<STREAMINFO> <MSDINFO> <VECSIZE> <NULLD> <USER>... <DIAGC>), ~v, ~u, ~m, ~p, ~w, ~s,
// ~t and ~h macros; inside a model <BEGINHMM> [<VECSIZE> ...] <NUMSTATES> N, per state
// <STATE> i and ~s or the state: [<NUMMIXES> m1 .. mS] [<SWEIGHTS> or ~w], per stream
// [<STREAM> s] and ~p or [<NUMMIXES> m] then per component [<MIXTURE> k w] and ~m or <MEAN>
// (~u), <VARIANCE> (~v), <GCONST> (recomputed, not trusted); then <TRANSP> N or ~t; <ENDHMM>.
// Both HTK's <NUMMIXES> (before the streams) and HTS's (in each stream) are read. An MSD
// stream's components may be of a smaller dimension than the stream (0 for unvoiced). Tags
// are case-insensitive, as in HTK. Full covariances, transforms, duration models and binary
// MMFs are rejected with a message naming the line.
//
// Writes the same syntax, with <GCONST> and every value in shortest round-trip form, so a
// model read back is the model written; a macro is defined once and referred to after. Sets
// with MSD streams or ~p macros are written as HTS writes them, others as HTK 3.4.1 does.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::hmm {

// Adds the definitions in `text` to `set` (several -H files load into one set).
void parse_mmf(std::string_view text, const std::string& name, ModelSet& set);
void load_mmf(const std::string& path, ModelSet& set);
ModelSet read_mmfs(const std::vector<std::string>& paths);

std::string format_mmf(const ModelSet& set);
void write_mmf(const std::string& path, const ModelSet& set);  // atomic

}  // namespace glossa::hmm
