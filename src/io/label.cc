// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/label.h"

#include <cmath>
#include <cstdio>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {
namespace {

bool is_time(std::string_view token, long long& out) {
  auto v = parse_int(token);
  if (!v || *v < 0) return false;
  out = *v;
  return true;
}

std::string format_score(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", s);
  return buf;
}

}  // namespace

std::string tri_strip(std::string_view name) {
  const std::size_t minus = name.find('-');
  if (minus != std::string_view::npos) name.remove_prefix(minus + 1);
  const std::size_t plus = name.rfind('+');
  if (plus != std::string_view::npos) name = name.substr(0, plus);
  return std::string(name);
}

std::optional<StateName> parse_state_name(std::string_view n) {
  if (n.size() < 4 || n.back() != ']') return std::nullopt;
  const std::size_t open = n.rfind('[');
  if (open == std::string_view::npos || open == 0) return std::nullopt;
  const auto k = parse_int(n.substr(open + 1, n.size() - open - 2));
  if (!k || *k < 0 || *k > 1000000) return std::nullopt;
  return StateName{std::string(n.substr(0, open)), static_cast<int>(*k)};
}

long long seconds_to_htk(double seconds) { return std::llround(seconds * 1e7); }

Labels parse_htk_labels(std::string_view text, const std::string& name, long first_line) {
  Labels out;
  TextLines lines(text, name, kNoComments, first_line);
  while (lines.next()) {
    const std::string place = at_line(lines.number());
    const auto& tok = lines.fields();
    if (tok[0] == "///") throw Error(name, place, "'///' (alternative transcriptions) where one transcription is read");
    Label lab;
    std::size_t i = 0;
    long long t = 0;
    if (tok.size() > 1 && is_time(tok[0], t)) {
      lab.start = t;
      ++i;
      if (tok.size() > 2 && is_time(tok[1], t)) {
        lab.end = t;
        ++i;
      }
    }
    if (lab.start >= 0 && lab.end < 0) throw Error(name, place, "expected 'start end name', found a start time without an end time");
    if (lab.timed() && lab.end < lab.start)
      throw Error(name, place, "label ends (" + std::to_string(lab.end) + ") before it starts (" + std::to_string(lab.start) + ")");
    lab.name = std::string(tok[i++]);
    if (parse_double(lab.name)) throw Error(name, place, "expected a label name, found the number '" + lab.name + "'");
    if (i < tok.size()) {
      if (auto s = parse_double(tok[i])) {
        lab.score = *s;
        ++i;
      }
    }
    while (i < tok.size()) {
      AuxLabel aux{std::string(tok[i++]), std::nullopt};
      if (parse_double(aux.name)) throw Error(name, place, "unexpected number '" + aux.name + "' after the label's score");
      if (i < tok.size())
        if (auto s = parse_double(tok[i])) {
          aux.score = *s;
          ++i;
        }
      lab.aux.push_back(std::move(aux));
    }
    out.push_back(std::move(lab));
  }
  return out;
}

std::vector<Labels> parse_htk_label_alternatives(std::string_view text, const std::string& name, long first_line) {
  std::vector<Labels> out;
  TextLines lines(text, name, kNoComments, first_line);
  std::size_t start = 0;
  long start_line = first_line;
  auto take = [&](std::size_t end) { out.push_back(parse_htk_labels(text.substr(start, end - start), name, start_line)); };
  while (lines.next())
    if (lines.line() == "///") {
      take(lines.line_start());
      start = lines.line_end();
      start_line = lines.number() + 1;
    }
  take(text.size());
  return out;
}

std::string format_htk_label_alternatives(const Labels& first, const std::vector<Labels>& more) {
  std::string out = format_htk_labels(first);
  for (const Labels& a : more) out += "///\n" + format_htk_labels(a);
  return out;
}

Labels read_htk_labels(const std::string& path) { return parse_htk_labels(read_file(path), path); }

std::string format_htk_labels(const Labels& labels) {
  std::string out;
  for (const Label& lab : labels) {
    if (lab.timed()) out += std::to_string(lab.start) + " " + std::to_string(lab.end) + " ";
    out += lab.name;
    if (lab.score) out += " " + format_score(*lab.score);
    for (const AuxLabel& a : lab.aux) {
      out += " " + a.name;
      if (a.score) out += " " + format_score(*a.score);
    }
    out += "\n";
  }
  return out;
}

void write_htk_labels(const std::string& path, const Labels& labels) { write_file(path, format_htk_labels(labels)); }

}  // namespace glossa::io
