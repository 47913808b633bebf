// SPDX-License-Identifier: GPL-3.0-or-later
// The files a batch program works on, as HTK's tools take them: IN OUT on the command line,
// or an HTK script file (-S) of "IN OUT" pairs, one a line (HCopy's convention).
//
//   io::FileBatch files(o.args, o.script);           // usage error unless exactly one is given
//   return files.run("wav2feat", [&](const io::FilePair& f) { analyse(f.in, f.out); });
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace glossa::io {

struct FilePair {
  std::string in, out;
};

class FileBatch {
 public:
  // `args`: the program's positional files; `script`: the -S file ("" if none); `names`: what
  // the pair is called in usage errors ("IN OUT", "LAB OUT"). Throws CLI::ValidationError
  // (exit 2) unless there are two files and no script, or a script and no files; a script's
  // errors are glossa::Error (file, line).
  FileBatch(const std::vector<std::string>& args, const std::string& script, const std::string& names = "IN OUT");

  const std::vector<FilePair>& pairs() const { return pairs_; }
  bool from_script() const { return from_script_; }

  // Runs `work` on every pair. The command line's one pair runs alone: its error is the
  // program's (exit 1). A script's pairs run as HTK runs them: an error is reported with the
  // program's name and the next pair runs; "Done N files, M with errors" ends it, and the exit
  // status is 1 only if no pair succeeded.
  int run(const std::string& program, const std::function<void(const FilePair&)>& work) const;

 private:
  std::vector<FilePair> pairs_;
  bool from_script_ = false;
};

}  // namespace glossa::io
