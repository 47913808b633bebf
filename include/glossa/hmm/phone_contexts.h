// SPDX-License-Identifier: GPL-3.0-or-later
// The phonetic contexts an HMM list defines, and the model it has for a phone between two of
// them, as HTK's HNet reads them when it expands a word network (HVite with context-dependent
// models).
//
// A context is a phone that appears left of a '-' or right of a '+' in a logical name. A phone is
// context-independent when the list has no model for it in a context (only its own name, as
// sil in a triphone list); a context-independent phone that is no context either is
// context-free: across words its neighbours see through it (HNet's CFWORDBOUNDARY), within
// words it ends the context.
//
// The model for phone p between contexts l and r: p itself if it is context-independent or has
// no context; else l-p+r, p+r where there is no left context, l-p where there is no right one
// (or the list has no contexts on that side); and where the list lacks that name, p itself.
//
// Which expansion HVite makes (HNet's ExpandWordNet): none when every phone of the dictionary
// is a model of the list and FORCECXTEXP is off; across words when ALLOWXWRDEXP is on and either
// FORCECXTEXP is on or the dictionary cannot be spelled with contexts inside words alone; else
// within words (a word's ends have no context).
#pragma once
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "glossa/hmm/dictionary.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/training_data.h"

namespace glossa::hmm {

enum class ContextExpansion { none, within_words, across_words };

class PhoneContexts {
 public:
  // Throws glossa::Error if a context-free model has contexts (HNet refuses such a list).
  explicit PhoneContexts(const std::vector<HmmListEntry>& list);
  std::size_t count() const { return names_.size(); }
  const std::string& name(int context) const { return names_[static_cast<std::size_t>(context - 1)]; }
  // HNet's GetHCIContext: 1 .. count() the phone's context; 0 a word boundary (a phone that
  // defines none, or no contexts at all); -1, across words only, a context-free phone.
  int context_of(std::string_view phone, bool across_words) const;
  bool independent(std::string_view phone) const;
  // The model index for phone between contexts left and right (0: none), or -1 if the list has
  // neither the context-dependent name nor the phone itself.
  int model(const ModelList& list, int left, const std::string& phone, int right) const;
  // The name model() looks up first, with "???" for an absent context: for messages.
  std::string describe(int left, const std::string& phone, int right) const;

 private:
  std::vector<std::string> names_;  // sorted
  std::unordered_map<std::string, int> index_;
  std::unordered_set<std::string> independent_, context_free_;
  bool left_ = false, right_ = false;  // the list has left (right) contexts at all
};

// HNet's choice, from FORCECXTEXP and ALLOWXWRDEXP. Throws glossa::Error if FORCECXTEXP is on
// and the list defines no contexts.
ContextExpansion choose_context_expansion(bool force, bool across_words, const Dictionary& dict, const ModelList& list,
                                          const PhoneContexts& contexts);

}  // namespace glossa::hmm
