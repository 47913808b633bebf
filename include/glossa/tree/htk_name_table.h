// SPDX-License-Identifier: GPL-3.0-or-later
// The order in which HTK's HHEd lists its models: its macro hash table (HModel.c), where a
// name's bucket is (c + 31 * h over its bytes) mod 250007 and a bucket lists its newest entry
// first. HHEd's CO keeps the first of each group of identical models in this order as the
// physical one and writes the tied list in it, so an editor that tracks the table writes the
// same tied list as HHEd, line for line.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "glossa/hmm/model_set.h"

namespace glossa::tree {

std::uint32_t htk_macro_hash(std::string_view name);

class HtkNameTable {
 public:
  // HModel's InitHMMSet: per list line, the physical name (when new), then the logical one.
  void load_list(const std::vector<hmm::HmmListEntry>& list);
  // HHEd's SwapLists: this table's model names replaced by those of `other`, in its order.
  void replace_with(const HtkNameTable& other);
  // HHEd's CO: `physical_of` maps each logical name to its model, and `identity` gives each
  // physical model what makes two of them the same model (empty: like no other). Returns the
  // tied list in HHEd's order (logical, physical).
  template <class Identity>
  std::vector<hmm::HmmListEntry> compact(const std::map<std::string, std::string>& physical_of, Identity identity);

  std::vector<std::string> names(char type) const;  // 'l' logical or 'h' physical, in table order

 private:
  struct Entry {
    char type;  // 'l', 'h', or '*' once deleted
    std::string name;
  };
  void insert(char type, const std::string& name);
  std::map<std::uint32_t, std::vector<Entry>> buckets_;  // each bucket newest first
};

template <class Identity>
std::vector<hmm::HmmListEntry> HtkNameTable::compact(const std::map<std::string, std::string>& physical_of, Identity identity) {
  // The physical models in table order; each takes the first identical one before it.
  std::map<std::vector<int>, std::string> first;
  std::map<std::string, std::string> rep;
  for (auto& [h, bucket] : buckets_)
    for (Entry& e : bucket) {
      if (e.type != 'h') continue;
      const std::vector<int> id = identity(e.name);
      std::string to = e.name;
      if (!id.empty()) to = first.emplace(id, e.name).first->second;
      if (to != e.name) e.type = '*';
      rep[e.name] = to;
    }
  // A logical name whose model went is entered anew at the head of its bucket.
  std::map<std::string, std::string> target;
  for (auto& [h, bucket] : buckets_) {
    std::vector<Entry> fresh;
    for (Entry& e : bucket) {
      if (e.type != 'l') continue;
      const auto p = physical_of.find(e.name);
      const std::string& phys = p == physical_of.end() ? e.name : p->second;
      const auto r = rep.find(phys);
      target[e.name] = r == rep.end() ? phys : r->second;
      if (r != rep.end() && r->second != phys) {
        fresh.insert(fresh.begin(), Entry{'l', e.name});
        e.type = '*';
      }
    }
    bucket.insert(bucket.begin(), fresh.begin(), fresh.end());
  }
  std::vector<hmm::HmmListEntry> out;
  for (const std::string& l : names('l')) out.push_back({l, target[l]});
  return out;
}

}  // namespace glossa::tree
