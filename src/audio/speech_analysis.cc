// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/audio/speech_analysis.h"

#include <cmath>

#include "glossa/audio/sound_file.h"
#include "glossa/util/error.h"

namespace glossa::audio {

io::ParamFile analyse_sound_file(const std::string& in, const MfccConfig& m, const SoundInput& o) {
  Sound s = read_sound(in);
  if (s.channels != 1 && o.channel == 0)
    throw Error(in, "", std::to_string(s.channels) + " channels; give a mono file or choose one with --channel");
  if (o.channel > s.channels)
    throw Error(in, "", "--channel " + std::to_string(o.channel) + " but the file has " + std::to_string(s.channels));
  std::vector<float> mono(s.frames());
  const int c = o.channel > 0 ? o.channel - 1 : 0;
  for (std::size_t i = 0; i < mono.size(); ++i)
    mono[i] = s.samples[i * static_cast<std::size_t>(s.channels) + static_cast<std::size_t>(c)] * 32768.0f;
  double rate = s.rate;
  if (m.source_rate > 0) {
    const double want = 1.0e7 / m.source_rate;
    if (std::fabs(want - rate) > 0.5) {
      if (!o.resample)
        throw Error(in, "",
                    "sample rate " + std::to_string(s.rate) + " Hz, but the configuration (SOURCERATE) expects " +
                        std::to_string(std::lround(want)) + " Hz; convert it or add --resample");
      mono = resample_audio(mono, rate, want);
      rate = want;
    }
  }
  return compute_mfcc(mono, rate, m, in);
}

}  // namespace glossa::audio
