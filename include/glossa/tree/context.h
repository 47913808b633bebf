// SPDX-License-Identifier: GPL-3.0-or-later
// Triphone names: a-b+c is phone b with a on its left and c on its right.
//
// Expansion follows HTS's convention by default: context-independent phones (sil, sp) keep
// their names but are seen as context by their neighbours ("sil-a+b"), except "skip" phones
// (sp), through which context looks as if they were not there. At the ends of an utterance a
// phone without a neighbour gets a biphone name ("a+b", "a-b").
#pragma once

#include <set>
#include <string>
#include <vector>

#include "glossa/io/label.h"

namespace glossa::tree {

struct ContextOptions {
  std::set<std::string> independent{"sil", "sp"};
  std::set<std::string> skip{"sp"};
};

io::Labels expand_triphones(const io::Labels& monophones, const ContextOptions& options);

// The centre phone of "a-b+c", "a-b", "b+c" or "b".
std::string centre_phone(const std::string& name);

// Every triphone l-c+r over the phones (skip phones excluded from l and r, context-
// independent phones as they are), in order.
std::vector<std::string> all_triphones(const std::vector<std::string>& phones, const ContextOptions& options);

}  // namespace glossa::tree
