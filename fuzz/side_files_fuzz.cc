// SPDX-License-Identifier: GPL-3.0-or-later
// The small files around the main formats, by selector: HMM lists (0), phone maps (1), keys
// files (2), registrations (3), ema2feat's normalisation statistics (4), HERest statistics
// files (5), global-variance files (6), hmmrest's accumulator dumps (7; for a 3-state,
// 6-dimensional model set) and float32 streams read frame by frame (8; tdeform's stdin).
#include <cmath>
#include <vector>

#include "fuzz_input.h"
#include "glossa/feat/normalise.h"
#include "glossa/gen/global_variance.h"
#include "glossa/hmm/accumulators.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/stats_file.h"
#include "glossa/io/phone_map.h"
#include "glossa/io/raw_float.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/registration.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = fuzz::select(data, size, 9);
  const std::string path = fuzz::as_file(in.data, in.size, ".side");
  switch (in.which) {
    case 0: fuzz::accepts([&] { (void)hmm::read_hmm_list(path); }); break;
    case 1: fuzz::accepts([&] { (void)io::read_phone_map(path); }); break;
    case 2:
      fuzz::accepts([&] {
        const auto keys = mesh::read_keys(path, 370);
        for (auto i : keys.index) fuzz::require(i < 370, "key index in range");
      });
      break;
    case 3:
      fuzz::accepts([&] {
        const auto r = mesh::read_registration(path);
        fuzz::require(std::isfinite(r.scale) && std::isfinite(r.angle) && std::isfinite(r.tx) && std::isfinite(r.ty),
                      "finite registration");
      });
      break;
    case 4: fuzz::accepts([&] { (void)feat::read_stats(path); }); break;
    case 5: fuzz::accepts([&] { (void)hmm::read_stats_file(path); }); break;
    case 6:
      fuzz::accepts([&] {
        const auto gv = gen::read_global_variance(path);
        fuzz::require(gv.mean.size() == gv.var.size(), "GV mean and variance sizes");
      });
      break;
    case 7: {
      static const hmm::ModelSet set = hmm::make_prototype("proto", 3, 6, "USER");
      fuzz::accepts([&] { (void)hmm::read_accumulators(path, set); });
      break;
    }
    default: {
      const int dim = 1 + (in.size ? in.data[0] % 8 : 0);
      fuzz::accepts([&] {
        io::RawFrameReader reader(path, dim);
        std::vector<float> frame(static_cast<std::size_t>(dim));
        while (reader.next(frame.data()))
          for (float v : frame) fuzz::require(std::isfinite(v), "finite stream values");
      });
    }
  }
  return 0;
}
