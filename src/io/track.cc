// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/track.h"

#include <cmath>

#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

std::optional<std::size_t> Track::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  const std::string l = lower(name);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (lower(names[i]) == l) return i;
  return std::nullopt;
}

double rate_from_times(const std::vector<double>& times, const std::string& name) {
  if (times.size() < 2) throw Error(name, "", "need at least two frames to know the sample rate");
  const double span = times.back() - times.front();
  if (!(span > 0)) throw Error(name, "", "frame times do not increase");
  const double step = span / static_cast<double>(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double d = times[i] - times[i - 1];
    if (std::abs(d - step) > 0.01 * step)
      throw Error(name, "frame " + std::to_string(i),
                  "frame times are not evenly spaced (step " + std::to_string(d) + " s, expected " + std::to_string(step) + " s)");
  }
  return 1.0 / step;
}

}  // namespace glossa::io
