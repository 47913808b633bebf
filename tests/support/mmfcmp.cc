// SPDX-License-Identifier: GPL-3.0-or-later
// mmfcmp — how far apart are two model sets? (test helper, not installed)
//
// For every model of A also in B: the largest |mean difference| in units of B's standard
// deviation, the largest relative variance and mixture weight differences, and the largest
// transition difference, over every stream and mixture component. Exit 1 if any exceeds its tolerance.
//   mmfcmp --mean 0.2 --var 0.3 --trans 0.1 estimated.mmf truth.mmf
#include <cmath>
#include <cstdio>

#include "cli/cli.h"
#include "glossa/hmm/mmf.h"

using namespace glossa;

int main(int argc, char** argv) {
  double mean_tol = 1e-6, var_tol = 1e-6, trans_tol = 1e-6, weight_tol = 1e-6;
  bool relative = false;
  std::string a_path, b_path;
  CLI::App app{"compare two MMFs", "mmfcmp"};
  app.add_option("--mean", mean_tol, "tolerance for means, in standard deviations (or relative with --relative)");
  app.add_option("--var", var_tol, "relative tolerance for variances");
  app.add_option("--trans", trans_tol, "absolute tolerance for transition probabilities");
  app.add_option("--weight", weight_tol, "relative tolerance for mixture weights");
  app.add_flag("--relative", relative, "means relative to their magnitude instead of in standard deviations");
  app.add_option("A", a_path)->required();
  app.add_option("B", b_path)->required();
  return cli::run(app, argc, argv, [&] {
    hmm::ModelSet a, b;
    hmm::load_mmf(a_path, a);
    hmm::load_mmf(b_path, b);
    double dm = 0, dv = 0, dt = 0, dw = 0;
    int compared = 0;
    for (const hmm::Model& ma : a.models) {
      const hmm::Model* mb = b.find(ma.name);
      if (!mb) continue;
      if (mb->states.size() != ma.states.size()) {
        std::fprintf(stderr, "mmfcmp: %s: different numbers of states\n", ma.name.c_str());
        return 1;
      }
      ++compared;
      for (std::size_t k = 0; k < ma.states.size(); ++k) {
        const hmm::State& xa = a.states[ma.states[k]];
        const hmm::State& xb = b.states[mb->states[k]];
        for (std::size_t s = 0; s < xa.streams.size() && s < xb.streams.size(); ++s) {
          const auto& ca = xa.streams[s].components;
          const auto& cb = xb.streams[s].components;
          if (ca.size() != cb.size()) {
            std::fprintf(stderr, "mmfcmp: %s: different numbers of mixture components\n", ma.name.c_str());
            return 1;
          }
          for (std::size_t c = 0; c < ca.size(); ++c) {
            const hmm::Gaussian& sa = ca[c].pdf;
            const hmm::Gaussian& sb = cb[c].pdf;
            if (sa.size() != sb.size()) {
              std::fprintf(stderr, "mmfcmp: %s: mixture components of different sizes\n", ma.name.c_str());
              return 1;
            }
            dw = std::max(dw, std::abs(ca[c].weight - cb[c].weight) / std::max(cb[c].weight, 1e-30));
            for (std::size_t d = 0; d < sa.mean.size(); ++d) {
              const double scale = relative ? std::max(std::abs(sb.mean[d]), 1e-30) : std::sqrt(sb.var[d]);
              dm = std::max(dm, std::abs(sa.mean[d] - sb.mean[d]) / scale);
              dv = std::max(dv, std::abs(sa.var[d] - sb.var[d]) / sb.var[d]);
            }
          }
        }
      }
      const auto& ta = a.transitions[ma.trans];
      const auto& tb = b.transitions[mb->trans];
      for (std::size_t i = 0; i < ta.a.size() && i < tb.a.size(); ++i) dt = std::max(dt, std::abs(ta.a[i] - tb.a[i]));
    }
    std::printf("%d models: max mean diff %.3g, max rel var diff %.3g, max trans diff %.3g", compared, dm, dv, dt);
    if (dw > 0) std::printf(", max rel weight diff %.3g", dw);
    std::printf("\n");
    if (compared == 0) return 1;
    return (dm <= mean_tol && dv <= var_tol && dt <= trans_tol && dw <= weight_tol) ? 0 : 1;
  });
}
