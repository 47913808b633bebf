// SPDX-License-Identifier: GPL-3.0-or-later
// hmmsample — data sampled from a known HMM set, for testing training (not installed).
//
//   hmmsample --truth K --dim D --states N --seed S -M DIR     writes DIR/truth.mmf, DIR/list:
//       K phones "p1".."pK" (p1 = "sil") with N emitting states, means spread over +-5,
//       variances in 0.2..1, left-to-right with self-loops 0.5..0.8
//   hmmsample -H MMF --list LIST --utts U --seed S -M DIR     writes DIR/uNNNN.htk (USER),
//       DIR/train.scp and DIR/train.mlf with the true phone boundaries: each utterance is
//       sil, 3..8 random phones, sil.
//   --plant-centres a,b --plant-right c,d --plant-state N --plant-shift S: a planted context
//       effect — when phone a or b is followed by c or d, state N's mean moves by S standard
//       deviations in every dimension (for testing decision-tree clustering).
#include <cmath>
#include <filesystem>
#include <random>

#include "cli/cli.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/mlf.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

using namespace glossa;

int main(int argc, char** argv) {
  int truth = 0, dim = 3, states = 5, utts = 50;
  unsigned long seed = 1;
  std::string mmf, list, dir, plant_centres, plant_right;
  int plant_state = 0;
  double plant_shift = 0;
  CLI::App app{"sample data from HMMs (test helper)", "hmmsample"};
  app.add_option("--truth", truth, "make a random model set of this many phones");
  app.add_option("--dim", dim);
  app.add_option("--states", states);
  app.add_option("--utts", utts);
  app.add_option("--seed", seed);
  app.add_option("-H", mmf);
  app.add_option("--list", list);
  app.add_option("-M", dir)->required();
  app.add_option("--plant-centres", plant_centres);
  app.add_option("--plant-right", plant_right);
  app.add_option("--plant-state", plant_state);
  app.add_option("--plant-shift", plant_shift);
  return cli::run(app, argc, argv, [&] {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> N(0.0, 1.0);
    std::filesystem::create_directories(dir);
    if (truth > 0) {
      hmm::ModelSet set;
      set.options.vecsize = dim;
      std::string names;
      for (int k = 1; k <= truth; ++k) {
        hmm::Model m;
        m.name = k == 1 ? "sil" : "p" + std::to_string(k);
        for (int s = 0; s < states; ++s) {
          hmm::State state = hmm::State::of_gaussian({}, {});
          hmm::Gaussian& st = state.gaussian();
          for (int d = 0; d < dim; ++d) {
            st.mean.push_back(10.0 * U(rng) - 5.0);
            st.var.push_back(0.2 + 0.8 * U(rng));
          }
          set.states.push_back(state);
          m.states.push_back(static_cast<int>(set.states.size() - 1));
        }
        hmm::Transitions t;
        t.n = states + 2;
        t.a.assign(static_cast<std::size_t>(t.n * t.n), 0.0);
        t.at(0, 1) = 1;
        for (int i = 1; i <= states; ++i) {
          const double stay = 0.5 + 0.3 * U(rng);
          t.at(i, i) = stay;
          t.at(i, i + 1) = 1 - stay;
        }
        set.transitions.push_back(t);
        m.trans = static_cast<int>(set.transitions.size() - 1);
        set.models.push_back(m);
        names += m.name + "\n";
      }
      hmm::write_mmf(dir + "/truth.mmf", set);
      write_file(dir + "/list", names);
      return 0;
    }
    hmm::ModelSet set;
    hmm::load_mmf(mmf, set);
    std::vector<int> phones;
    for (const auto& e : hmm::read_hmm_list(list)) {
      const hmm::Model* m = set.find(e.physical);
      if (!m) throw Error(list, "", "no model " + e.physical);
      if (e.logical != "sil") phones.push_back(static_cast<int>(m - set.models.data()));
    }
    const int sil = static_cast<int>(set.find("sil") - set.models.data());
    io::Mlf mlf;
    std::string scp;
    const int D = set.vecsize();
    for (int u = 0; u < utts; ++u) {
      std::vector<int> seq{sil};
      const int n = 3 + static_cast<int>(U(rng) * 6);
      for (int k = 0; k < n; ++k) seq.push_back(phones[static_cast<std::size_t>(U(rng) * static_cast<double>(phones.size()))]);
      seq.push_back(sil);
      io::ParamFile f;
      f.dim = D;
      f.sample_period = 50000;
      io::Labels labels;
      auto in_list = [](const std::string& csv, const std::string& name) {
        return ("," + csv + ",").find("," + name + ",") != std::string::npos;
      };
      for (std::size_t k = 0; k < seq.size(); ++k) {
        const int q = seq[k];
        const hmm::Model& m = set.models[q];
        const bool planted =
            plant_state > 0 && k + 1 < seq.size() && in_list(plant_centres, m.name) && in_list(plant_right, set.models[seq[k + 1]].name);
        const hmm::Transitions& t = set.transitions[m.trans];
        const long long start = static_cast<long long>(f.frames()) * f.sample_period;
        int state = 0;
        for (;;) {  // next state from row `state`
          double r = U(rng), acc = 0;
          int next = t.n - 1;
          for (int j = 1; j < t.n; ++j) {
            acc += t.at(state, j);
            if (r < acc) {
              next = j;
              break;
            }
          }
          if (next == t.n - 1) break;
          state = next;
          const hmm::Gaussian& s = set.states[m.states[state - 1]].gaussian();
          const double shift = planted && state + 1 == plant_state ? plant_shift : 0.0;
          for (int d = 0; d < D; ++d) f.data.push_back(static_cast<float>(s.mean[d] + std::sqrt(s.var[d]) * (N(rng) + shift)));
        }
        labels.push_back({start, static_cast<long long>(f.frames()) * f.sample_period, m.name, std::nullopt, {}});
      }
      char name[32];
      std::snprintf(name, sizeof name, "u%04d", u);
      io::write_param_file(dir + "/" + name + ".htk", f);
      scp += dir + "/" + name + ".htk\n";
      mlf.entries.push_back({std::string("*/") + name + ".lab", labels, {}});
    }
    write_file(dir + "/train.scp", scp);
    io::write_mlf(dir + "/train.mlf", mlf);
    return 0;
  });
}
