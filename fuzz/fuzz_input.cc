// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_input.h"

#include <unistd.h>
#include <fstream>
#include <map>

namespace glossa::fuzz {

std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  static std::map<std::string, std::string> paths;
  auto& path = paths[suffix];
  if (path.empty()) {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    path = std::string(dir) + "/glossa-fuzz-" + std::to_string(getpid()) + suffix;
    std::atexit([] {
      for (auto& [s, p] : paths) std::remove(p.c_str());
    });
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

}  // namespace glossa::fuzz
