// SPDX-License-Identifier: GPL-3.0-or-later
// HTK script files (-S): one file per line, or an "in out" pair per line (HCopy style).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

struct ScriptEntry {
  std::string in;
  std::string out;  // empty for one-column lines
  long line = 0;
};

enum class ScriptColumns { one, two, either };

// Blank lines are skipped; anything else must have the number of columns asked for.
std::vector<ScriptEntry> parse_script(std::string_view text, const std::string& name, ScriptColumns columns = ScriptColumns::either);
std::vector<ScriptEntry> read_script(const std::string& path, ScriptColumns columns = ScriptColumns::either);

}  // namespace glossa::io
