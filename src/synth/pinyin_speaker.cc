// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/synth/pinyin_speaker.h"

#include <cmath>
#include <cstring>

#include <espeak-ng/speak_lib.h>

#include "glossa/audio/sound_file.h"
#include "glossa/util/error.h"

namespace glossa::synth {

namespace {

struct PhonemeEvent {
  std::string phoneme;
  long long sample;  // at espeak's rate
  int text_position;
};

// espeak-ng calls back with audio and events; this collects both for one utterance.
struct Collector {
  std::vector<short> audio;
  std::vector<PhonemeEvent> phonemes;
  std::vector<int> word_positions;  // text position of each word event
  std::vector<long long> word_samples;
};
Collector* g_collector = nullptr;

int on_synth(short* wav, int n, espeak_EVENT* ev) {
  if (!g_collector) return 1;
  if (wav && n > 0) g_collector->audio.insert(g_collector->audio.end(), wav, wav + n);
  for (; ev && ev->type != espeakEVENT_LIST_TERMINATED; ++ev) {
    if (ev->type == espeakEVENT_PHONEME)
      g_collector->phonemes.push_back(
          {std::string(ev->id.string, strnlen(ev->id.string, sizeof ev->id.string)), ev->sample, ev->text_position});
    else if (ev->type == espeakEVENT_WORD) {
      g_collector->word_positions.push_back(ev->text_position);
      g_collector->word_samples.push_back(ev->sample);
    }
  }
  return 0;
}

bool is_pause_phoneme(const std::string& p) { return !p.empty() && p.front() == '_'; }

}  // namespace

namespace {
// Starts libespeak-ng with the voice; once per process (see pinyin_speaker.h).
int start_espeak(const SpeakerOptions& o) {
  static bool running = false;
  if (running) throw Error("libespeak-ng: one speaker per process (it cannot be restarted)");
  int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 200, nullptr, espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) throw Error("libespeak-ng: cannot initialise (is espeak-ng-data installed?)");
  running = true;
  espeak_SetSynthCallback(on_synth);
  if (espeak_SetVoiceByName(o.voice.c_str()) != EE_OK)
    throw Error("libespeak-ng: no voice '" + o.voice + "' (is espeak-ng-data installed?)");
  espeak_SetParameter(espeakPITCH, o.pitch, 0);
  return rate;
}
}  // namespace

PinyinSpeaker::PinyinSpeaker(const io::Lexicon& lexicon, SpeakerOptions options) : lexicon_(lexicon), o_(std::move(options)) {
  espeak_rate_ = start_espeak(o_);
}

