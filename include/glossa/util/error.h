// SPDX-License-Identifier: GPL-3.0-or-later
// Errors that name the file and the place in it.
//
// Library code throws glossa::Error; only a program's main decides the exit code.
// what() is one line: "FILE: PLACE: MESSAGE" (PLACE may be empty), ready for "program: " in front.
#pragma once

#include <stdexcept>
#include <string>

namespace glossa {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const std::string& file, const std::string& place, const std::string& message)
      : std::runtime_error(compose(file, place, message)) {}

  static std::string compose(const std::string& file, const std::string& place, const std::string& message);
};

// Places, spelled the same way everywhere.
std::string at_line(long line);                   // "line 12"
std::string at_line_column(long line, long col);  // "line 12, column 3"
std::string at_byte(long long offset);            // "byte 12"

}  // namespace glossa
