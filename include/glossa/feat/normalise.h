// SPDX-License-Identifier: GPL-3.0-or-later
// Per-channel normalisation: statistics from the training set, applied to any data.
//
// The statistics file is text, one channel per line: "name mean stddev", after a '#'
// comment line saying how many frames they came from. z = (x - mean) / stddev.
#pragma once

#include <string>
#include <vector>

#include "glossa/io/track.h"

namespace glossa::feat {

struct ChannelStats {
  std::vector<std::string> names;
  std::vector<double> mean, stddev;
  long long frames = 0;
};

class StatsAccumulator {
 public:
  void add(const io::Track& track);
  // Throws glossa::Error if no frames were added or a channel is constant.
  ChannelStats finish() const;

 private:
  std::vector<std::string> names_;
  std::vector<double> sum_, sum2_;
  long long frames_ = 0;
};

void write_stats(const std::string& path, const ChannelStats& stats);  // atomic
ChannelStats read_stats(const std::string& path);
// Throws glossa::Error naming the file if the channels differ from the track's.
void normalise(io::Track& track, const ChannelStats& stats, const std::string& stats_name);

}  // namespace glossa::feat