SpokenUtterance PinyinSpeaker::speak(const std::vector<std::string>& tokens, const std::string& name, int words_per_minute) const {
  // The text espeak reads, and where each syllable starts in it (1-based, as espeak counts).
  std::string text;
  struct Syllable {
    std::string token;
    const std::vector<std::string>* phones;
    int position;
    bool pause_before;
  };
  std::vector<Syllable> syllables;
  bool pause = false;
  for (const std::string& t : tokens) {
    if (!text.empty()) text += ' ';
    if (io::is_pinyin_pause(t)) {
      text += t;
      pause = true;
      continue;
    }
    io::PinyinSyllable s = io::split_tone(t);
    if (s.tone < 1 || s.tone > 5) throw Error(name, "syllable '" + t + "'", "expected pinyin with a tone digit 1-5");
    const auto* phones = lexicon_.find(s.base);
    if (!phones) throw Error(name, "syllable '" + t + "'", "not in the lexicon");
    syllables.push_back({t, phones, static_cast<int>(text.size()) + 1, pause});
    pause = false;
    text += t;
  }
  if (syllables.empty()) throw Error(name, "", "no syllables to speak");

  Collector c;
  g_collector = &c;
  espeak_SetParameter(espeakRATE, words_per_minute > 0 ? words_per_minute : o_.words_per_minute, 0);
  espeak_ERROR e = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  if (e == EE_OK) e = espeak_Synchronize();
  g_collector = nullptr;
  if (e != EE_OK || c.audio.empty()) throw Error(name, "", "libespeak-ng produced no speech");

  // Phonemes of each syllable: those whose text position falls inside the syllable's token.
  const long long total = static_cast<long long>(c.audio.size());
  struct Span {
    long long start, end;
  };
  std::vector<std::vector<Span>> spans(syllables.size());
  for (std::size_t i = 0; i < c.phonemes.size(); ++i) {
    const PhonemeEvent& p = c.phonemes[i];
    if (is_pause_phoneme(p.phoneme)) continue;
    long long end = i + 1 < c.phonemes.size() ? c.phonemes[i + 1].sample : total;
    if (end <= p.sample) continue;
    for (std::size_t k = 0; k < syllables.size(); ++k) {
      int from = syllables[k].position, to = from + static_cast<int>(syllables[k].token.size());
      if (p.text_position >= from && p.text_position < to) {
        spans[k].push_back({p.sample, end});
        break;
      }
    }
  }

  // espeak samples -> output samples, with the lead silence in front.
  const double ratio = static_cast<double>(o_.rate) / espeak_rate_;
  const long long lead = std::llround(o_.lead * o_.rate);
  auto out_sample = [&](long long s) { return lead + std::llround(static_cast<double>(s) * ratio); };
  const long long htk_per_sample = 10000000LL / o_.rate;
  if (htk_per_sample * o_.rate != 10000000LL) throw Error("--rate must divide 10 MHz (HTK's 100 ns units)");

  std::vector<float> speech(c.audio.size());
  for (std::size_t i = 0; i < speech.size(); ++i) speech[i] = static_cast<float>(c.audio[i]) / 32768.0f;
  std::vector<float> body = audio::resample_audio(speech, espeak_rate_, o_.rate);
  SpokenUtterance out;
  out.samples.assign(static_cast<std::size_t>(lead), 0.0f);
  out.samples.insert(out.samples.end(), body.begin(), body.end());
  out.samples.resize(out.samples.size() + static_cast<std::size_t>(std::llround(o_.tail * o_.rate)), 0.0f);
  const long long n_out = static_cast<long long>(out.samples.size());

  // Labels in output samples, then in 100 ns.
  struct Seg {
    long long start, end;
    std::string name;
  };
  std::vector<Seg> segs;
  const long long min_pause = std::llround(o_.min_pause * o_.rate);
  for (std::size_t k = 0; k < syllables.size(); ++k) {
    const auto& sp = spans[k];
    if (sp.empty()) throw Error(name, "syllable '" + syllables[k].token + "'", "espeak-ng made no phonemes for it");
    const long long a = out_sample(sp.front().start), b = out_sample(sp.back().end);
    long long start = a;
    if (!segs.empty()) {
      // A pause at punctuation is sp; any other gap is the closure of the coming initial.
      if (syllables[k].pause_before && a - segs.back().end >= min_pause)
        segs.push_back({segs.back().end, a, o_.sp});
      else
        start = segs.back().end;
    }
    const auto& phones = *syllables[k].phones;
    // The first len-1 lexicon phones take one espeak phoneme each; the last takes the rest.
    // Fewer espeak phonemes than phones: split the syllable evenly.
    std::vector<long long> cuts{start};
    if (sp.size() >= phones.size()) {
      for (std::size_t j = 1; j < phones.size(); ++j) cuts.push_back(out_sample(sp[j].start));
    } else {
      for (std::size_t j = 1; j < phones.size(); ++j)
        cuts.push_back(a + (b - a) * static_cast<long long>(j) / static_cast<long long>(phones.size()));
    }
    cuts.push_back(b);
    for (std::size_t j = 0; j < phones.size(); ++j) segs.push_back({cuts[j], cuts[j + 1], phones[j]});
  }
  if (segs.front().start > 0) segs.insert(segs.begin(), {0, segs.front().start, o_.sil});
  if (segs.back().end < n_out) segs.push_back({segs.back().end, n_out, o_.sil});
  segs.back().end = n_out;
  for (const Seg& s : segs) {
    if (s.end <= s.start) throw Error(name, "phone '" + s.name + "'", "espeak-ng timing gives it no duration");
    io::Label l;
    l.start = s.start * htk_per_sample;
    l.end = s.end * htk_per_sample;
    l.name = s.name;
    out.labels.push_back(std::move(l));
  }
  return out;
}

}  // namespace glossa::synth
