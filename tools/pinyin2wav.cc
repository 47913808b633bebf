// SPDX-License-Identifier: GPL-3.0-or-later
// pinyin2wav — the virtual speaker's voice: tone-numbered pinyin to 16 kHz speech and phone labels.
//
// In:  pinyin ("lan2 ye4 chun1 wei1 rui2 , gui4 hua2 ."), or a prompts file of
//      "id <TAB> [characters <TAB>] pinyin" lines (data/mandarin/prompts.tsv).
// Out: mono 16-bit WAV (marked synthetic in its comment) and HTK labels of initials, finals,
//      sp at pauses and sil at the edges, timed by libespeak-ng's phoneme events.
//
// Example:
//   pinyin2wav -l recipes/mandarin/conf/lexicon "ni3 hao3 ." hello.wav hello.lab
//   pinyin2wav -l lexicon --prompts prompts.tsv --wav-dir wav --lab-dir lab
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cmath>
#include <filesystem>

#include "cli/cli.h"
#include "glossa/audio/sound_file.h"
#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"
#include "glossa/io/prompts.h"
#include "glossa/synth/pinyin_speaker.h"
#include "glossa/synth/random_stream.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;

const char* kSyntheticComment = "SYNTHETIC speech of the glossa virtual speaker (libespeak-ng, voice %s); not a recording";

struct Options {
  std::vector<std::string> args;
  std::string lexicon, prompts, wav_dir, lab_dir;
  synth::SpeakerOptions speaker;
  double rate_jitter = 0.05;
  std::uint64_t seed = 1;
};

void say(const synth::PinyinSpeaker& speaker, const Options& o, const std::string& id, const std::string& pinyin, const std::string& where,
         const std::string& wav, const std::string& lab) {
  synth::RandomStream r(o.seed, id, "speaking-rate");
  int wpm = static_cast<int>(std::lround(o.speaker.words_per_minute * (1.0 + o.rate_jitter * r.normal())));
  synth::SpokenUtterance u = speaker.speak(io::pinyin_tokens(pinyin), where, std::max(80, wpm));
  char comment[256];
  std::snprintf(comment, sizeof comment, kSyntheticComment, o.speaker.voice.c_str());
  // Labels first: a crash between the two leaves no WAV without labels behind.
  io::write_htk_labels(lab, u.labels);
  audio::write_wav(wav, u.samples, o.speaker.rate, comment);
}

int run(const Options& o, int argc, char** argv) {
  (void)argc;
  (void)argv;
  io::Lexicon lex = io::read_lexicon(o.lexicon);
  if (o.prompts.empty()) {
    if (o.args.size() != 3) throw CLI::ValidationError("PINYIN WAV LAB", "expected PINYIN WAV LAB, or --prompts");
    synth::PinyinSpeaker speaker(lex, o.speaker);
    say(speaker, o, stem_of(o.args[1]), o.args[0], "pinyin", o.args[1], o.args[2]);
    return 0;
  }
  if (!o.args.empty()) throw CLI::ValidationError("--prompts", "give a prompts file or PINYIN WAV LAB, not both");
  if (o.wav_dir.empty() || o.lab_dir.empty()) throw CLI::ValidationError("--prompts", "needs --wav-dir and --lab-dir");
  std::filesystem::create_directories(o.wav_dir);
  std::filesystem::create_directories(o.lab_dir);
  cli::Batch batch("pinyin2wav");
  for (const io::Prompt& p : io::read_prompts(o.prompts))
    batch.item([&] {
      // One process per utterance, so what espeak-ng says does not depend on what it said
      // before (pinyin_speaker.h); the child reports its own error.
      std::fflush(nullptr);
      pid_t pid = fork();
      if (pid < 0) throw Error(o.prompts, at_line(p.line), "cannot fork");
      if (pid == 0) {
        int rc = 0;
        try {
          synth::PinyinSpeaker speaker(lex, o.speaker);
          say(speaker, o, p.id, p.pinyin, o.prompts + ": " + at_line(p.line), o.wav_dir + "/" + p.id + ".wav",
              o.lab_dir + "/" + p.id + ".lab");
        } catch (const std::exception& e) {
          std::fprintf(stderr, "pinyin2wav: %s\n", e.what());
          rc = 1;
        }
        std::fflush(nullptr);
        _exit(rc);
      }
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw cli::Reported();
    });
  return batch.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Tone-numbered pinyin to 16 kHz speech and initial/final labels (libespeak-ng).\n"
      "Usage: pinyin2wav -l LEXICON PINYIN WAV LAB | pinyin2wav -l LEXICON --prompts FILE --wav-dir D --lab-dir D",
      "pinyin2wav"};
  app.add_option("ARGS", o.args, "PINYIN WAV LAB")->type_name("ARG");
  app.add_option("-l,--lexicon", o.lexicon, "syllable -> initial final (HTK dictionary format)")->required()->type_name("FILE");
  app.add_option("--prompts", o.prompts, "prompts file: id <TAB> [characters <TAB>] pinyin")->type_name("FILE");
  app.add_option("--wav-dir", o.wav_dir, "with --prompts: where <id>.wav go")->type_name("DIR");
  app.add_option("--lab-dir", o.lab_dir, "with --prompts: where <id>.lab go")->type_name("DIR");
  app.add_option("--voice", o.speaker.voice, "espeak-ng voice")->capture_default_str();
  app.add_option("--sample-rate", o.speaker.rate, "output rate in Hz")
      ->capture_default_str()
      ->check(CLI::IsMember({8000, 16000, 20000, 40000}));
  app.add_option("--wpm", o.speaker.words_per_minute, "speaking rate, espeak words per minute")
      ->capture_default_str()
      ->check(CLI::Range(80, 450));
  app.add_option("--rate-jitter", o.rate_jitter, "utterance-to-utterance rate variation (relative sd)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.3));
  app.add_option("--pitch", o.speaker.pitch, "espeak pitch 0-100")->capture_default_str()->check(CLI::Range(0, 100));
  app.add_option("--lead", o.speaker.lead, "silence before the speech, seconds")->capture_default_str()->check(CLI::Range(0.0, 5.0));
  app.add_option("--tail", o.speaker.tail, "silence after the speech, seconds")->capture_default_str()->check(CLI::Range(0.0, 5.0));
  app.add_option("--seed", o.seed, "seed of the rate variation")->capture_default_str();
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
