// SPDX-License-Identifier: GPL-3.0-or-later
// The reader every line-oriented text format goes through: a file (or a buffer and the name to
// give it in messages) line by line, blank lines and comments skipped, each line split into
// blank-separated fields, numbers parsed strictly, and every error one line that names the file
// and the line:
//
//   io::TextLines lines = io::TextLines::read(path, io::kHashComments);
//   while (lines.next()) {
//     if (lines.size() != 2) lines.fail("expected 'from to'");
//     double x = lines.real(1, "a time in seconds");
//   }
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

// What a format's lines look like beyond blank-separated fields.
struct LineSyntax {
  char comment = 0;               // a line whose first non-blank character is this is skipped (0: none)
  bool comment_anywhere = false;  // the comment character also ends a line where it appears (HTK configs)
};
inline constexpr LineSyntax kNoComments{};
inline constexpr LineSyntax kHashComments{'#', false};

class TextLines {
 public:
  // Reads `text`, which must outlive the reader; `name` is the file named in errors, and
  // `first_line` the number of the text's first line in it (a part of a file: an MLF's entry).
  TextLines(std::string_view text, std::string name, LineSyntax syntax = kNoComments, long first_line = 1);
  // Reads the file at `path` (kept by the reader).
  static TextLines read(const std::string& path, LineSyntax syntax = kNoComments);
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  // Moves to the next line with something on it other than a comment; false at the end.
  bool next();

  std::string_view line() const { return line_; }  // without surrounding blanks (and a comment cut)
  // The line's blank-separated fields (split when first asked for).
  const std::vector<std::string_view>& fields() const;
  std::size_t size() const { return fields().size(); }
  std::string_view operator[](std::size_t i) const { return fields()[i]; }
  long number() const { return number_; }  // counting from 1
  // Where this line starts in the text, and where the next one does (byte offsets).
  std::size_t line_start() const { return start_; }
  std::size_t line_end() const { return pos_; }
  std::string_view text() const { return text_; }
  const std::string& name() const { return name_; }

  // Throws glossa::Error naming the file and this line (and field i, counting from 0).
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(std::size_t i, const std::string& message) const;
  // Field i as a finite number / integer, or fail: "expected WHAT, found 'field'".
  double real(std::size_t i, const std::string& what = "a number") const;
  long long integer(std::size_t i, const std::string& what = "an integer") const;

 private:
  struct Owned {};
  TextLines(std::string text, std::string name, LineSyntax syntax, Owned);

  std::string owned_;  // the file's text, when the reader read it
  std::string_view text_;
  std::string name_;
  LineSyntax syntax_;
  std::size_t start_ = 0, pos_ = 0;
  long number_ = 0;
  std::string_view line_;
  mutable std::vector<std::string_view> fields_;
  mutable bool split_ = false;
};

}  // namespace glossa::io
