// SPDX-License-Identifier: GPL-3.0-or-later
#include "train_options.h"

#include "cli.h"

#include <iostream>

#include "glossa/io/htk_config.h"
#include "glossa/io/script.h"
#include "glossa/util/error.h"

namespace glossa::hmm {

void DataOptions::add_to(CLI::App& app) {
  app.add_option("-C", configs, "HTK configuration file (NATURALREADORDER)")->type_name("FILE")->allow_extra_args(false);
  app.add_option("-S", script, "script file of feature files")->type_name("FILE");
  app.add_option("-I", mlf, "master label file")->type_name("MLF");
  app.add_option("-L", label_dir, "label folder")->type_name("DIR");
  app.add_option("-X", label_ext, "label file extension")->capture_default_str();
}

io::ByteOrder DataOptions::byte_order() const {
  auto cfg = io::read_htk_configs(configs);
  auto natural = cfg.get_bool("NATURALREADORDER");
  return natural && *natural ? io::native_order() : io::ByteOrder::big;
}

std::vector<std::string> DataOptions::feature_files() const {
  if (script.empty()) throw CLI::ValidationError("-S", "training needs a script file of feature files");
  std::vector<std::string> out;
  for (const auto& e : io::read_script(script, io::ScriptColumns::one)) out.push_back(e.in);
  if (out.empty()) throw Error(script, "", "no feature files");
  return out;
}

std::vector<Utterance> DataOptions::load(const ModelSet& set, const ModelList& list, const std::string& program, bool keep_frames) const {
  const LabelSource labels(mlf, label_dir, label_ext);
  const io::ByteOrder order = byte_order();
  std::vector<Utterance> out;
  int bad = 0;
  for (const std::string& f : feature_files()) {
    try {
      out.push_back(load_utterance(f, labels, set, list, order));
      if (!keep_frames) out.back().release_frames();
    } catch (const Error& e) {
      if (++bad <= 10) std::cerr << program << ": " << e.what() << "\n";
    }
  }
  if (bad > 10) std::cerr << program << ": ... and " << bad - 10 << " more\n";
  if (bad) throw Error(script, "", std::to_string(bad) + " of " + std::to_string(bad + out.size()) + " files failed to load (above)");
  return out;
}

void UpdateSwitches::add_to(CLI::App& app) {
  app.add_option("-v", min_variance, "minimum variance where the models have no ~v \"varFloor1\" (HTK's)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e30));
  app.add_option("-m", min_examples, "minimum examples for a model to be updated")->capture_default_str()->check(CLI::Range(0, 1000000));
  app.add_option("-u", update, "parameters to update: t(ransitions) m(eans) v(ariances) w(eights of mixtures)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        return s.find_first_not_of("tmvw") == std::string::npos && !s.empty() ? std::string() : "only t, m, v and w";
      });
  app.add_option("--trans-floor", trans_floor, "floor for non-zero transition probabilities")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  app.add_option("--min-occ", min_occupancy, "states with less occupancy keep their parameters")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e30));
}

UpdateOptions UpdateSwitches::options() const {
  UpdateOptions o;
  o.means = update.find('m') != std::string::npos;
  o.variances = update.find('v') != std::string::npos;
  o.transitions = update.find('t') != std::string::npos;
  o.weights = update.find('w') != std::string::npos;
  o.min_variance = min_variance;
  o.trans_floor = trans_floor;
  o.min_examples = min_examples;
  o.min_occupancy = min_occupancy;
  return o;
}

void BeamSwitch::add_to(CLI::App& app) {
  cli::add_number_run(app, "-t", values, 3, "pruning beam f [increment limit], log units (0: none), on the backward pass as HERest's")
      ->type_name("F [I L]");
  app.add_flag("--forward-beam", forward, "-t prunes the forward pass instead (glossa's beam, not HERest's)");
}

Beam BeamSwitch::beam() const {
  Beam b;
  if (values.size() == 2) throw CLI::ValidationError("-t", "give f, or f i l");
  if (!values.empty()) b.width = values[0];
  if (values.size() == 3) {
    b.inc = values[1];
    b.limit = values[2];
  }
  b.kind = forward ? BeamKind::forward : BeamKind::backward;
  for (double v : values)
    if (v < 0) throw CLI::ValidationError("-t", "beam values must not be negative");
  return b;
}

}  // namespace glossa::hmm
