// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/script.h"

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"

namespace glossa::io {

std::vector<ScriptEntry> parse_script(std::string_view text, const std::string& name, ScriptColumns columns) {
  std::vector<ScriptEntry> out;
  TextLines lines(text, name);
  while (lines.next()) {
    if (lines.size() > 2) lines.fail("expected one path or an 'in out' pair, found " + std::to_string(lines.size()) + " fields");
    if (columns == ScriptColumns::two && lines.size() != 2) lines.fail("expected an 'in out' pair of paths");
    if (columns == ScriptColumns::one && lines.size() != 1) lines.fail("expected one path per line");
    out.push_back({std::string(lines[0]), lines.size() == 2 ? std::string(lines[1]) : std::string(), lines.number()});
  }
  return out;
}

std::vector<ScriptEntry> read_script(const std::string& path, ScriptColumns columns) {
  return parse_script(read_file(path), path, columns);
}

}  // namespace glossa::io
