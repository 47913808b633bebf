// SPDX-License-Identifier: GPL-3.0-or-later
// hmmalign — forced alignment (HVite -a): each utterance's known phone sequence, timed by the
// best Viterbi path through its HMMs.
//
// In:  acoustic models (-H, e.g. monophones trained by hmminit/hmmrest on wav2feat MFCCs), an
//      HMM list, feature files (-S), and the transcripts: labels from an MLF (-I) or a folder
//      (-L, -X), times ignored; or pinyin (--pinyin prompts.tsv, "id <TAB> ... <TAB> pinyin",
//      spelt by --lexicon) framed by sil, with an optional --sp between syllables.
// Out: HTK labels, one MLF (-i) or a folder (-l), phone level, or state level with -f
//      ("start end NAME[s] [score] MODEL" as HTS's state alignments). Times in 100 ns.
//
// Example:
//   hmmalign -H am/hmmdefs -S test.scp --pinyin prompts.tsv --lexicon lexicon --sp sp -i aligned.mlf monophones
//   hmmalign -H am/hmmdefs -S test.scp -I phones.mlf -f -i states.mlf monophones
#include <chrono>
#include <cmath>
#include <map>

#include "cli/cli.h"
#include "glossa/hmm/forced_alignment.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/htk_config.h"
#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"
#include "glossa/io/mlf.h"
#include "glossa/io/prompts.h"
#include "glossa/io/script.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;
using namespace glossa::hmm;

struct Options {
  std::vector<std::string> mmfs, configs, feats;
  std::string hmmlist, script, mlf, label_dir, label_ext = "lab", pinyin, lexicon, out_mlf, out_dir, out_ext = "lab";
  std::string sp, sil = "sil";
  double beam = 0;  // 0 = no pruning
  bool states = false, scores = false, echo = false;
  int trace = 0;
};

// Pinyin transcripts by utterance id (the feature file's stem).
std::map<std::string, std::vector<std::string>> read_pinyin(const std::string& path) {
  std::map<std::string, std::vector<std::string>> out;
  for (const io::Prompt& p : io::read_prompts(path)) out[p.id] = io::pinyin_tokens(p.pinyin);
  return out;
}

class Transcripts {
 public:
  explicit Transcripts(const Options& o) : o_(o) {
    if (!o.pinyin.empty()) {
      if (o.lexicon.empty()) throw CLI::ValidationError("--pinyin", "needs --lexicon");
      pinyin_ = read_pinyin(o.pinyin);
      lexicon_ = io::read_lexicon(o.lexicon);
    } else {
      if (o.mlf.empty() && o.label_dir.empty()) throw CLI::ValidationError("-I", "give the transcripts: -I, -L or --pinyin");
      labels_.emplace(o.mlf, o.label_dir, o.label_ext);
    }
  }

  std::vector<AlignItem> sequence(const std::string& feat, const ModelList& list) const {
    if (labels_) {
      std::string source;
      return align_sequence(label_transcript(labels_->labels_for(feat, source), o_.sp), list, feat);
    }
    const std::string id = stem_of(feat);
    auto it = pinyin_.find(id);
    if (it == pinyin_.end()) throw Error(feat, "", "no transcript for '" + id + "' in " + o_.pinyin);
    return align_sequence(pinyin_transcript(it->second, lexicon_, o_.sil, o_.sp, o_.pinyin, "utterance " + id), list, feat);
  }

 private:
  const Options& o_;
  std::optional<LabelSource> labels_;
  std::map<std::string, std::vector<std::string>> pinyin_;
  io::Lexicon lexicon_;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  if (o.out_mlf.empty() == o.out_dir.empty()) throw CLI::ValidationError("-i", "give one of -i MLF or -l DIR");
  const auto cfg = io::read_htk_configs(o.configs);
  const auto natural = cfg.get_bool("NATURALREADORDER");
  const io::ByteOrder order = natural && *natural ? io::native_order() : io::ByteOrder::big;
  ModelSet set = read_mmfs(o.mmfs);
  set.require_positive_variances("alignment");
  ModelList list(set, read_hmm_list(o.hmmlist));
  Transcripts transcripts(o);
  std::vector<std::string> feats = o.feats;
  if (!o.script.empty())
    for (const auto& e : io::read_script(o.script, io::ScriptColumns::one)) feats.push_back(e.in);
  if (feats.empty()) throw CLI::ValidationError("-S", "no feature files: give -S or files after the HMM list");

