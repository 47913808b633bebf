// SPDX-License-Identifier: GPL-3.0-or-later
// HTK text master macro files (MMFs) and single-model HMM definition files.
//
// Reads ~o (<STREAMINFO> <MSDINFO> <VECSIZE> <NULLD> <USER>... <DIAGC>), ~v, ~u, ~s, ~t and
// ~h macros; inside a model <BEGINHMM> [<VECSIZE> ...] <NUMSTATES> N, per state <STATE> i
// with an optional <NUMMIXES> 1 <MIXTURE> 1 1.0 / <SWEIGHTS> / <STREAM> 1, <MEAN> or ~u,
// <VARIANCE> or ~v, <GCONST> (recomputed, not trusted), or the whole state as ~s; then
// <TRANSP> N or ~t; <ENDHMM>. Tags are case-insensitive, as in HTK. Mixtures of more than one
// Gaussian, several streams and full covariances are rejected with a message.
//
// Writes the same syntax, with <GCONST> and every value in shortest round-trip form, so a
// model read back is the model written.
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
