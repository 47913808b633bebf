// SPDX-License-Identifier: GPL-3.0-or-later
// HLEd edit scripts (mono2tri --led): a script that parses is applied to a small timed
// transcription, as mono2tri applies it.
#include "fuzz_input.h"
#include "glossa/tree/hled_editor.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tree::HledScript script;
  if (!fuzz::accepts([&] { script = tree::parse_hled_script(fuzz::as_text(data, size), "input"); })) return 0;
  io::Labels labels;
  long long t = 0;
  for (const char* name : {"sil", "m", "a", "sp", "a_i", "n", "sil"}) {
    labels.push_back({t, t + 100000, name, std::nullopt, {}});
    t += 100000;
  }
  fuzz::accepts([&] { (void)tree::apply_hled(script, labels); });
  return 0;
}
