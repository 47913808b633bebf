// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/table_track.h"

#include <cmath>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

Track parse_table_track(std::string_view text, const std::string& name, char sep, double rate) {
  TextLines lines(text, name, kHashComments);
  std::vector<std::string_view> header;
  if (lines.next()) {
    if (sep == 0) sep = lines.line().find('\t') != std::string_view::npos ? '\t' : ',';
    header = split_on(lines.line(), sep);
  }
  if (header.empty()) throw Error(name, at_line(1), "empty file, expected a header row of column names");
  Track track;
  std::optional<std::size_t> time_col;
  for (std::size_t c = 0; c < header.size(); ++c) {
    std::string l = lower(header[c]);
    if (header[c].empty()) lines.fail_at(c, "empty column name");
    if (!time_col && (l == "time" || l == "time_s" || l == "t" || l == "sec" || l == "seconds"))
      time_col = c;
    else
      track.names.emplace_back(header[c]);
  }
  std::vector<double> times;
  while (lines.next()) {
    const auto cells = split_on(lines.line(), sep);
    if (cells.size() != header.size())
      lines.fail("expected " + std::to_string(header.size()) + " cells as in the header, found " + std::to_string(cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      auto v = parse_double_or_nan(cells[c]);
      if (!v || (time_col == c && std::isnan(*v)))
        lines.fail_at(c, "expected a number in column '" + std::string(header[c]) + "', found '" + std::string(cells[c]) + "'");
      if (time_col == c)
        times.push_back(*v);
      else
        track.data.push_back(*v);
    }
  }
  if (track.frames() == 0) throw Error(name, "", "no data rows");
  if (time_col) {
    track.rate = rate_from_times(times, name);
    track.start_time = times.front();
  } else if (rate > 0) {
    track.rate = rate;
  } else {
    throw Error(name, "", "no time column (time, time_s, t): give the sample rate with --source-rate");
  }
  return track;
}

Track read_table_track(const std::string& path, char sep, double rate) { return parse_table_track(read_file(path), path, sep, rate); }

}  // namespace glossa::io
