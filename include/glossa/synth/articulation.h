// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual speaker's articulation: what emasynth needs to know to move tongue sensors.
//
// A readable configuration (docs/formats/articulation.md): sensors with their time constants,
// an articulatory target per phone (several timed sub-targets for diphthongs, triphthongs and
// nasal codas), the coarticulation reach, and the sizes of the token-to-token variation.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace glossa::synth {

struct Sensor {
  std::string name;  // channels are name + "x", name + "y"
  double tau = 0;    // seconds: critically damped target approximation
};

// A position per sensor and how strongly the phone holds that sensor there (its dominance):
// a labial consonant barely cares where the tongue tip is, so its tip weight is small and the
// neighbouring vowels decide.
struct Target {
  std::vector<double> x, y, weight;
};

struct SubTarget {
  std::string target;
  double fraction = 0.5;  // where in the phone the target is aimed at, 0 = start, 1 = end
};

struct Variation {
  double target = 0;  // mm, sd of each token's target (per channel)
  double timing = 0;  // s, sd of each target's timing
  double drift = 0;   // mm, rms of the slow drift (per channel)
  double noise = 0;   // mm, sd of the white sensor noise
};

struct Articulation {
  double rate = 200;  // output frames per second
  std::vector<Sensor> sensors;
  double anticipation = 25;  // 1/s: dominance decay before a target (look-ahead reach)
  double carryover = 35;     // 1/s: dominance decay after a target
  Variation variation;
  std::map<std::string, Target> targets;
  std::map<std::string, std::vector<SubTarget>> phones;

  // The sub-targets of a phone; a phone without a "phone" line aims at its own target at 0.5.
  // Throws glossa::Error naming `where` for a phone the configuration does not know.
  std::vector<SubTarget> phone(const std::string& name, const std::string& where) const;
  std::vector<std::string> channel_names() const;
};

Articulation parse_articulation(std::string_view text, const std::string& name);
Articulation read_articulation(const std::string& path);

}  // namespace glossa::synth
