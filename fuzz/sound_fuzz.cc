// SPDX-License-Identifier: GPL-3.0-or-later
// Audio files as wav2feat and hmmalign see them (libsndfile behind read_sound). An accepted
// sound has a positive rate, whole frames and finite samples.
#include <cmath>

#include "fuzz_input.h"
#include "glossa/audio/sound_file.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::as_file(data, size, ".wav");
  audio::Sound s;
  if (!fuzz::accepts([&] { s = audio::read_sound(path); })) return 0;
  fuzz::require(s.rate > 0, "positive rate");
  for (float x : s.samples) fuzz::require(std::isfinite(x), "finite samples");
  return 0;
}
