// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/phone_contexts.h"

#include <algorithm>

#include "glossa/io/label.h"
#include "glossa/util/error.h"

namespace glossa::hmm {

PhoneContexts::PhoneContexts(const std::vector<HmmListEntry>& list) {
  std::unordered_set<std::string> contexts, bases, dependent;
  for (const HmmListEntry& e : list) {
    const std::string& n = e.logical;
    const std::string base = io::tri_strip(n);
    bases.insert(base);
    if (n != base) dependent.insert(base);
    if (const std::size_t minus = n.find('-'); minus != std::string::npos) {
      contexts.insert(n.substr(0, minus));
      left_ = true;
    }
    if (const std::size_t plus = n.find('+'); plus != std::string::npos) {
      contexts.insert(n.substr(plus + 1));
      right_ = true;
    }
  }
  names_.assign(contexts.begin(), contexts.end());
  std::sort(names_.begin(), names_.end());
  for (std::size_t c = 0; c < names_.size(); ++c) index_.emplace(names_[c], static_cast<int>(c) + 1);
  for (const std::string& b : bases)
    if (!dependent.count(b)) independent_.insert(b);
  for (const HmmListEntry& e : list)
    if (!index_.count(io::tri_strip(e.logical))) {
      if (!independent(e.logical))
        throw Error("the HMM list's model '" + e.logical +
                    "' defines no context and is not context-independent (HNet refuses such a list)");
      context_free_.insert(e.logical);
    }
}

int PhoneContexts::context_of(std::string_view phone, bool across_words) const {
  if (names_.empty()) return 0;
  const std::string base = io::tri_strip(phone);
  if (auto it = index_.find(base); it != index_.end()) return it->second;
  if (context_free_.count(base)) return across_words ? -1 : 0;
  return 0;
}

bool PhoneContexts::independent(std::string_view phone) const { return names_.empty() || independent_.count(std::string(phone)) > 0; }

namespace {
// The name to look up first (HNet's FindModel, biphones not forced); each context it names is one
std::string first_name(const PhoneContexts& c, bool left, bool right, int l, const std::string& p, int r) {
  if ((l <= 0 && r <= 0) || c.independent(p)) return p;
  if ((l == 0 || !left) && r > 0) return p + "+" + c.name(r);
  if ((r == 0 || !right) && l > 0) return c.name(l) + "-" + p;
  return c.name(l) + "-" + p + "+" + c.name(r);
}
}  // namespace

int PhoneContexts::model(const ModelList& list, int left, const std::string& phone, int right) const {
  const int m = list.find(first_name(*this, left_, right_, left, phone, right));
  return m >= 0 ? m : list.find(phone);
}

std::string PhoneContexts::describe(int left, const std::string& phone, int right) const {
  return (left > 0 ? name(left) : std::string("???")) + "-" + phone + "+" + (right > 0 ? name(right) : std::string("???"));
}

ContextExpansion choose_context_expansion(bool force, bool across_words, const Dictionary& dict, const ModelList& list,
                                          const PhoneContexts& contexts) {
  bool closed = true;  // every phone of the dictionary a model of the list (HNet's ClosedDict)
  for (const std::string& w : dict.words)
    for (const Pronunciation& p : *dict.find(w))
      for (const std::string& ph : p.phones) closed = closed && list.find(ph) >= 0;
  if (!force && closed) return ContextExpansion::none;
  if (force && contexts.count() == 0) throw Error("FORCECXTEXP = T, but the HMM list defines no contexts");
  if (contexts.count() == 0) return ContextExpansion::none;
  if (!across_words) return ContextExpansion::within_words;
  if (force) return ContextExpansion::across_words;
  // across words only where contexts inside words cannot spell the dictionary (HNet's InternalDict)
  for (const std::string& w : dict.words)
    for (const Pronunciation& p : *dict.find(w))
      for (std::size_t i = 0; i < p.phones.size(); ++i) {
        int l = 0, r = 0;
        for (std::size_t j = i; j-- > 0;)
          if ((l = contexts.context_of(p.phones[j], false)) >= 0) break;
        for (std::size_t j = i + 1; j < p.phones.size(); ++j)
          if ((r = contexts.context_of(p.phones[j], false)) >= 0) break;
        if (contexts.model(list, std::max(l, 0), p.phones[i], std::max(r, 0)) < 0) return ContextExpansion::across_words;
      }
  return ContextExpansion::within_words;
}

}  // namespace glossa::hmm
