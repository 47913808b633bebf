// SPDX-License-Identifier: GPL-3.0-or-later
// CSV/TSV tracks with a header row of channel names (Haskins exports, spreadsheets).
//
// Lines starting with '#' are comments. The first non-comment line names the columns; a
// column named time, time_s, t or sec holds frame times in seconds and gives the rate.
// Cells "nan", "NA" or empty are missing samples (NaN).
#pragma once

#include <string>
#include <string_view>

#include "glossa/io/track.h"

namespace glossa::io {

// sep: ',' or '\t'; 0 guesses from the header line (a tab if it has one, else a comma).
// Without a time column, rate must be given (> 0).
Track parse_table_track(std::string_view text, const std::string& name, char sep = 0, double rate = 0);
Track read_table_track(const std::string& path, char sep = 0, double rate = 0);

}  // namespace glossa::io