  cli::Batch batch("hmmalign");
  io::Mlf mlf;
  double frames = 0, seconds = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& f : feats)
    batch.item([&] {
      io::ParamFile p = io::read_param_file(f, {order});
      check_features(p, set, f);
      std::vector<AlignItem> seq = transcripts.sequence(f, list);
      Alignment a = viterbi_align(set, seq, p, o.beam > 0 ? o.beam : std::numeric_limits<double>::infinity(), f);
      io::Labels labels = alignment_labels(a, seq, p.sample_period, {o.states, o.scores});
      if (o.trace > 0)
        cli::warn("hmmalign", f + ": " + std::to_string(p.frames()) + " frames, log likelihood per frame " +
                                  std::to_string(a.log_likelihood / static_cast<double>(p.frames())));
      frames += static_cast<double>(p.frames());
      seconds += static_cast<double>(p.frames()) * p.sample_period * 1e-7;
      if (!o.out_mlf.empty())
        mlf.entries.push_back({"*/" + stem_of(f) + "." + o.out_ext, std::move(labels), {}});
      else
        io::write_htk_labels(o.out_dir + "/" + stem_of(f) + "." + o.out_ext, labels);
    });
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.out_mlf.empty() && batch.done() > 0) io::write_mlf(o.out_mlf, mlf);
  if (batch.done() > 0)
    cli::warn("hmmalign", "aligned " + std::to_string(static_cast<long>(seconds)) + " s of speech at " +
                              std::to_string(static_cast<long>(seconds / std::max(elapsed, 1e-9))) + "x real time");
  return feats.size() == 1 && batch.errors() ? 1 : batch.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Forced alignment (HVite -a): phone sequences timed by the best Viterbi path.\n"
      "Usage: hmmalign -H MMF (-I MLF | -L DIR | --pinyin FILE --lexicon FILE) (-i MLF | -l DIR) -S list HMMLIST",
      "hmmalign"};
  app.add_option("HMMLIST", o.hmmlist, "HMM list")->required()->type_name("FILE");
  app.add_option("FEATS", o.feats, "feature files (or -S)")->type_name("FILE");
  app.add_option("-H", o.mmfs, "model file (MMF), repeatable")->required()->type_name("MMF")->allow_extra_args(false);
  app.add_option("-C", o.configs, "HTK configuration file (NATURALREADORDER)")->type_name("FILE")->allow_extra_args(false);
  app.add_option("-S", o.script, "script file of feature files")->type_name("FILE");
  app.add_option("-I", o.mlf, "transcripts: master label file")->type_name("MLF");
  app.add_option("-L", o.label_dir, "transcripts: label folder")->type_name("DIR");
  app.add_option("-X", o.label_ext, "transcript label extension")->capture_default_str();
  app.add_option("--pinyin", o.pinyin, "transcripts: prompts file 'id <TAB> [characters <TAB>] pinyin'")->type_name("FILE");
  app.add_option("--lexicon", o.lexicon, "with --pinyin: syllable -> phones")->type_name("FILE");
  app.add_option("--sp", o.sp, "optional short pause model: between syllables (--pinyin) or where labels name it")->type_name("NAME");
  app.add_option("--sil", o.sil, "with --pinyin: the silence at both ends")->capture_default_str();
  app.add_option("-t", o.beam, "pruning beam (log likelihood; 0 = none)")->capture_default_str()->check(CLI::Range(0.0, 1e10));
  app.add_flag("-f", o.states, "state-level alignment");
  app.add_flag("--scores", o.scores, "write log likelihoods");
  app.add_option("-i", o.out_mlf, "output MLF")->type_name("MLF");
  app.add_option("-l", o.out_dir, "output label folder")->type_name("DIR");
  app.add_option("-y", o.out_ext, "output label extension")->capture_default_str();
  app.add_option("-T", o.trace, "trace: 1 = each utterance")->capture_default_str();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
