// SPDX-License-Identifier: GPL-3.0-or-later
// HTK's speech analysis as HCopy does it: MFCC (and FBANK) with energy, C0, deltas, accelerations.
//
// The configuration keys and their defaults are HTK's (HTK Book, ch. 5): TARGETKIND, TARGETRATE,
// WINDOWSIZE, PREEMCOEF, USEHAMMING, NUMCHANS, NUMCEPS, CEPLIFTER, ENORMALISE, ESCALE, SILFLOOR,
// RAWENERGY, ZMEANSOURCE, LOFREQ, HIFREQ, USEPOWER, DELTAWINDOW, ACCWINDOW, ADDDITHER, SOURCERATE.
// Per frame: zero mean (ZMEANSOURCE), raw energy, pre-emphasis (HTK's form: s[0] *= 1 - k),
// Hamming window, FFT (FFTW, next power of two) magnitudes (or powers: USEPOWER), HTK's mel
// filterbank (mel = 1127 ln(1 + f/700), triangles over FFT bins 2..N/2), log floored at 1, DCT
// with sqrt(2/NUMCHANS), sinusoidal lifter. Then energy normalisation over the utterance, and
// regression deltas (edge frames repeated; accelerations are the deltas of the deltas).
// Output order in a frame: c1..cN, C0, E, then the same for Δ and Δ².
#pragma once

#include <string>
#include <vector>

#include "glossa/io/htk_config.h"
#include "glossa/io/htk_param.h"
#include "glossa/util/error.h"

namespace glossa::audio {

struct MfccConfig {
  io::ParamKind kind = io::ParamKind::parse("MFCC");
  double target_rate = 100000;  // 100 ns (10 ms)
  double window_size = 256000;  // 100 ns
  double preemphasis = 0.97;
  bool hamming = true;
  int num_chans = 20;
  int num_ceps = 12;
  double lifter = 22;
  bool enormalise = true;
  double escale = 0.1;
  double silfloor = 50;  // dB
  bool raw_energy = true;
  bool zmean_source = false;
  double lofreq = -1, hifreq = -1;
  bool use_power = false;
  int delta_window = 2, acc_window = 2;
  double dither = 0;       // ADDDITHER: uniform noise of this amplitude (16-bit units)
  double source_rate = 0;  // SOURCERATE, 100 ns; 0 = accept the file's rate

  int static_dim() const;  // cepstra (or channels) + C0 + E
  int dim() const { return static_dim() * kind.blocks(); }
};

// Reads the keys above; unknown kinds, bad numbers and unsupported qualifiers (_N, _C, _K and
// bases other than MFCC and FBANK) are errors naming `where`.
MfccConfig mfcc_config(const io::HtkConfig& config, const std::string& where);

// samples at 16-bit scale (as HTK reads a 16-bit file: integers -32768..32767), mono.
// Throws glossa::Error naming `name` when the audio is shorter than one window.
io::ParamFile compute_mfcc(const std::vector<float>& samples, double sample_rate, const MfccConfig& config, const std::string& name);

}  // namespace glossa::audio
