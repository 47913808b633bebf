// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/text_lines.h"

#include <algorithm>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

TextLines::TextLines(std::string_view text, std::string name, LineSyntax syntax, long first_line)
    : text_(text), name_(std::move(name)), syntax_(syntax), number_(first_line - 1) {}

TextLines::TextLines(std::string text, std::string name, LineSyntax syntax, Owned)
    : owned_(std::move(text)), text_(owned_), name_(std::move(name)), syntax_(syntax) {}

TextLines TextLines::read(const std::string& path, LineSyntax syntax) { return TextLines(read_file(path), path, syntax, Owned{}); }

bool TextLines::next() {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view raw = text_.substr(pos_, end - pos_);
    start_ = pos_;
    pos_ = std::min(end + 1, text_.size());
    ++number_;
    if (syntax_.comment && syntax_.comment_anywhere) raw = raw.substr(0, raw.find(syntax_.comment));
    line_ = trim(raw);
    if (line_.empty() || (syntax_.comment && line_.front() == syntax_.comment)) continue;
    split_ = false;
    return true;
  }
  line_ = {};
  fields_.clear();
  split_ = true;
  return false;
}

const std::vector<std::string_view>& TextLines::fields() const {
  if (!split_) {
    fields_ = split_blanks(line_);
    split_ = true;
  }
  return fields_;
}

void TextLines::fail(const std::string& message) const { throw Error(name_, at_line(number_), message); }

void TextLines::fail_at(std::size_t i, const std::string& message) const {
  throw Error(name_, at_line_column(number_, static_cast<long>(i) + 1), message);
}

double TextLines::real(std::size_t i, const std::string& what) const {
  if (i >= size()) fail("expected " + what + " in field " + std::to_string(i + 1) + ", found " + std::to_string(size()) + " fields");
  const auto v = parse_double(fields_[i]);
  if (!v) fail("expected " + what + ", found '" + std::string(fields_[i]) + "'");
  return *v;
}

long long TextLines::integer(std::size_t i, const std::string& what) const {
  if (i >= size()) fail("expected " + what + " in field " + std::to_string(i + 1) + ", found " + std::to_string(size()) + " fields");
  const auto v = parse_int(fields_[i]);
  if (!v) fail("expected " + what + ", found '" + std::string(fields_[i]) + "'");
  return *v;
}

}  // namespace glossa::io
