// SPDX-License-Identifier: GPL-3.0-or-later
// ARPA back-off bigrams (bigram2net -n). An accepted bigram must be written back in a form that
// reads the same, and make a network with its own words as the word list.
#include "fuzz_input.h"
#include "glossa/hmm/backoff_bigram.h"
#include "glossa/hmm/word_network.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::check_round_trip(
      fuzz::as_text(data, size),
      [](std::string_view t, const std::string& n) {
        hmm::BackoffBigram lm = hmm::parse_arpa_bigram(t, n);
        (void)fuzz::accepts([&] { (void)hmm::format_slf(hmm::network_from_bigram(lm, lm.words)); });
        return lm;
      },
      hmm::format_arpa_bigram);
  return 0;
}
