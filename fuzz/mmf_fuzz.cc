// SPDX-License-Identifier: GPL-3.0-or-later
// HTK master macro files (-H): every program that reads models; mixtures, streams, MSD and
// tying at every level. An accepted MMF must pass the model set's own consistency check and
// write back in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/hmm/mmf.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(
      fuzz::as_text(data, size),
      [](std::string_view t, const std::string& n) {
        hmm::ModelSet set;
        hmm::parse_mmf(t, n, set);
        set.check();
        return set;
      },
      hmm::format_mmf);
  return 0;
}
