// SPDX-License-Identifier: GPL-3.0-or-later
// What every glossa program's main shares: option parsing, exit codes, batch accounting.
//
// Exit codes: 0 success, 1 runtime error (bad input, I/O), 2 usage error. Diagnostics go to
// stderr as "program: message", never to stdout, which carries data.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace glossa::cli {

// Parses argv into app, then runs body. Maps CLI11 parse errors to exit 2 (help to 0),
// glossa::Error and std::exception to "program: message" and exit 1.
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// HTK's switches that take the run of numbers after them (HERest's and HVite's -t f [i l]): the
// option takes the numbers that follow it, at most `most` of them, as HTK reads them, so that a
// file name after the numbers is not taken for one (run() hands the run on as one "f,i,l").
// A value that is no number is a usage error naming the option.
CLI::Option* add_number_run(CLI::App& app, const std::string& name, std::vector<double>& values, std::size_t most,
                            const std::string& description);

// HTK's -A: echo the command line to stderr.
void echo_command_line(int argc, char** argv);

// Prints "program: message" on stderr.
void warn(const std::string& program, const std::string& message);

// Thrown by a batch item whose error was already reported (e.g. by a child process).
struct Reported : std::exception {
  const char* what() const noexcept override { return "error already reported"; }
};

// Kaldi-style batch accounting: per-item failures are reported and counted, not fatal.
class Batch {
 public:
  explicit Batch(std::string program) : program_(std::move(program)) {}
  // Runs one item; a glossa::Error is reported and counted.
  void item(const std::function<void()>& work);
  int done() const { return done_; }
  int errors() const { return errors_; }
  // Prints "Done N files, M with errors" and returns the exit code: 1 if nothing succeeded.
  int finish() const;

 private:
  std::string program_;
  int done_ = 0;
  int errors_ = 0;
};

}  // namespace glossa::cli
