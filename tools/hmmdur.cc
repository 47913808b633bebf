// SPDX-License-Identifier: GPL-3.0-or-later
// hmmdur — state-duration models from state-level alignments (HTS's duration models).
//
// In:  state-level alignments of training data: an MLF (-I) or label files, as hmmalign -f
//      (or HSMMAlign) writes them: "start end model[k]" per state. Or, with models (-H, and
//      --list for a tied list), the features (-S) and their phone labels (-I / -L): each
//      phone aligned to its model inside its own frames (the labels' boundaries kept, as
//      generation from timed labels keeps them).
// Out: in -M DIR: durations.mmf, one model per model name whose one emitting state holds the
//      mean and variance of each state's duration in frames; durations.list, their names (the
//      HMM list for hhed-cluster); durations.stats, HERest's statistics format with the number
//      of examples as occupancy (for HHEd's RO and TB, so the duration models cluster with
//      their own trees and AU gives unseen contexts durations).
//
// Example:
//   hmmalign -f -H final/hmmdefs -I train.mlf -i states.mlf -S train.scp phones
//   hmmdur -I states.mlf -M dur
//   mlpg -H final/hmmdefs --dur-mmf dur/durations.mmf ... utt.lab
#include <filesystem>
#include <iostream>

#include "cli/cli.h"
#include "cli/train_options.h"
#include "glossa/hmm/mmf.h"
#include "glossa/hmm/state_durations.h"
#include "glossa/io/mlf.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

struct Options {
  hmm::DataOptions data;
  std::vector<std::string> mmfs;
  std::string list, out_dir;
  std::vector<std::string> labels;
  long long period = 50000;
  double floor = 0.01;
  bool echo = false;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  hmm::DurationTable table;
  long long phones = 0;
  if (!o.mmfs.empty()) {  // align each phone inside its own frames
    if (!o.labels.empty()) throw CLI::ValidationError("LABELS", "with -H, give the features with -S and their labels with -I or -L");
    const hmm::ModelSet models = hmm::read_mmfs(o.mmfs);
    models.require_single_gaussian("duration counting");
    const hmm::ModelList list = o.list.empty() ? hmm::ModelList(models) : hmm::ModelList(models, hmm::read_hmm_list(o.list));
    std::size_t skipped = 0;
    for (const hmm::Utterance& u : o.data.load(models, list, "hmmdur")) skipped += hmm::add_aligned_durations(models, u, table);
    if (skipped) std::cerr << "hmmdur: " << skipped << " phones shorter than their models passed over\n";
  } else {
    if (!o.data.script.empty()) throw CLI::ValidationError("-S", "features go with -H");
    if (o.data.mlf.empty() == o.labels.empty()) throw CLI::ValidationError("-I/LABELS", "give -I MLF or label files, not both");
    if (!o.data.mlf.empty()) {
      for (const auto& e : io::read_mlf(o.data.mlf).entries)
        hmm::add_state_durations(e.labels, o.period, table, o.data.mlf + ": " + e.pattern);
    } else {
      for (const auto& f : o.labels) hmm::add_state_durations(io::read_htk_labels(f), o.period, table, f);
    }
  }
  for (const auto& [name, c] : table) phones += static_cast<long long>(c.examples);
  const hmm::ModelSet set = hmm::duration_models(table, o.floor);
  std::filesystem::create_directories(o.out_dir);
  const std::filesystem::path d(o.out_dir);
  std::string list;
  for (const auto& m : set.models) list += m.name + "\n";
  hmm::write_mmf((d / "durations.mmf").string(), set);
  write_file((d / "durations.list").string(), list);
  hmm::write_duration_stats((d / "durations.stats").string(), table);
  std::cerr << "hmmdur: " << phones << " phones of " << set.models.size() << " models, " << set.vecsize() << " states each; wrote "
            << (d / "durations.mmf").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "State-duration models from state-level alignments (hmmalign -f).\n"
      "Usage: hmmdur (-I states.mlf | LABELS...) -M DIR\n"
      "       hmmdur -H MMF [--list TIEDLIST] -S feats.scp -I phones.mlf -M DIR",
      "hmmdur"};
  o.data.add_to(app);
  app.add_option("LABELS", o.labels, "state-level label files (or -I)")->type_name("FILE");
  app.add_option("-H", o.mmfs, "models: align each labelled phone inside its frames")->type_name("MMF")->allow_extra_args(false);
  app.add_option("--list", o.list, "with -H: tied HMM list")->type_name("FILE");
  app.add_option("-M", o.out_dir, "output folder")->type_name("DIR")->required();
  app.add_option("--period", o.period, "frame period in 100 ns")->capture_default_str()->check(CLI::Range(1LL, 100000000LL));
  app.add_option("--floor", o.floor, "variance floor in frames^2")->capture_default_str()->check(CLI::Range(1e-9, 1e9));
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
