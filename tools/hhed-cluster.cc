// SPDX-License-Identifier: GPL-3.0-or-later
// hhed-cluster — HHEd for triphones: clone, tie, cluster states by decision trees, synthesise
// unseen models, compact, save and load trees.
//
// In:  models (-H, repeatable), an HHEd edit script, the HMM list of the models to load.
// Out: the edited MMF (-w FILE, or -M DIR/<name of the first -H>); the script's own outputs
//      (CO's tied list, ST's trees). Progress and TB's leaf counts on stderr.
//
// Commands (hhed_script.h): CL TI LS RO QS TB AU CO ST LT SH TR MU. With -m, TB's threshold is
// replaced by HTS's MDL rule, alpha (-a) * 1/2 * (2 x vector size) * ln(root occupancy).
// Configuration (-C, HHEd's keys): TREEMERGE (T) merges similar leaves after a tree is grown.
//
// Example (the usual triphone step after hmmrest -s stats on the cloned models):
//   hhed-cluster -H hmm5/hmmdefs -M hmm6 tree.hed triphones
#include <filesystem>
#include <iostream>

#include "cli/cli.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/htk_config.h"
#include "glossa/tree/hhed_editor.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

struct Options {
  std::vector<std::string> mmfs, configs;
  std::string out_file, out_dir, script, list;
  bool mdl = false, echo = false;
  double alpha = 1.0;
  int trace = 0;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  if (o.out_file.empty() == o.out_dir.empty()) throw CLI::ValidationError("-w/-M", "give -w FILE or -M DIR");
  const auto commands = tree::read_hhed_script(o.script);  // a bad script fails before any work
  hmm::ModelSet set = hmm::read_mmfs(o.mmfs);
  const io::HtkConfig config = io::read_htk_configs(o.configs);
  tree::EditorOptions eo{o.mdl, o.alpha, config.get_bool("TREEMERGE").value_or(true), o.trace};
  tree::HhedEditor editor(set, hmm::read_hmm_list(o.list), eo, std::cerr);
  editor.run(commands, o.script);
  if (const std::string l = editor.leaves_per_state(); !l.empty()) std::cerr << "hhed-cluster: clustered " << l << "\n";
  std::string out = o.out_file;
  if (out.empty()) {
    std::filesystem::create_directories(o.out_dir);
    out = (std::filesystem::path(o.out_dir) / std::filesystem::path(o.mmfs.front()).filename()).string();
  }
  hmm::write_mmf(out, set);
  std::cerr << "hhed-cluster: wrote " << out << ": " << set.models.size() << " models, " << set.states.size() << " states\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "HHEd's clustering subset: CL TI LS RO QS TB AU CO ST LT SH MU.\n"
      "Usage: hhed-cluster [-H MMF]... (-w OUT | -M DIR) EDIT.hed HMMLIST",
      "hhed-cluster"};
  app.add_option("-C", o.configs, "HTK configuration file (TREEMERGE), repeatable")->type_name("CONFIG")->allow_extra_args(false);
  app.add_option("-H", o.mmfs, "model file, repeatable")->type_name("MMF")->required()->allow_extra_args(false);
  app.add_option("-w", o.out_file, "write the edited models to this file")->type_name("FILE");
  app.add_option("-M", o.out_dir, "write the edited models into this folder")->type_name("DIR");
  app.add_option("EDIT", o.script, "HHEd edit script")->required()->type_name("FILE");
  app.add_option("HMMLIST", o.list, "models to load")->required()->type_name("FILE");
  app.add_flag("-m", o.mdl, "TB stops by HTS's MDL rule instead of its threshold");
  app.add_option("-a", o.alpha, "MDL factor alpha")->capture_default_str()->check(CLI::Range(0.0, 1000.0));
  app.add_option("-T", o.trace, "trace level")->capture_default_str();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
