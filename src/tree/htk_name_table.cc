// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/htk_name_table.h"

#include <set>

namespace glossa::tree {

std::uint32_t htk_macro_hash(std::string_view name) {
  constexpr std::uint32_t kBuckets = 250007;
  std::uint32_t h = 0;
  for (char c : name) h = static_cast<std::uint32_t>(static_cast<signed char>(c)) + 31u * h;  // C's char is signed here
  return h % kBuckets;
}

void HtkNameTable::insert(char type, const std::string& name) {
  auto& bucket = buckets_[htk_macro_hash(name)];
  bucket.insert(bucket.begin(), Entry{type, name});
}

void HtkNameTable::load_list(const std::vector<hmm::HmmListEntry>& list) {
  std::set<std::string> physical;
  for (const auto& e : list) {
    if (physical.insert(e.physical).second) insert('h', e.physical);
    insert('l', e.logical);
  }
}

void HtkNameTable::replace_with(const HtkNameTable& other) {
  for (auto& [h, bucket] : buckets_)
    for (Entry& e : bucket)
      if (e.type == 'l' || e.type == 'h') e.type = '*';
  for (const auto& [h, bucket] : other.buckets_)
    for (const Entry& e : bucket)
      if (e.type == 'l' || e.type == 'h') insert(e.type, e.name);
}

std::vector<std::string> HtkNameTable::names(char type) const {
  std::vector<std::string> out;
  for (const auto& [h, bucket] : buckets_)
    for (const Entry& e : bucket)
      if (e.type == type) out.push_back(e.name);
  return out;
}

}  // namespace glossa::tree
