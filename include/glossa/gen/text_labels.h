// SPDX-License-Identifier: GPL-3.0-or-later
// Labels for a sentence nobody has recorded: tone-numbered pinyin through the lexicon to the
// untimed phone labels generation takes (their durations then come from duration models).
//
//   io::Labels l = gen::pinyin_labels("ni3 hao3 , shi4 jie4 .", io::read_lexicon("lexicon"), "<text>");
#pragma once

#include <string>

#include "glossa/io/label.h"
#include "glossa/io/lexicon.h"

namespace glossa::gen {

// sil, each syllable's phones (its tone taken off, spelt by the lexicon), `sp` for a pause
// (, . ? ! ;) between syllables, sil. Throws glossa::Error naming `source` for a syllable the
// lexicon lacks or a sentence without syllables.
io::Labels pinyin_labels(const std::string& sentence, const io::Lexicon& lexicon, const std::string& source, const std::string& sil = "sil",
                         const std::string& sp = "sp");

}  // namespace glossa::gen
