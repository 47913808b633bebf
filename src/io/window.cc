// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/window.h"

#include <cstdio>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

Window parse_window(std::string_view text, const std::string& name) {
  std::vector<std::pair<std::string_view, long>> tokens;
  TextLines lines(text, name);
  while (lines.next())
    for (auto t : lines.fields()) tokens.emplace_back(t, lines.number());
  if (tokens.empty()) throw Error(name, at_line(1), "empty window file, expected 'N c1 ... cN'");
  auto n = parse_int(tokens[0].first);
  if (!n || *n < 1 || *n % 2 == 0 || *n > 1001)
    throw Error(name, at_line(tokens[0].second),
                "expected an odd number of coefficients first, found '" + std::string(tokens[0].first) + "'");
  if (tokens.size() != static_cast<std::size_t>(*n) + 1)
    throw Error(name, at_line(tokens.back().second),
                "window declares " + std::to_string(*n) + " coefficients but has " + std::to_string(tokens.size() - 1));
  Window w;
  for (std::size_t i = 1; i < tokens.size(); ++i) {
    auto v = parse_double(tokens[i].first);
    if (!v) throw Error(name, at_line(tokens[i].second), "expected a number, found '" + std::string(tokens[i].first) + "'");
    w.coef.push_back(*v);
  }
  return w;
}

Window read_window(const std::string& path) { return parse_window(read_file(path), path); }

std::string format_window(const Window& w) {
  std::string out = std::to_string(w.coef.size());
  char buf[64];
  for (double c : w.coef) {
    std::snprintf(buf, sizeof buf, " %.17g", c);
    out += buf;
  }
  return out + "\n";
}

void write_window(const std::string& path, const Window& w) { write_file(path, format_window(w)); }

std::vector<Window> default_windows() { return {Window{{1.0}}, Window{{-0.5, 0.0, 0.5}}, Window{{1.0, -2.0, 1.0}}}; }

}  // namespace glossa::io
