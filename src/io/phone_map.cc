// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/phone_map.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/error.h"

namespace glossa::io {

PhoneMap read_phone_map(const std::string& path) {
  PhoneMap m;
  TextLines lines = TextLines::read(path, kHashComments);
  while (lines.next()) {
    if (lines.size() != 2) lines.fail("expected 'from to'");
    if (!m.table.emplace(std::string(lines[0]), std::string(lines[1])).second)
      lines.fail("phone '" + std::string(lines[0]) + "' is mapped twice");
  }
  return m;
}

Labels apply_phone_map(const Labels& labels, const PhoneMap& map, const std::string& source) {
  Labels out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Label lab = labels[i];
    auto it = map.table.find(lab.name);
    if (it == map.table.end()) {
      if (map.strict) throw Error(source, "label " + std::to_string(i + 1), "phone '" + lab.name + "' is not in the map");
    } else if (it->second == "-") {
      continue;
    } else {
      lab.name = it->second;
    }
    out.push_back(std::move(lab));
  }
  return out;
}

Labels merge_repeats(const Labels& labels) {
  Labels out;
  for (const Label& lab : labels) {
    if (!out.empty() && out.back().name == lab.name && out.back().timed() && lab.timed() && out.back().end == lab.start) {
      out.back().end = lab.end;
      continue;
    }
    out.push_back(lab);
  }
  return out;
}

}  // namespace glossa::io
