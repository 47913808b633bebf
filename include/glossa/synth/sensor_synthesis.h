// SPDX-License-Identifier: GPL-3.0-or-later
// Tongue-sensor tracks from timed phone labels: the virtual speaker's articulation.
//
//   1. Every phone aims at one or more targets (articulation.h); each token's target and its
//      timing are scattered a little (variation target, timing).
//   2. Coarticulation (Cohen & Massaro's dominance model): at time t each sensor heads for the
//      dominance-weighted mean of all targets, a target's dominance being its weight times
//      exp(-anticipation * (c - t)) before its time c and exp(-carryover * (t - c)) after it,
//      so coming targets are anticipated and past ones linger.
//   3. Target approximation: each sensor follows that moving goal as a critically damped
//      second-order system with its own time constant (the tip is quicker than the dorsum),
//      so positions and velocities are continuous.
//   4. Slow drift (two slow sinusoids per channel) and white sensor noise are added.
// Every random draw comes from a RandomStream named by seed, utterance and purpose.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "glossa/io/label.h"
#include "glossa/synth/articulation.h"

namespace glossa::synth {

struct SensorTracks {
  double rate = 0;
  std::vector<std::string> channels;
  std::vector<float> values;  // frame-major: frames() x channels.size(), mm
  std::size_t frames() const { return channels.empty() ? 0 : values.size() / channels.size(); }
};

// Frames: round(end of the last label * rate); frame i is at time i / rate. `utterance` names
// the random streams; `where` locates errors (unknown phones, untimed or overlapping labels).
SensorTracks synthesise_sensors(const Articulation& a, const io::Labels& labels, const std::string& utterance, std::uint64_t seed,
                                const std::string& where);

}  // namespace glossa::synth
