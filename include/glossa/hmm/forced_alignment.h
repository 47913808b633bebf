// SPDX-License-Identifier: GPL-3.0-or-later
// Forced alignment around the Viterbi search (viterbi_align.h): what to align (a transcript's
// phones, or a pinyin sentence spelt by a lexicon and framed by silence), and the alignment as
// HTK labels, phone level or state level (HTS's "NAME[s]" state alignments).
//
//   hmm::ModelList list(set, hmm::read_hmm_list("monophones"));
//   auto seq = hmm::align_sequence(hmm::pinyin_transcript({"ni3", "hao3"}, lexicon, "sil", "sp", "prompts"), list, "utt.mfc");
//   io::Labels l = hmm::alignment_labels(hmm::viterbi_align(set, seq, feats, inf, "utt.mfc"), seq, feats.sample_period, {});
#pragma once
#include <string>
#include <vector>

#include "glossa/hmm/training_data.h"
#include "glossa/hmm/viterbi_align.h"
#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"

namespace glossa::hmm {

struct TranscriptPhone {
  std::string name;
  bool optional = false;  // the aligner may pass over it (an sp between syllables)
};

// Label names in order; those equal to `sp` (when not empty) are optional.
std::vector<TranscriptPhone> label_transcript(const io::Labels& labels, const std::string& sp);

// `sil`, each syllable's phones (its tone taken off, spelt by the lexicon), an optional `sp`
// between syllables (none when `sp` is empty), `sil`. Pauses in the syllables are skipped.
// Throws glossa::Error naming `source` and `place` for a syllable the lexicon lacks.
std::vector<TranscriptPhone> pinyin_transcript(const std::vector<std::string>& syllables, const io::Lexicon& lexicon,
                                               const std::string& sil, const std::string& sp, const std::string& source,
                                               const std::string& place = "");

// The models of the phones. Throws glossa::Error naming `source` for a phone the list lacks.
std::vector<AlignItem> align_sequence(const std::vector<TranscriptPhone>& phones, const ModelList& list, const std::string& source);

struct AlignmentLabelOptions {
  bool states = false;  // one label per state, "NAME[s]", the phone's name beside its first
  bool scores = false;  // log likelihoods beside the times
};
// period: the features' frame period, 100 ns.
io::Labels alignment_labels(const Alignment& alignment, const std::vector<AlignItem>& sequence, long long period,
                            const AlignmentLabelOptions& options = {});

}  // namespace glossa::hmm
