// SPDX-License-Identifier: GPL-3.0-or-later
// HHEd tree files (ST/LT; hhed-cluster writes them, mlpg reads them). Accepted trees write back
// in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/tree/decision_tree.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(fuzz::as_text(data, size), tree::parse_trees, tree::format_trees);
  return 0;
}
