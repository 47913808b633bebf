// SPDX-License-Identifier: GPL-3.0-or-later
// A Mandarin voice for the virtual speaker: tone-numbered pinyin through libespeak-ng's C API
// (voice cmn-latn-pinyin), with phone labels from espeak-ng's own phoneme events.
//
// Each syllable's espeak phonemes are split into the lexicon's initial and final: the first
// phoneme is the initial, the rest the final (a zero-initial syllable is all final). Pauses
// that espeak makes at punctuation become sp; other gaps between syllables (stop closures)
// belong to the next initial; silence padded at the two edges is sil.
//
// libespeak-ng keeps state from one text to the next (a prompt comes out slightly differently
// after different predecessors) and cannot be restarted in a process (espeak_Terminate then
// espeak_Initialize hangs in 1.51), so a speaker that must not depend on history speaks one
// utterance per process: pinyin2wav forks one for each prompt.
#pragma once

#include <string>
#include <vector>

#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"

namespace glossa::synth {

struct SpeakerOptions {
  std::string voice = "cmn-latn-pinyin";
  int rate = 16000;  // output sample rate, Hz
  int words_per_minute = 150;
  int pitch = 50;     // espeak 0-100
  double lead = 0.3;  // silence before and after the speech, seconds
  double tail = 0.3;
  double min_pause = 0.03;  // a shorter gap at punctuation is no pause
  std::string sil = "sil", sp = "sp";
};

struct SpokenUtterance {
  std::vector<float> samples;  // mono, at SpeakerOptions::rate
  io::Labels labels;           // covers exactly the samples
};

class PinyinSpeaker {
 public:
  // Initialises libespeak-ng with the voice; one PinyinSpeaker per process.
  PinyinSpeaker(const io::Lexicon& lexicon, SpeakerOptions options);
  // tokens: syllables with tone digits ("zhong1"), or punctuation (, . ? ! ;) for pauses.
  // words_per_minute overrides the option for this utterance when > 0. `name` locates errors.
  SpokenUtterance speak(const std::vector<std::string>& tokens, const std::string& name, int words_per_minute = 0) const;

 private:
  const io::Lexicon& lexicon_;
  SpeakerOptions o_;
  int espeak_rate_ = 0;
};

}  // namespace glossa::synth
