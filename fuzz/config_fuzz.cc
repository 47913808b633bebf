// SPDX-License-Identifier: GPL-3.0-or-later
// The text configuration files, by selector: HTK configs (0; -C of wav2feat), pronunciation
// lexicons and the pinyin prompts spelled with them (1; hmmalign, pinyin2wav), articulation
// configurations (2; emasynth).
#include "fuzz_input.h"
#include "glossa/io/htk_config.h"
#include "glossa/io/lexicon.h"
#include "glossa/synth/articulation.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = fuzz::select(data, size, 3);
  const auto text = fuzz::as_text(in.data, in.size);
  if (in.which == 0) {
    const std::string path = fuzz::as_file(in.data, in.size, ".conf");
    fuzz::accepts([&] {
      const auto config = io::read_htk_config(path);
      for (const auto& entry : config.values) fuzz::accepts([&] { (void)config.get_bool(entry.first); });
    });
  } else if (in.which == 1) {
    fuzz::accepts([&] {
      const auto lex = io::parse_lexicon(text, "input");
      for (const auto& [word, prons] : lex.entries) fuzz::require(!prons.empty(), "every word has a pronunciation");
    });
    fuzz::accepts([&] {
      for (const auto& token : io::pinyin_tokens(text)) fuzz::accepts([&] { (void)io::split_tone(token); });
    });
  } else {
    fuzz::accepts([&] { (void)synth::parse_articulation(text, "input"); });
  }
  return 0;
}
