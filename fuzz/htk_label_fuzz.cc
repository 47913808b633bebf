// SPDX-License-Identifier: GPL-3.0-or-later
// HTK label files (lab2htk's output; hmminit/hmmrest/hmmalign's input). Accepted labels must
// be written back in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/io/label.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(
      fuzz::as_text(data, size), [](std::string_view t, const std::string& n) { return io::parse_htk_labels(t, n); },
      io::format_htk_labels);
  return 0;
}
