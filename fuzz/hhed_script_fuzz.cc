// SPDX-License-Identifier: GPL-3.0-or-later
// HHEd edit scripts and question files (hhed-cluster's -s and the QS files of a recipe).
#include "fuzz_input.h"
#include "glossa/tree/hhed_script.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::accepts([&] { (void)tree::parse_hhed_script(fuzz::as_text(data, size), "input"); });
  fuzz::accepts([&] { (void)tree::parse_item_list(fuzz::as_text(data, size), "input"); });
  return 0;
}
