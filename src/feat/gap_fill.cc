// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/gap_fill.h"

#include <cmath>
#include <cstdio>

#include "glossa/util/error.h"

namespace glossa::feat {

std::size_t fill_gaps(io::Track& track, double max_gap_seconds, const std::string& name) {
  const std::size_t T = track.frames();
  std::size_t filled = 0;
  for (std::size_t c = 0; c < track.channels(); ++c) {
    std::size_t t = 0;
    while (t < T) {
      if (!std::isnan(track.at(t, c))) {
        ++t;
        continue;
      }
      std::size_t end = t;
      while (end < T && std::isnan(track.at(end, c))) ++end;  // gap is [t, end)
      const double seconds = static_cast<double>(end - t) / track.rate;
      if (t == 0 && end == T) throw Error(name, "channel " + track.names[c], "has no real samples at all");
      if (seconds > max_gap_seconds) {
        char span[160];
        std::snprintf(span, sizeof span, "channel %s, %.3f-%.3f s", track.names[c].c_str(),
                      track.start_time + static_cast<double>(t) / track.rate, track.start_time + static_cast<double>(end) / track.rate);
        char msg[160];
        std::snprintf(msg, sizeof msg, "%zu missing samples (%.3f s) is longer than the %.3f s allowed (--max-gap)", end - t, seconds,
                      max_gap_seconds);
        throw Error(name, span, msg);
      }
      if (t == 0 || end == T) {
        const double hold = t == 0 ? track.at(end, c) : track.at(t - 1, c);
        for (std::size_t k = t; k < end; ++k) track.at(k, c) = hold;
      } else {
        const double a = track.at(t - 1, c), b = track.at(end, c);
        const double span = static_cast<double>(end - t + 1);
        for (std::size_t k = t; k < end; ++k) track.at(k, c) = a + (b - a) * static_cast<double>(k - t + 1) / span;
      }
      filled += end - t;
      t = end;
    }
  }
  return filled;
}

}  // namespace glossa::feat
