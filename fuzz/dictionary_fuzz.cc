// SPDX-License-Identifier: GPL-3.0-or-later
// HTK pronunciation dictionaries. An accepted dictionary must be written in a form that reads
// the same.
#include "fuzz_input.h"
#include "glossa/hmm/dictionary.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(fuzz::as_text(data, size), hmm::parse_dictionary, hmm::format_dictionary);
  return 0;
}
