// SPDX-License-Identifier: GPL-3.0-or-later
// HTK's patterns: '*' matches any run of characters, '?' and '%' any one character.
// Used for MLF file patterns, HHEd item lists and questions.
#pragma once

#include <string_view>

namespace glossa {

bool glob_match(std::string_view pattern, std::string_view text);

}  // namespace glossa
