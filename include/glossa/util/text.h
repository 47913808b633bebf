// SPDX-License-Identifier: GPL-3.0-or-later
// Strict number parsing and field splitting for text formats (their lines: io/text_lines.h).
//
// Every text reader in glossa goes through these, so "12abc", "", "1e999" and "nan" are rejected
// (or accepted, where a format allows it) the same way everywhere.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glossa {

// Whole-token parses: nullopt unless the entire token is a finite number in range.
std::optional<double> parse_double(std::string_view token);
std::optional<long long> parse_int(std::string_view token);
// The shortest text that reads back as v, in scientific notation ("1.25e-01", "1e+00"): the
// bytes of std::to_chars(first, last, v, std::chars_format::scientific), found faster where
// the number has at most 15 digits. last - first must be at least 32.
char* to_chars_scientific(char* first, char* last, double v);
// As parse_double, but "nan", "NaN", "NA" and "" also give NaN (for tracks with dropouts).
std::optional<double> parse_double_or_nan(std::string_view token);

// Splits on runs of blanks (space, tab, CR).
std::vector<std::string_view> split_blanks(std::string_view line);
// Splits on one separator character, keeping empty fields; strips CR and surrounding blanks.
std::vector<std::string_view> split_on(std::string_view line, char sep);
std::string_view trim(std::string_view s);
// Moves i past white space in text (and past any of the characters in `also`), counting the
// line ends it passes into `line`: where the token readers (MMF, HHEd scripts, trees) start
// each token.
void skip_space(std::string_view text, std::size_t& i, long& line, std::string_view also = {});

bool ends_with_ci(std::string_view s, std::string_view suffix);
std::string lower(std::string_view s);
// File name extension without the dot, lower case ("" if none).
std::string extension_of(std::string_view path);
// File name without directory and without extension ("dir/utt.lab" -> "utt").
std::string stem_of(std::string_view path);

}  // namespace glossa
