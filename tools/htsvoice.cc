// SPDX-License-Identifier: GPL-3.0-or-later
// htsvoice — a trained system as an HTS voice (.htsvoice) for hts_engine API 1.10.
//
// In:  the models (-H, with --tree or --list as mlpg finds them), their state-duration models
//      (--dur-mmf, with --dur-tree or --dur-list), the windows (-w, one per window).
// Out: one .htsvoice file (-o): the articulatory stream with its windows, the duration models,
//      and their trees (docs/formats/htsvoice.md). hts_engine's HTS_Engine_load reads it; its
//      state sequence and parameter generation give what mlpg gives for the same labels.
//
// Example:
//   htsvoice -H tri/final/hmmdefs --tree tri/trees --dur-mmf tri/dur/tied/durations.mmf
//     --dur-tree tri/dur/trees -w win1 -w win2 -w win3 -o tongue.htsvoice
#include <iostream>

#include "cli/cli.h"
#include "glossa/gen/hts_voice.h"
#include "glossa/hmm/mmf.h"
#include "glossa/util/atomic_file.h"

namespace {

using namespace glossa;

struct Options {
  std::vector<std::string> mmfs, windows;
  std::string tree, list, dur_mmf, dur_tree, dur_list, out, stream = "EMA", comment;
  long long period = 50000;
};

int run(const Options& o) {
  if (!o.tree.empty() && !o.list.empty()) throw CLI::ValidationError("--tree/--list", "give one of them");
  if (!o.dur_tree.empty() && !o.dur_list.empty()) throw CLI::ValidationError("--dur-tree/--dur-list", "give one of them");
  const hmm::ModelSet models = hmm::read_mmfs(o.mmfs);
  const hmm::ModelSet durations = hmm::read_mmfs({o.dur_mmf});
  models.require_single_gaussian("the voice's writer");
  durations.require_single_gaussian("the voice's writer");
  tree::TreeSet trees, dur_trees;
  std::vector<hmm::HmmListEntry> list, dur_list;
  gen::VoiceSpec spec;
  spec.stream = {&models, nullptr, nullptr, o.mmfs.front()};
  spec.durations = {&durations, nullptr, nullptr, o.dur_mmf};
  if (!o.tree.empty()) spec.stream.trees = &(trees = tree::read_trees(o.tree));
  if (!o.list.empty()) spec.stream.list = &(list = hmm::read_hmm_list(o.list));
  if (!o.dur_tree.empty()) spec.durations.trees = &(dur_trees = tree::read_trees(o.dur_tree));
  if (!o.dur_list.empty()) spec.durations.list = &(dur_list = hmm::read_hmm_list(o.dur_list));
  for (const std::string& w : o.windows) spec.windows.push_back(io::read_window(w));
  spec.stream_name = o.stream;
  spec.period = o.period;
  spec.comment = o.comment;
  const std::string voice = gen::format_hts_voice(spec);
  write_file(o.out, voice);
  std::cerr << "htsvoice: " << models.models.size() << " models, " << durations.models.size() << " duration models; wrote " << o.out << " ("
            << voice.size() << " bytes)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "A trained system as an HTS voice for hts_engine API 1.10.\n"
      "Usage: htsvoice -H MMF [--tree TREES | --list TIEDLIST] --dur-mmf DUR [--dur-tree T | --dur-list L] -w WIN... -o VOICE",
      "htsvoice"};
  app.add_option("-H", o.mmfs, "model file (MMF), repeatable")->type_name("MMF")->required()->allow_extra_args(false);
  app.add_option("--tree", o.tree, "decision trees (HHEd ST format): how unseen contexts find their states")->type_name("FILE");
  app.add_option("--list", o.list, "tied HMM list (logical physical), without trees")->type_name("FILE");
  app.add_option("--dur-mmf", o.dur_mmf, "state-duration models (hmmdur)")->type_name("MMF")->required();
  app.add_option("--dur-tree", o.dur_tree, "decision trees of the duration models")->type_name("FILE");
  app.add_option("--dur-list", o.dur_list, "tied list of the duration models")->type_name("FILE");
  app.add_option("-w,--window", o.windows, "HTS window file, one per window, in the features' order")
      ->type_name("FILE")
      ->required()
      ->allow_extra_args(false);
  app.add_option("--period", o.period, "frame period in 100 ns")->capture_default_str()->check(CLI::Range(1LL, 100000000LL));
  app.add_option("--stream", o.stream, "the stream's name in the voice")->capture_default_str();
  app.add_option("--comment", o.comment, "the voice's COMMENT line");
  app.add_option("-o", o.out, "the .htsvoice file")->type_name("FILE")->required();
  return cli::run(app, argc, argv, [&] { return run(o); });
}
