// SPDX-License-Identifier: GPL-3.0-or-later
// Output files that are either complete or absent.
//
// AtomicFile writes to a temporary name beside the target and renames it over the target on
// commit(); if it is destroyed without commit() (an exception, an early return) the temporary
// is removed, so a failed run never leaves a half-written file. The path "-" means stdout,
// which is written directly (a pipe cannot be taken back), as are devices and FIFOs
// (/dev/null, /dev/stdout, a named pipe), which a rename would replace with a plain file. SIGINT, SIGTERM, SIGHUP and SIGPIPE
// remove the temporaries of the files being written before the program dies of the signal.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace glossa {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path, bool binary = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }
  // Flush, check, and move into place. Throws glossa::Error if any write failed.
  void commit();

  const std::string& path() const { return path_; }
  std::FILE* stream() { return file_; }

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;
  bool direct_ = false;  // a device or FIFO: written in place
  bool failed_ = false;
  bool committed_ = false;
  int temp_slot_ = -1;  // in the signal handler's list of temporaries
};

// Writes bytes to path atomically ("-" = stdout).
void write_file(const std::string& path, std::string_view bytes);

// Reads a whole file ("-" = stdin) into memory; throws glossa::Error naming the file.
std::string read_file(const std::string& path);

}  // namespace glossa
