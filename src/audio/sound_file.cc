// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/audio/sound_file.h"

#include <unistd.h>
#include <cmath>
#include <cstdio>

#include <samplerate.h>
#include <sndfile.h>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::audio {

Sound read_sound(const std::string& path) {
  SF_INFO info{};
  SNDFILE* f = path == "-" ? sf_open_fd(STDIN_FILENO, SFM_READ, &info, 0) : sf_open(path.c_str(), SFM_READ, &info);
  if (!f) throw Error(path, "", std::string("cannot read as audio: ") + sf_strerror(nullptr));
  Sound s;
  s.rate = info.samplerate;
  s.channels = info.channels;
  if (info.frames > 0 && info.frames < (1LL << 34)) s.samples.resize(static_cast<std::size_t>(info.frames) * info.channels);
  sf_count_t got = s.samples.empty() ? 0 : sf_readf_float(f, s.samples.data(), info.frames);
  sf_close(f);
  if (got <= 0) throw Error(path, "", "no audio samples");
  s.samples.resize(static_cast<std::size_t>(got) * info.channels);
  for (float v : s.samples)
    if (!std::isfinite(v)) throw Error(path, "", "audio sample is not a finite number");
  return s;
}

void write_wav(const std::string& path, const std::vector<float>& mono, int rate, const std::string& comment) {
  if (path == "-") throw Error(path, "", "WAV output needs a file, not stdout");
  AtomicFile out(path);
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  std::fflush(out.stream());
  SNDFILE* f = sf_open_fd(fileno(out.stream()), SFM_WRITE, &info, 0);
  if (!f) throw Error(path, "", std::string("cannot write WAV: ") + sf_strerror(nullptr));
  if (!comment.empty()) sf_set_string(f, SF_STR_COMMENT, comment.c_str());
  std::vector<short> pcm(mono.size());
  for (std::size_t i = 0; i < mono.size(); ++i) {
    float v = std::fmax(-1.0f, std::fmin(1.0f, mono[i]));
    pcm[i] = static_cast<short>(std::lrint(v * 32767.0f));
  }
  sf_count_t put = sf_write_short(f, pcm.data(), static_cast<sf_count_t>(pcm.size()));
  int rc = sf_close(f);
  if (put != static_cast<sf_count_t>(pcm.size()) || rc != 0) throw Error(path, "", "write failed");
  std::fseek(out.stream(), 0, SEEK_END);  // libsndfile wrote through the descriptor
  out.commit();
}

std::vector<float> resample_audio(const std::vector<float>& mono, double from, double to) {
  if (from == to) return mono;
  const double ratio = to / from;
  const auto n_out = static_cast<std::size_t>(std::llround(static_cast<double>(mono.size()) * ratio));
  std::vector<float> out(n_out + 64);
  SRC_DATA d{};
  d.data_in = mono.data();
  d.input_frames = static_cast<long>(mono.size());
  d.data_out = out.data();
  d.output_frames = static_cast<long>(out.size());
  d.src_ratio = ratio;
  if (int e = src_simple(&d, SRC_SINC_MEDIUM_QUALITY, 1)) throw Error(std::string("resampling: ") + src_strerror(e));
  out.resize(static_cast<std::size_t>(d.output_frames_gen));
  out.resize(n_out, 0.0f);  // pad the filter's tail so the length is exact
  return out;
}

}  // namespace glossa::audio
