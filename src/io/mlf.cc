// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/mlf.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/glob.h"
#include "glossa/util/text.h"

namespace glossa::io {

bool mlf_pattern_matches(std::string_view pattern, std::string_view path) { return glob_match(pattern, path); }

const Labels* Mlf::find(const std::string& path, const std::string& label_ext) const {
  std::string name = path;
  auto slash = name.rfind('/');
  auto dot = name.rfind('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) name.resize(dot);
  name += "." + label_ext;
  // A file given without a folder is in "./": "*/utt.lab" should find it.
  const std::string here = slash == std::string::npos ? "./" + name : name;
  for (const MlfEntry& e : entries) {
    if (mlf_pattern_matches(e.pattern, name) || mlf_pattern_matches(e.pattern, here)) return &e.labels;
    // A bare "utt.lab" pattern names the file without its directory.
    if (e.pattern.find('/') == std::string::npos && e.pattern.find('*') == std::string::npos) {
      auto base = slash == std::string::npos ? name : name.substr(slash + 1);
      if (mlf_pattern_matches(e.pattern, base)) return &e.labels;
    }
  }
  return nullptr;
}

Mlf parse_mlf(std::string_view text, const std::string& name) {
  Mlf mlf;
  TextLines lines(text, name);
  if (!lines.next() || lines.number() != 1 || lines.line() != "#!MLF!#")
    throw Error(name, at_line(1), "expected '#!MLF!#' at the start of a master label file");
  while (lines.next()) {
    const std::string_view t = lines.line();
    const long header_line = lines.number();
    if (t.size() < 2 || t.front() != '"')
      throw Error(name, at_line(header_line), "expected a quoted file pattern, found '" + std::string(t) + "'");
    auto close = t.find('"', 1);
    if (close == std::string_view::npos) throw Error(name, at_line(header_line), "file pattern has no closing quote");
    MlfEntry entry;
    entry.pattern = std::string(t.substr(1, close - 1));
    std::string_view rest = trim(t.substr(close + 1));
    if (!rest.empty())
      throw Error(name, at_line(header_line),
                  "sub-directory search ('" + std::string(rest) + "') is not supported; use immediate transcriptions");
    // The transcription is the text up to the '.' line, parsed as a label file that starts
    // on the line after the pattern.
    const std::size_t body_start = lines.line_end();
    bool ended = false;
    while (lines.next())
      if (lines.line() == ".") {
        ended = true;
        break;
      }
    const std::string_view body = text.substr(body_start, lines.line_start() - body_start);
    if (!ended) throw Error(name, at_line(lines.number()), "transcription for \"" + entry.pattern + "\" is not ended by a '.' line");
    auto alternatives = parse_htk_label_alternatives(body, name, header_line + 1);
    entry.labels = std::move(alternatives.front());
    entry.alternatives.assign(std::make_move_iterator(alternatives.begin() + 1), std::make_move_iterator(alternatives.end()));
    mlf.entries.push_back(std::move(entry));
  }
  return mlf;
}

Mlf read_mlf(const std::string& path) { return parse_mlf(read_file(path), path); }

std::string format_mlf(const Mlf& mlf) {
  std::string out = "#!MLF!#\n";
  for (const MlfEntry& e : mlf.entries) {
    out += "\"" + e.pattern + "\"\n";
    out += format_htk_label_alternatives(e.labels, e.alternatives);
    out += ".\n";
  }
  return out;
}

void write_mlf(const std::string& path, const Mlf& mlf) { write_file(path, format_mlf(mlf)); }

}  // namespace glossa::io
