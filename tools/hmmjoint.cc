// SPDX-License-Identifier: GPL-3.0-or-later
// hmmjoint — the acoustic side of a joint acoustic-articulatory Gaussian per state.
//
// In:  trained articulatory models (-H, --list for a tied list), their training features
//      (-S) and labels (-I / -L), as hmmrest takes them, and frame-synchronous acoustic
//      features of the same utterances (--acoustic-scp: one file per line, in -S's order;
//      MFCCs at the articulatory frame rate).
// Out: DIR/joint: per state the acoustic mean and covariance and the acoustic-articulatory
//      cross-covariance, gathered along the models' forward-backward occupancies (the
//      E-step of hmmrest). mlpg --joint uses it to condition each state's articulatory
//      Gaussian on the aligned speech (--acoustic).
//
// Example:
//   hmmjoint -H final/hmmdefs -S ema.scp -I train.mlf --acoustic-scp mfc.scp -M joint phones
//   mlpg -H final/hmmdefs --joint joint/joint --acoustic utt.mfc -o utt.f32 utt.lab
#include <filesystem>
#include <iostream>

#include "cli/cli.h"
#include "cli/train_options.h"
#include "glossa/hmm/joint_model.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/script.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

struct Options {
  hmm::DataOptions data;
  hmm::BeamSwitch beam;
  std::vector<std::string> mmfs;
  std::string list, acoustic_scp, out_dir;
  double ridge = 0.1, min_occupancy = 200;
  bool echo = false;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  const hmm::ModelSet set = hmm::read_mmfs(o.mmfs);
  set.require_single_gaussian("the joint model");
  const hmm::ModelList list = o.list.empty() ? hmm::ModelList(set) : hmm::ModelList(set, hmm::read_hmm_list(o.list));
  const std::vector<hmm::Utterance> data = o.data.load(set, list, "hmmjoint", false);
  const std::vector<io::ScriptEntry> acoustic = io::read_script(o.acoustic_scp, io::ScriptColumns::one);
  if (acoustic.size() != data.size())
    throw Error(o.acoustic_scp, "",
                "lists " + std::to_string(acoustic.size()) + " acoustic files for " + std::to_string(data.size()) + " feature files (-S)");
  const io::ParamReadOptions read{o.data.byte_order()};
  const hmm::ForwardBackward fb(set, o.beam.beam().kind);
  std::optional<hmm::JointAccumulators> acc;
  io::ParamFile scratch;
  long long frames = 0, failed = 0;
  for (std::size_t u = 0; u < data.size(); ++u) {
    const io::ParamFile& feats = data[u].frames(scratch);
    const io::ParamFile y = io::read_param_file(acoustic[u].in, read);
    if (!acc) acc.emplace(set, y.dim, y.kind.to_string());
    if (y.dim != acc->acoustic_dim || y.kind.to_string() != acc->acoustic_kind)
      throw Error(acoustic[u].in, "",
                  "is " + y.kind.to_string() + " with " + std::to_string(y.dim) + " values a frame, the first file " + acc->acoustic_kind +
                      " with " + std::to_string(acc->acoustic_dim));
    if (y.sample_period != feats.sample_period)
      throw Error(acoustic[u].in, "",
                  "frame period " + std::to_string(y.sample_period) + " (100 ns), the features' " + std::to_string(feats.sample_period) +
                      ": the two must be frame-synchronous");
    const std::size_t longer = std::max(y.frames(), feats.frames()), shorter = std::min(y.frames(), feats.frames());
    if (longer - shorter > std::max<std::size_t>(10, longer / 20))
      throw Error(acoustic[u].in, "",
                  std::to_string(y.frames()) + " frames against " + std::to_string(feats.frames()) + " in " + data[u].path +
                      ": not the same utterance");
    if (hmm::accumulate_joint(set, fb, feats, data[u].models, y, o.beam.beam().width, *acc))
      frames += static_cast<long long>(shorter);
    else {
      ++failed;
      std::cerr << "hmmjoint: " << data[u].path << ": no alignment of its labels to its frames; skipped\n";
    }
  }
  if (!acc || frames == 0) throw Error("no utterance could be aligned");
  const hmm::JointModel joint = hmm::estimate_joint(*acc, o.ridge, o.min_occupancy);
  std::size_t with = 0;
  for (const auto& s : joint.states) with += s.occupancy > 0;
  std::filesystem::create_directories(o.out_dir);
  const std::string out = (std::filesystem::path(o.out_dir) / "joint").string();
  hmm::write_joint(out, set, joint);
  std::cerr << "hmmjoint: " << data.size() - static_cast<std::size_t>(failed) << " utterances, " << frames << " frames; " << with << " of "
            << set.states.size() << " states with an acoustic side (occupancy >= " << o.min_occupancy << "); wrote " << out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "The acoustic side of a joint acoustic-articulatory Gaussian per state.\n"
      "Usage: hmmjoint -H MMF [--list TIEDLIST] -S feats.scp (-I MLF | -L DIR) --acoustic-scp mfc.scp -M DIR",
      "hmmjoint"};
  o.data.add_to(app);
  o.beam.add_to(app);
  app.add_option("-H", o.mmfs, "articulatory models (repeatable)")->type_name("MMF")->allow_extra_args(false)->required();
  app.add_option("--list", o.list, "tied HMM list (logical physical)")->type_name("FILE");
  app.add_option("--acoustic-scp", o.acoustic_scp, "acoustic feature files, one per line, in -S's order")->type_name("FILE")->required();
  app.add_option("--ridge", o.ridge, "shrinkage: the acoustic variances' share added to S_yy's diagonal")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--min-occupancy", o.min_occupancy, "states seen less (frames) keep no acoustic side")
      ->capture_default_str()
      ->check(CLI::Range(2.0, 1e12));
  app.add_option("-M", o.out_dir, "output folder")->type_name("DIR")->required();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (o.data.script.empty()) throw CLI::ValidationError("-S", "the features' script file is required");
    return run(o, argc, argv);
  });
}
