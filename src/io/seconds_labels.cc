// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/seconds_labels.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

Labels parse_seconds_labels(std::string_view text, const std::string& name) {
  Labels out;
  TextLines lines(text, name);
  while (lines.next()) {
    const auto& tok = lines.fields();
    const std::string place = at_line(lines.number());
    if (tok.size() < 3) throw Error(name, place, "expected 'start end name' in seconds, found " + std::to_string(tok.size()) + " fields");
    auto s = parse_double(tok[0]), e = parse_double(tok[1]);
    if (!s || !e || *s < 0)
      throw Error(name, place, "expected start and end times in seconds, found '" + std::string(tok[0]) + " " + std::string(tok[1]) + "'");
    if (*e < *s) throw Error(name, place, "label ends before it starts");
    if (*e > kMaxHtkSeconds) throw Error(name, place, "time " + std::string(tok[1]) + " s is beyond what HTK labels can hold");
    Label lab;
    lab.start = seconds_to_htk(*s);
    lab.end = seconds_to_htk(*e);
    lab.name = std::string(tok[2]);
    for (std::size_t i = 3; i < tok.size(); ++i) lab.name += "_" + std::string(tok[i]);
    out.push_back(std::move(lab));
  }
  return out;
}

Labels read_seconds_labels(const std::string& path) { return parse_seconds_labels(read_file(path), path); }

bool looks_like_seconds(std::string_view text) {
  TextLines lines(text, "");
  while (lines.next()) {
    const auto& tok = lines.fields();
    for (std::size_t i = 0; i < tok.size() && i < 2; ++i)
      if (parse_double(tok[i]) && tok[i].find_first_of(".eE") != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace glossa::io
