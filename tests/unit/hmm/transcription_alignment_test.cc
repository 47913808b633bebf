// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/transcription_alignment.h"

#include <gtest/gtest.h>

namespace glossa::hmm {
namespace {

using V = std::vector<std::string>;

TEST(TranscriptionAlignment, CountsAndPathOfHResultsCosts) {
  // a substitution (10) is cheaper than a deletion and an insertion (14)
  auto a = align_transcriptions(V{"a", "b", "c"}, V{"a", "x", "c"}, "???");
  EXPECT_EQ(a.counts.hits, 2);
  EXPECT_EQ(a.counts.substitutions, 1);
  EXPECT_EQ(a.counts.errors(), 1);
  ASSERT_EQ(a.path.size(), 3u);
  EXPECT_EQ(a.path[1].ref, 1);
  EXPECT_EQ(a.path[1].test, 1);
  // two substitutions (20) are dearer than an insertion, a hit and a deletion (14)
  auto b = align_transcriptions(V{"a", "b"}, V{"b", "a"}, "???");
  EXPECT_EQ(b.counts.hits, 1);
  EXPECT_EQ(b.counts.insertions, 1);
  EXPECT_EQ(b.counts.deletions, 1);
  EXPECT_EQ(b.counts.reference_labels(), 2);
  // nothing recognised, or nothing to recognise
  EXPECT_EQ(align_transcriptions(V{"a", "b"}, V{}, "???").counts.deletions, 2);
  EXPECT_EQ(align_transcriptions(V{}, V{"a"}, "???").counts.insertions, 1);
}

TEST(TranscriptionAlignment, TheNullClassCostsAndCountsNothing) {
  auto a = align_transcriptions(V{"???", "a", "???"}, V{"a", "???"}, "???");
  EXPECT_EQ(a.counts.hits, 1);
  EXPECT_EQ(a.counts.errors(), 0);
  EXPECT_EQ(a.counts.reference_labels(), 1);
  // NIST's costs: one substitution (4) against a deletion and an insertion (6)
  auto n = align_transcriptions(V{"a"}, V{"b"}, "???", AlignmentRule::nist);
  EXPECT_EQ(n.counts.substitutions, 1);
}

}  // namespace
}  // namespace glossa::hmm
