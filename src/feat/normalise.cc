// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/normalise.h"

#include <cmath>
#include <cstdio>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::feat {

void StatsAccumulator::add(const io::Track& track) {
  if (names_.empty()) {
    names_ = track.names;
    sum_.assign(names_.size(), 0.0);
    sum2_.assign(names_.size(), 0.0);
  } else if (track.names != names_) {
    throw Error("statistics: channels differ between files");
  }
  for (std::size_t t = 0; t < track.frames(); ++t)
    for (std::size_t c = 0; c < names_.size(); ++c) {
      const double v = track.at(t, c);
      sum_[c] += v;
      sum2_[c] += v * v;
    }
  frames_ += static_cast<long long>(track.frames());
}

ChannelStats StatsAccumulator::finish() const {
  if (frames_ == 0) throw Error("statistics: no frames");
  ChannelStats s;
  s.names = names_;
  s.frames = frames_;
  const double n = static_cast<double>(frames_);
  for (std::size_t c = 0; c < names_.size(); ++c) {
    const double m = sum_[c] / n;
    const double var = std::max(0.0, sum2_[c] / n - m * m);
    if (!(var > 0)) throw Error("statistics: channel " + names_[c] + " is constant; cannot normalise");
    s.mean.push_back(m);
    s.stddev.push_back(std::sqrt(var));
  }
  return s;
}

void write_stats(const std::string& path, const ChannelStats& stats) {
  AtomicFile out(path, false);
  out.write("# glossa channel statistics from " + std::to_string(stats.frames) + " frames: name mean stddev\n");
  char buf[160];
  for (std::size_t c = 0; c < stats.names.size(); ++c) {
    std::snprintf(buf, sizeof buf, "%s %.17g %.17g\n", stats.names[c].c_str(), stats.mean[c], stats.stddev[c]);
    out.write(buf);
  }
  out.commit();
}

ChannelStats read_stats(const std::string& path) {
  io::TextLines lines = io::TextLines::read(path, io::kHashComments);
  ChannelStats s;
  while (lines.next()) {
    const char* expected = "expected 'name mean stddev' with stddev > 0";
    if (lines.size() != 3) lines.fail(expected);
    const auto m = parse_double(lines[1]), d = parse_double(lines[2]);
    if (!m || !d || !(*d > 0)) lines.fail(expected);
    s.names.emplace_back(lines[0]);
    s.mean.push_back(*m);
    s.stddev.push_back(*d);
  }
  if (s.names.empty()) throw Error(path, at_line(1), "no channel statistics in the file");
  return s;
}

void normalise(io::Track& track, const ChannelStats& stats, const std::string& stats_name) {
  if (stats.names != track.names) throw Error(stats_name, "", "statistics are for other channels than the data's");
  for (std::size_t t = 0; t < track.frames(); ++t)
    for (std::size_t c = 0; c < track.channels(); ++c) track.at(t, c) = (track.at(t, c) - stats.mean[c]) / stats.stddev[c];
}

}  // namespace glossa::feat
