// SPDX-License-Identifier: GPL-3.0-or-later
// Audio files through libsndfile (WAV, FLAC, AIFF, ... whatever it reads), and sample-rate
// conversion through libsamplerate.
#pragma once

#include <string>
#include <vector>

namespace glossa::audio {

struct Sound {
  int rate = 0;
  int channels = 0;
  std::vector<float> samples;  // interleaved, full scale = 1
  std::size_t frames() const { return channels ? samples.size() / channels : 0; }
};

// Reads a sound file ("-" = stdin). Throws glossa::Error naming the file for an unreadable or
// unsupported file and for one without samples.
Sound read_sound(const std::string& path);

// Writes mono 16-bit PCM WAV atomically (complete or absent); comment goes into the file's
// INFO chunk (ICMT). Samples are clipped to [-1, 1].
void write_wav(const std::string& path, const std::vector<float>& mono, int rate, const std::string& comment);

// Band-limited sample-rate conversion (libsamplerate, SRC_SINC_MEDIUM_QUALITY); the output has
// round(n * to / from) samples.
std::vector<float> resample_audio(const std::vector<float>& mono, double from, double to);

}  // namespace glossa::audio
