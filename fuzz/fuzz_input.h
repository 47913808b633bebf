// SPDX-License-Identifier: GPL-3.0-or-later
// What every fuzz target shares: the fuzzer's bytes as a file (for readers that take a path),
// and the one rule of the targets — a reader may refuse its input only with glossa::Error.
//
// Anything else that leaves a reader (another exception, a crash, a sanitizer report, a hang)
// is a finding: the exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "glossa/util/error.h"

namespace glossa::fuzz {

// The bytes written to one file per process and suffix (in /dev/shm when there is one);
// the same path every call, so nothing piles up.
std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& suffix);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Runs a reader; glossa::Error is the expected way to refuse. Returns true if it accepted.
template <class Read>
bool accepts(Read&& read) {
  try {
    read();
    return true;
  } catch (const glossa::Error&) {
    return false;
  }
}

// A property the accepted input must have (e.g. format -> parse gives the same thing back).
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz property failed: %s\n", what);
    std::abort();
  }
}

// For readers with a writer: if the text is accepted, what the writer makes of it must read
// back and be written the same again. parse(text, name) -> value; format(value) -> text.
template <class Parse, class Format>
void check_round_trip(std::string_view text, Parse&& parse, Format&& format) {
  using Value = decltype(parse(text, std::string()));
  Value first;
  if (!accepts([&] { first = parse(text, "input"); })) return;
  const std::string once = format(first);
  Value again;
  require(accepts([&] { again = parse(once, "formatted"); }), "the formatted text reads back");
  require(format(again) == once, "format -> parse -> format gives the same text");
}

// Targets that cover several small readers pick one with the first byte (modulo their count);
// the rest of the input goes to that reader. Seeds carry that byte in front (fuzz/make-seeds.sh).
struct Selected {
  unsigned which = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
inline Selected select(const std::uint8_t* data, std::size_t size, unsigned choices) {
  if (size == 0) return {0, data, 0};
  return {data[0] % choices, data + 1, size - 1};
}

}  // namespace glossa::fuzz
