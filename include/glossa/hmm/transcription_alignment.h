// SPDX-License-Identifier: GPL-3.0-or-later
// HResults' alignment of a recognised transcription with its reference: the dynamic
// programming match of two label sequences, and its hits, deletions, substitutions and
// insertions.
//
// The costs and the order in which ties are broken decide which of several equally cheap
// alignments is taken, and so the counts: they are HResults'. Labels of the null class (HResults
// -z, "???" by default; -e maps labels to it) cost nothing and count as nothing.
#pragma once
#include <string>
#include <vector>

namespace glossa::hmm {

// HTK's rule: substitution 10, deletion 7, insertion 7, a tie going to the hit or substitution,
// then to the insertion. NIST's (HResults -n): 4, 3, 3, a tie going to the deletion, then to
// the hit or substitution.
enum class AlignmentRule { htk, nist };

struct AlignmentCounts {
  int hits = 0, deletions = 0, substitutions = 0, insertions = 0;
  int errors() const { return deletions + substitutions + insertions; }
  int reference_labels() const { return hits + deletions + substitutions; }
};

// One step of the best path: reference label `ref` against recognised label `test` (a hit or a
// substitution), or one of them alone (test < 0: a deletion; ref < 0: an insertion).
struct AlignedPair {
  int ref = -1;
  int test = -1;
};

struct TranscriptionAlignment {
  AlignmentCounts counts;
  std::vector<AlignedPair> path;  // from the first labels to the last, null-class steps included
};

TranscriptionAlignment align_transcriptions(const std::vector<std::string>& reference, const std::vector<std::string>& recognised,
                                            const std::string& null_class, AlignmentRule rule = AlignmentRule::htk);

}  // namespace glossa::hmm
