// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/segments.h"

#include <algorithm>
#include <limits>

#include "glossa/util/text.h"

namespace glossa::hmm {

std::vector<Segment> segments_of(const std::vector<Utterance>& data, const std::string& phone, SegmentFrames frames) {
  std::vector<Segment> out;
  for (const Utterance& u : data)
    for (std::size_t k = 0; k < u.labels.size(); ++k) {
      if (u.labels[k].name != phone) continue;
      auto [first, last] = u.frames_of(k);
      if (frames == SegmentFrames::htk && u.labels[k].timed() && u.feats.frames() > 0) {
        const long long p = u.feats.sample_period;
        const long long T = static_cast<long long>(u.feats.frames());
        const long long st = u.labels[k].start / p, en = std::min(u.labels[k].end / p, T - 1);
        if (st > en) continue;  // HTK: an empty segment
        first = static_cast<std::size_t>(st);
        last = static_cast<std::size_t>(en + 1);
      }
      out.push_back({&u.feats, first, last, u.label_source + ": label " + std::to_string(k + 1) + " of " + stem_of(u.path)});
    }
  return out;
}

int min_duration(const Transitions& t) {
  // Shortest path in emitting states from entry (0) to exit (n-1): Bellman-Ford on a small graph.
  const int n = t.n, inf = std::numeric_limits<int>::max() / 2;
  std::vector<int> d(static_cast<std::size_t>(n), inf);
  d[0] = 0;
  for (int round = 0; round < n; ++round)
    for (int i = 0; i < n - 1; ++i) {
      if (d[i] >= inf) continue;
      for (int j = 1; j < n; ++j)
        if (j != i && t.at(i, j) > 0) {
          const int cost = d[i] + (j < n - 1 ? 1 : 0);
          if (cost < d[j]) d[j] = cost;
        }
    }
  return d[n - 1] >= inf ? -1 : d[n - 1];
}

}  // namespace glossa::hmm
