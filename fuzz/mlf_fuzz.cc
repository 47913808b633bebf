// SPDX-License-Identifier: GPL-3.0-or-later
// HTK master label files (-I). Accepted MLFs must be written back in a form that reads the same,
// and looking a path up must not fail.
#include "fuzz_input.h"
#include "glossa/io/mlf.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(
      fuzz::as_text(data, size),
      [](std::string_view t, const std::string& n) {
        io::Mlf mlf = io::parse_mlf(t, n);
        (void)mlf.find("/data/feat/utt_001.htk");
        return mlf;
      },
      io::format_mlf);
  return 0;
}
