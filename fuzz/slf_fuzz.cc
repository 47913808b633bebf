// SPDX-License-Identifier: GPL-3.0-or-later
// SLF word networks (HTK's lattice format). An accepted network must be written in a form that
// reads the same, and the recogniser's checks of it must end in a verdict.
#include "fuzz_input.h"
#include "glossa/hmm/word_network.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(
      fuzz::as_text(data, size),
      [](std::string_view t, const std::string& n) {
        hmm::WordNetwork net = hmm::parse_slf(t, n);
        (void)fuzz::accepts([&] { hmm::check_recognition_network(net, n); });
        return net;
      },
      [](const hmm::WordNetwork& net) { return hmm::format_slf(net); });
  return 0;
}
