// SPDX-License-Identifier: GPL-3.0-or-later
// Contour stacks (mrcontour2mesh's input, mesh2contours' output). Accepted stacks write back in
// a form that reads the same.
#include "fuzz_input.h"
#include "glossa/mesh/contour_stack.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(fuzz::as_text(data, size), mesh::parse_contours, mesh::format_contours);
  return 0;
}
