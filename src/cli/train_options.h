// SPDX-License-Identifier: GPL-3.0-or-later
// Option groups that hmminit and hmmrest share, each registering its own switches (HTK's
// names) so the two programs cannot drift apart.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "glossa/hmm/model_update.h"
#include "glossa/hmm/reestimate.h"
#include "glossa/hmm/training_data.h"

namespace glossa::hmm {

// -C -S -I -L -X: where the features and labels are.
struct DataOptions {
  std::vector<std::string> configs;
  std::string script, mlf, label_dir, label_ext = "lab";

  void add_to(CLI::App& app);
  io::ByteOrder byte_order() const;  // NATURALREADORDER in the configs
  std::vector<std::string> feature_files() const;
  // Loads every file; a bad one is reported and counted (Kaldi style), and if any fails the
  // whole load fails after all are reported, so a model is never trained on part of the data
  // by accident.
  // keep_frames = false: each file is checked and its frames dropped at once (embedded
  // training reads them again in turn; Utterance::frames).
  std::vector<Utterance> load(const ModelSet& set, const ModelList& list, const std::string& program, bool keep_frames = true) const;
};

// -v -m -u and floors.
struct UpdateSwitches {
  double min_variance = 0;
  int min_examples = 3;
  std::string update = "tmvw";
  double trans_floor = 0;
  double min_occupancy = 0;

  void add_to(CLI::App& app);
  UpdateOptions options() const;
};

// -t f [i l]
struct BeamSwitch {
  std::vector<double> values;
  bool forward = false;
  void add_to(CLI::App& app);
  Beam beam() const;
};

}  // namespace glossa::hmm
