// SPDX-License-Identifier: GPL-3.0-or-later
// Deterministic random streams for the virtual speaker.
//
// A stream is named by (seed, utterance, purpose): each kind of variation (target scatter,
// timing, drift, sensor noise, speaking rate) draws from its own stream, so changing one kind's
// size, or the number of draws another kind makes, never shifts the others, and the same seed
// gives the same bytes on every machine (no std:: distributions, whose output is not specified).
#pragma once

#include <cstdint>
#include <string_view>

namespace glossa::synth {

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::string_view utterance, std::string_view purpose);
  std::uint64_t next();  // splitmix64
  double uniform();      // [0, 1)
  double normal();       // standard normal (Box-Muller, one value per call)

 private:
  std::uint64_t state_;
};

}  // namespace glossa::synth
