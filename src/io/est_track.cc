// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/est_track.h"

#include <cmath>
#include <limits>

#include "glossa/io/byte_order.h"
#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void add_frame(Track& track, std::vector<double>& times, double time, double flag, const double* values) {
  times.push_back(time);
  for (std::size_t c = 0; c < track.names.size(); ++c) track.data.push_back(flag == 0.0 ? kNaN : values[c]);
}

void parse_ascii_rows(std::string_view text, long first_line, std::size_t channels, Track& track, std::vector<double>& times,
                      const std::string& name) {
  TextLines lines(text, name, kNoComments, first_line);
  std::vector<double> values;
  while (lines.next()) {
    const auto& tok = lines.fields();
    if (channels == 0 && track.names.empty()) {  // headerless: the first row sets the width
      if (tok.size() < 3) lines.fail("expected 'time flag value...' with at least one value");
      for (std::size_t c = 0; c + 2 < tok.size(); ++c) track.names.push_back(std::to_string(c));
      channels = track.names.size();
    }
    if (tok.size() != channels + 2)
      lines.fail("expected " + std::to_string(channels + 2) + " fields (time, flag, " + std::to_string(channels) + " channels), found " +
                 std::to_string(tok.size()));
    values.assign(channels, 0);
    double row[2];
    for (std::size_t k = 0; k < tok.size(); ++k) {
      auto v = parse_double_or_nan(tok[k]);
      if (!v || (k < 2 && std::isnan(*v))) lines.fail_at(k, "expected a number, found '" + std::string(tok[k]) + "'");
      if (k < 2)
        row[k] = *v;
      else
        values[k - 2] = *v;
    }
    add_frame(track, times, row[0], row[1], values.data());
  }
}

}  // namespace

Track parse_est_track(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw Error(name, at_line(1), "empty file, expected an EST track");
  Track track;
  std::vector<double> times;
  TextLines lines(bytes, name);
  if (!lines.next() || lines.number() != 1 || lines.line() != "EST_File Track") {
    parse_ascii_rows(bytes, 1, 0, track, times, name);
  } else {
    bool binary = true;  // EST's default
    ByteOrder order = ByteOrder::little;
    long long frames = -1, channels = -1;
    std::vector<std::pair<long long, std::string>> named;
    bool ended = false;
    while (lines.next()) {
      const auto& tok = lines.fields();
      const std::string place = at_line(lines.number());
      if (tok[0] == "EST_Header_End") {
        ended = true;
        break;
      }
      if (tok.size() < 2) continue;
      if (tok[0] == "DataType")
        binary = tok[1] != "ascii";
      else if (tok[0] == "ByteOrder")
        order = tok[1] == "10" ? ByteOrder::big : ByteOrder::little;
      else if (tok[0] == "NumFrames" || tok[0] == "NumChannels") {
        auto v = parse_int(tok[1]);
        if (!v || *v < 0) throw Error(name, place, "expected a count after " + std::string(tok[0]));
        (tok[0] == "NumFrames" ? frames : channels) = *v;
      } else if (tok[0].starts_with("Channel_")) {
        auto idx = parse_int(tok[0].substr(8));
        if (!idx || *idx < 0) throw Error(name, place, "bad channel key '" + std::string(tok[0]) + "'");
        named.emplace_back(*idx, std::string(tok[1]));
      }
    }
    if (!ended) throw Error(name, at_line(lines.number()), "header has no EST_Header_End");
    if (channels < 0 || frames < 0) throw Error(name, "header", "NumFrames and NumChannels are required");
    if (frames > static_cast<long long>(bytes.size()) || channels > static_cast<long long>(bytes.size()))
      throw Error(name, "header",
                  "NumFrames " + std::to_string(frames) + " and NumChannels " + std::to_string(channels) + " cannot fit a file of " +
                      std::to_string(bytes.size()) + " bytes");
    track.names.resize(static_cast<std::size_t>(channels));
    for (std::size_t c = 0; c < track.names.size(); ++c) track.names[c] = std::to_string(c);
    for (auto& [idx, n] : named) {
      if (idx >= channels) throw Error(name, "header", "Channel_" + std::to_string(idx) + " is beyond NumChannels");
      track.names[idx] = n;
    }
    if (binary) {
      // Binary data starts right after the end-of-header line.
      const std::size_t start = lines.line_end();
      const std::size_t width = static_cast<std::size_t>(channels) + 2;
      const std::size_t want = static_cast<std::size_t>(frames) * width * 4;
      if (bytes.size() - start != want)
        throw Error(name, at_byte(static_cast<long long>(std::min(bytes.size(), start + want))),
                    "binary data has " + std::to_string(bytes.size() - start) + " bytes, header promises " + std::to_string(frames) +
                        " frames of " + std::to_string(width) + " floats (" + std::to_string(want) + " bytes)");
      const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start);
      std::vector<double> values(static_cast<std::size_t>(channels));
      for (long long t = 0; t < frames; ++t) {
        const unsigned char* f = p + static_cast<std::size_t>(t) * width * 4;
        double time = load<float>(f, order), flag = load<float>(f + 4, order);
        for (std::size_t c = 0; c < values.size(); ++c) values[c] = load<float>(f + 8 + 4 * c, order);
        add_frame(track, times, time, flag, values.data());
      }
    } else {
      parse_ascii_rows(bytes.substr(lines.line_end()), lines.number() + 1, static_cast<std::size_t>(channels), track, times, name);
      if (static_cast<long long>(times.size()) != frames)
        throw Error(name, "", "header promises " + std::to_string(frames) + " frames, file has " + std::to_string(times.size()));
    }
  }
  if (times.empty()) throw Error(name, "", "no frames");
  track.rate = rate_from_times(times, name);
  track.start_time = times.front();
  return track;
}

Track read_est_track(const std::string& path) { return parse_est_track(read_file(path), path); }

}  // namespace glossa::io
