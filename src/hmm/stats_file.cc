// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/stats_file.h"

#include <cstdio>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {

void write_stats_file(const std::string& path, const ModelSet& set, const std::vector<int>& models, const Accumulators& acc) {
  std::string out;
  char buf[64];
  int index = 0;
  for (int mi : models) {
    const Model& m = set.models[mi];
    std::snprintf(buf, sizeof buf, "%4d ", ++index);
    out += buf;
    out += "\"" + m.name + "\"";
    std::snprintf(buf, sizeof buf, " %4.0f", acc.examples[mi]);
    out += buf;
    for (int s : m.states) {
      std::snprintf(buf, sizeof buf, " %.6f", acc.occ[s]);
      out += buf;
    }
    out += "\n";
  }
  write_file(path, out);
}

StatsTable read_stats_file(const std::string& path) {
  StatsTable t;
  io::TextLines lines = io::TextLines::read(path);
  while (lines.next()) {
    const auto& tok = lines.fields();
    const std::string place = at_line(lines.number());
    if (tok.size() < 4 || !parse_int(tok[0])) lines.fail("expected 'index \"name\" examples occupancy...'");
    std::string name(tok[1]);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    ModelStats s;
    auto ex = parse_double(tok[2]);
    if (!ex || *ex < 0) throw Error(path, place, "expected a number of examples, found '" + std::string(tok[2]) + "'");
    s.examples = *ex;
    for (std::size_t i = 3; i < tok.size(); ++i) {
      auto v = parse_double(tok[i]);
      if (!v || *v < 0) throw Error(path, place, "expected an occupancy, found '" + std::string(tok[i]) + "'");
      s.occupancy.push_back(*v);
    }
    if (!t.emplace(name, std::move(s)).second) throw Error(path, place, "model \"" + name + "\" is listed twice");
  }
  if (t.empty()) throw Error(path, "", "no statistics in the file");
  return t;
}

}  // namespace glossa::hmm
