// SPDX-License-Identifier: GPL-3.0-or-later
// Phone mapping tables: "from to" per line ('#' comments). "to" may be "-" to delete the label.
// Consecutive labels that map to the same name can be merged (e.g. sil + breath -> sil).
#pragma once

#include <map>
#include <string>

#include "glossa/io/label.h"

namespace glossa::io {

struct PhoneMap {
  std::map<std::string, std::string> table;
  bool strict = false;  // an unmapped phone is an error instead of passing through
};

PhoneMap read_phone_map(const std::string& path);
// Throws glossa::Error naming `source` and the label if strict and a phone is unmapped.
Labels apply_phone_map(const Labels& labels, const PhoneMap& map, const std::string& source);
// Joins neighbours with the same name (times must touch).
Labels merge_repeats(const Labels& labels);

}  // namespace glossa::io
