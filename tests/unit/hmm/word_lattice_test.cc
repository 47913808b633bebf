// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/word_lattice.h"

#include <gtest/gtest.h>

namespace glossa::hmm {
namespace {

// start -> {a (pron 1), a (pron 2), b} -> end, the arcs' acoustic scores -1, -2, -3
WordLattice three_ways() {
  WordLattice lat;
  lat.scales.lm_scale = 2;
  lat.scales.penalty = -10;
  lat.nodes = {
      {0, "", std::nullopt, 0, 0}, {5, "a", "a", 1, -11}, {5, "a", "a", 2, -12}, {5, "b", "B", 1, -13}, {9, "", std::nullopt, 0, -20}};
  lat.arcs = {{0, 1, -1, 0, 0}, {0, 2, -2, 0, 0}, {0, 3, -3, 0, 0}, {1, 4, -4, -0.5f, 0}, {2, 4, -4, -0.5f, 0}, {3, 4, -1, -0.25f, 0}};
  return lat;
}

TEST(WordLattice, AnArcsTotalAddsThePenaltyOnlyIntoAWord) {
  const WordLattice lat = three_ways();
  EXPECT_DOUBLE_EQ(lat.total(lat.arcs[0]), -1 - 10);   // into a: acoustic and penalty
  EXPECT_DOUBLE_EQ(lat.total(lat.arcs[3]), -4 - 1.0);  // into the end: acoustic and 2 x lm
}

TEST(WordLattice, TheBestPathsBestFirstEachWordSequenceOnce) {
  const WordLattice lat = three_ways();
  const auto best = best_paths(lat, 5);
  ASSERT_EQ(best.size(), 2u);  // a twice (two pronunciations) is one sequence
  ASSERT_EQ(best[0].size(), 1u);
  EXPECT_EQ(best[0][0].word, "b");          // -13 - 1.5
  EXPECT_DOUBLE_EQ(best[0][0].score, -13);  // the arc into the word
  EXPECT_EQ(*best[0][0].output, "B");       // written as its output
  EXPECT_EQ(best[0][0].start, 0u);
  EXPECT_EQ(best[0][0].end, 5u);
  EXPECT_EQ(best[1][0].word, "a");  // -11 - 5, the first pronunciation's
  EXPECT_DOUBLE_EQ(best[1][0].score, -11);
  EXPECT_EQ(best_paths(lat, 1).size(), 1u);
}

TEST(WordLattice, SlfAsHviteWritesIt) {
  const std::string slf = format_lattice(three_ways(), {"feat/u.htk", "net", "dict"}, 0.01);
  EXPECT_EQ(slf.substr(0, slf.find("\nN=") + 1),
            "VERSION=1.0\nUTTERANCE=feat/u.htk\nlmname=net\nlmscale=2.00   wdpenalty=-10.00\nacscale=1.00  \nvocab=dict\n");
  // nodes by time, then score: b (-13), a (-12), a (-11) at 0.05
  EXPECT_NE(slf.find("I=1    t=0.05  W=b                   v=1  \nI=2    t=0.05  W=a                   v=2  \n"), std::string::npos);
  EXPECT_NE(slf.find("I=4    t=0.09  W=!NULL               \n"), std::string::npos);
  // arcs by end node, then start node
  EXPECT_NE(slf.find("J=0     S=0    E=1    a=-3.00     l=0.000   \n"), std::string::npos);
  EXPECT_NE(slf.find("J=5     S=3    E=4    a=-4.00     l=-0.500  \n"), std::string::npos);
}

}  // namespace
}  // namespace glossa::hmm
