// SPDX-License-Identifier: GPL-3.0-or-later
// Label files in seconds, as MOCHA-TIMIT and XRMB ship them: "start end name" per line.
#pragma once

#include <string>
#include <string_view>

#include "glossa/io/label.h"

namespace glossa::io {

// Converts to HTK's 100 ns units (rounded). Throws glossa::Error naming the line.
Labels parse_seconds_labels(std::string_view text, const std::string& name);
Labels read_seconds_labels(const std::string& path);

// True if the text's time fields look like seconds (a '.' or an exponent in any of them).
bool looks_like_seconds(std::string_view text);

}  // namespace glossa::io
