// SPDX-License-Identifier: GPL-3.0-or-later
// An EMA recording as read from disk: named channels sampled at one rate.
//
// Values are in the file's own units and axes; ema2feat's channel map turns them into the
// glossa frame (mm, x anterior +, y up +). Missing samples are NaN.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glossa::io {

struct Track {
  double rate = 0;                 // frames per second
  double start_time = 0;           // seconds, time of frame 0
  std::vector<std::string> names;  // one per channel
  std::vector<double> data;        // frames() x channels(), row-major

  std::size_t channels() const { return names.size(); }
  std::size_t frames() const { return names.empty() ? 0 : data.size() / names.size(); }
  double& at(std::size_t t, std::size_t c) { return data[t * names.size() + c]; }
  double at(std::size_t t, std::size_t c) const { return data[t * names.size() + c]; }
  // Index of a channel by exact name, then case-insensitively; nullopt if absent.
  std::optional<std::size_t> find(const std::string& name) const;
};

// The rate implied by a column of frame times (seconds): (n-1) / (last - first). Throws
// glossa::Error naming the file if the times are not increasing or not evenly spaced (1%).
double rate_from_times(const std::vector<double>& times, const std::string& name);

}  // namespace glossa::io
