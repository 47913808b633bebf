// SPDX-License-Identifier: GPL-3.0-or-later
// HTS/SPTK delta window files (mlpg -d, ema2feat). Accepted windows write back the same.
#include "fuzz_input.h"
#include "glossa/io/window.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(fuzz::as_text(data, size), io::parse_window, io::format_window);
  return 0;
}
