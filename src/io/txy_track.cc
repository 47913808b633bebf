// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/txy_track.h"

#include <limits>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

Track parse_txy_track(std::string_view text, const std::string& name) {
  static const char* const kPellets[] = {"UL", "LL", "T1", "T2", "T3", "T4", "MI", "MM"};
  Track track;
  for (const char* p : kPellets) {
    track.names.push_back(std::string(p) + "_x");
    track.names.push_back(std::string(p) + "_y");
  }
  std::vector<double> times;
  TextLines lines(text, name);
  while (lines.next()) {
    if (lines.size() != 17) lines.fail("expected 17 fields (time in us, x y of 8 pellets), found " + std::to_string(lines.size()));
    for (std::size_t k = 0; k < lines.size(); ++k) {
      auto v = parse_double(lines[k]);
      if (!v) lines.fail_at(k, "expected a number, found '" + std::string(lines[k]) + "'");
      if (k == 0)
        times.push_back(*v * 1e-6);
      else
        track.data.push_back(*v == 1000000.0 ? std::numeric_limits<double>::quiet_NaN() : *v);
    }
  }
  if (times.empty()) throw Error(name, at_line(1), "empty file, expected XRMB .txy rows");
  track.rate = rate_from_times(times, name);
  track.start_time = times.front();
  return track;
}

Track read_txy_track(const std::string& path) { return parse_txy_track(read_file(path), path); }

}  // namespace glossa::io
