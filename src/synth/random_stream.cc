// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/synth/random_stream.h"

#include <cmath>
#include <numbers>

namespace glossa::synth {

namespace {
std::uint64_t fnv1a(std::uint64_t h, std::string_view s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}
}  // namespace

RandomStream::RandomStream(std::uint64_t seed, std::string_view utterance, std::string_view purpose) {
  std::uint64_t h = fnv1a(0xcbf29ce484222325ULL ^ seed, utterance);
  h = fnv1a(h ^ 0x9e3779b97f4a7c15ULL, "/");
  state_ = fnv1a(h, purpose);
  next();
}

std::uint64_t RandomStream::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double RandomStream::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double RandomStream::normal() {
  double u1 = 1.0 - uniform();  // (0, 1]
  double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace glossa::synth
