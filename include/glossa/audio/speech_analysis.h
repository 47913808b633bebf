// SPDX-License-Identifier: GPL-3.0-or-later
// A sound file to HTK features, as HCopy does it: one channel at 16-bit scale, resampled to
// the configuration's SOURCERATE if asked, then the analysis of mfcc.h. What wav2feat does to
// one file.
//
//   audio::MfccConfig m = audio::mfcc_config(io::read_htk_configs({"mfcc.cfg"}), "mfcc.cfg");
//   io::ParamFile f = audio::analyse_sound_file("utt.wav", m, {});
#pragma once
#include <string>

#include "glossa/audio/mfcc.h"
#include "glossa/io/htk_param.h"

namespace glossa::audio {

struct SoundInput {
  int channel = 0;        // 1-based; 0: the file must be mono
  bool resample = false;  // convert a rate other than SOURCERATE's (else that is an error)
};

// Throws glossa::Error naming the file for a file it cannot read, a channel it lacks, or a
// rate the configuration does not expect.
io::ParamFile analyse_sound_file(const std::string& path, const MfccConfig& config, const SoundInput& input = {});

}  // namespace glossa::audio
