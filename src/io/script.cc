#include "glossa/io/script.h"

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

std::vector<ScriptEntry> parse_script(std::string_view text, const std::string& name,
                                      ScriptColumns columns) {
  std::vector<ScriptEntry> out;
  LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    auto tok = split_blanks(line);
    if (tok.empty()) continue;
    const std::string place = at_line(lines.number());
    if (tok.size() > 2)
      throw Error(name, place, "expected one path or an 'in out' pair, found " +
                                   std::to_string(tok.size()) + " fields");
    if (columns == ScriptColumns::two && tok.size() != 2)
      throw Error(name, place, "expected an 'in out' pair of paths");
    if (columns == ScriptColumns::one && tok.size() != 1)
      throw Error(name, place, "expected one path per line");
    out.push_back({std::string(tok[0]), tok.size() == 2 ? std::string(tok[1]) : std::string(),
                   lines.number()});
  }
  return out;
}

std::vector<ScriptEntry> read_script(const std::string& path, ScriptColumns columns) {
  return parse_script(read_file(path), path, columns);
}

}  // namespace glossa::io
