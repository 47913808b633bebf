// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/error.h"

namespace glossa {

std::string Error::compose(const std::string& file, const std::string& place, const std::string& message) {
  std::string s;
  s.append(file.empty() ? std::string_view("-") : std::string_view(file));
  if (!place.empty()) s.append(": ").append(place);
  s.append(": ").append(message);
  return s;
}

std::string at_line(long line) { return "line " + std::to_string(line); }
std::string at_line_column(long line, long col) { return "line " + std::to_string(line) + ", column " + std::to_string(col); }
std::string at_byte(long long offset) { return "byte " + std::to_string(offset); }

}  // namespace glossa
