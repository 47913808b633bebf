// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/transcription_alignment.h"

#include <algorithm>

namespace glossa::hmm {
namespace {

enum class Came { start, diagonal, test_only, ref_only };  // HResults' NIL, DIAG, HOR, VERT

struct Cell {
  AlignmentCounts counts;
  int score = 0;
  Came from = Came::start;
};

struct Costs {
  int sub, del, ins;
};

}  // namespace

TranscriptionAlignment align_transcriptions(const std::vector<std::string>& reference, const std::vector<std::string>& recognised,
                                            const std::string& null_class, AlignmentRule rule) {
  const bool nist = rule == AlignmentRule::nist;
  const Costs cost = nist ? Costs{4, 3, 3} : Costs{10, 7, 7};
  const std::size_t R = reference.size(), N = recognised.size();
  // grid[i][j]: the first i recognised labels against the first j reference labels
  std::vector<Cell> grid((N + 1) * (R + 1));
  auto at = [&](std::size_t i, std::size_t j) -> Cell& { return grid[i * (R + 1) + j]; };
  auto null_test = [&](std::size_t i) { return recognised[i - 1] == null_class; };
  auto null_ref = [&](std::size_t j) { return reference[j - 1] == null_class; };
  for (std::size_t i = 1; i <= N; ++i) {
    at(i, 0) = at(i - 1, 0);
    at(i, 0).from = Came::test_only;
    if (!null_test(i)) at(i, 0).score += cost.ins, ++at(i, 0).counts.insertions;
  }
  for (std::size_t j = 1; j <= R; ++j) {
    at(0, j) = at(0, j - 1);
    at(0, j).from = Came::ref_only;
    if (!null_ref(j)) at(0, j).score += cost.del, ++at(0, j).counts.deletions;
  }
  for (std::size_t i = 1; i <= N; ++i)
    for (std::size_t j = 1; j <= R; ++j) {
      Cell& c = at(i, j);
      const Cell &diag = at(i - 1, j - 1), &test_only = at(i - 1, j), &ref_only = at(i, j - 1);
      auto take = [&](const Cell& from, Came came) {
        c = from;
        c.from = came;
      };
      if (null_ref(j) && null_test(i)) {
        const int h = test_only.score, d = diag.score, v = ref_only.score;
        if (nist)
          v <= d&& v <= h ? take(ref_only, Came::ref_only) : d <= h ? take(diag, Came::diagonal) : take(test_only, Came::test_only);
        else
          d <= v&& d <= h ? take(diag, Came::diagonal) : h < v ? take(test_only, Came::test_only) : take(ref_only, Came::ref_only);
        continue;
      }
      if (null_ref(j)) {
        take(ref_only, Came::ref_only);
        continue;
      }
      if (null_test(i)) {
        take(test_only, Came::test_only);
        continue;
      }
      const bool same = reference[j - 1] == recognised[i - 1];
      const int h = test_only.score + cost.ins, d = diag.score + (same ? 0 : cost.sub), v = ref_only.score + cost.del;
      const bool diagonal = nist ? !(v <= d && v <= h) && d <= h : d <= h && d <= v;
      const bool insertion = !diagonal && (nist ? !(v <= d && v <= h) : h < v);
      if (diagonal) {
        take(diag, Came::diagonal);
        c.score = d;
        ++(same ? c.counts.hits : c.counts.substitutions);
      } else if (insertion) {
        take(test_only, Came::test_only);
        c.score = h;
        ++c.counts.insertions;
      } else {
        take(ref_only, Came::ref_only);
        c.score = v;
        ++c.counts.deletions;
      }
    }
  TranscriptionAlignment out;
  out.counts = at(N, R).counts;
  for (std::size_t i = N, j = R;;) {
    const Came came = at(i, j).from;
    if (came == Came::start) break;
    if (came == Came::diagonal)
      out.path.push_back({static_cast<int>(--j), static_cast<int>(--i)});
    else if (came == Came::test_only)
      out.path.push_back({-1, static_cast<int>(--i)});
    else
      out.path.push_back({static_cast<int>(--j), -1});
  }
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

}  // namespace glossa::hmm
