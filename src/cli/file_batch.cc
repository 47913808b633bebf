// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_batch.h"

#include <CLI/CLI.hpp>

#include "cli.h"
#include "glossa/io/script.h"

namespace glossa::io {

FileBatch::FileBatch(const std::vector<std::string>& args, const std::string& script, const std::string& names) {
  if (script.empty()) {
    if (args.size() != 2) throw CLI::ValidationError(names, "expected " + names + ", or -S list");
    pairs_.push_back({args[0], args[1]});
    return;
  }
  if (!args.empty()) throw CLI::ValidationError("-S", "give " + names + " or -S list, not both");
  from_script_ = true;
  for (const ScriptEntry& e : read_script(script, ScriptColumns::two)) pairs_.push_back({e.in, e.out});
}

int FileBatch::run(const std::string& program, const std::function<void(const FilePair&)>& work) const {
  if (!from_script_) {
    work(pairs_.front());
    return 0;
  }
  cli::Batch batch(program);
  for (const FilePair& p : pairs_) batch.item([&] { work(p); });
  return batch.finish();
}

}  // namespace glossa::io
