// SPDX-License-Identifier: GPL-3.0-or-later
// The label files lab2htk converts from: Praat TextGrids (selector 0) and "start end label"
// files in seconds (MOCHA, XRMB; selector 1). Accepted intervals never end before they start.
#include "fuzz_input.h"
#include "glossa/io/seconds_labels.h"
#include "glossa/io/textgrid.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = fuzz::select(data, size, 2);
  const auto text = fuzz::as_text(in.data, in.size);
  if (in.which == 0) {
    fuzz::accepts([&] {
      for (const auto& tier : io::parse_textgrid(text, "input").tiers)
        for (const auto& i : tier.items) fuzz::require(i.xmin <= i.xmax, "interval order");
    });
  } else {
    fuzz::accepts([&] {
      for (const auto& l : io::parse_seconds_labels(text, "input")) fuzz::require(l.start <= l.end, "label order");
    });
  }
  return 0;
}
