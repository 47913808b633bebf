// SPDX-License-Identifier: GPL-3.0-or-later
// HHEd's macro-table order, which decides CO's physical names and the order of its tied list.
#include "glossa/tree/htk_name_table.h"

#include <gtest/gtest.h>

namespace glossa::tree {
namespace {

TEST(HtkNameTable, HashIsHModels) {
  // c + 31 h over the bytes, mod 250007
  EXPECT_EQ(htk_macro_hash("a"), 97u);
  EXPECT_EQ(htk_macro_hash("ab"), (97u * 31u + 98u) % 250007u);
  EXPECT_EQ(htk_macro_hash("a-b+c"), (((((97u * 31 + 45) * 31 + 98) * 31 + 43) * 31 + 99)) % 250007u);
}

TEST(HtkNameTable, CompactKeepsTheFirstInTableOrderAndListsInIt) {
  // "b" hashes below "c"; "a" below both: after CO the list runs a, b, c, and b's twin c maps to b.
  HtkNameTable t;
  t.load_list({{"c", "c"}, {"a", "a"}, {"b", "b"}});
  EXPECT_EQ(t.names('h'), (std::vector<std::string>{"a", "b", "c"}));
  std::map<std::string, std::string> phys{{"a", "a"}, {"b", "b"}, {"c", "c"}};
  auto id = [](const std::string& n) { return n == "a" ? std::vector<int>{1} : std::vector<int>{2}; };
  const auto list = t.compact(phys, id);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].logical, "a");
  EXPECT_EQ(list[1].logical, "b");
  EXPECT_EQ(list[1].physical, "b");
  EXPECT_EQ(list[2].logical, "c");
  EXPECT_EQ(list[2].physical, "b");
}

TEST(HtkNameTable, ABucketListsItsNewestFirstAndReplacingReversesIt) {
  // "Aa" and "BB" share a bucket (65*31+97 = 66*31+66).
  ASSERT_EQ(htk_macro_hash("Aa"), htk_macro_hash("BB"));
  HtkNameTable loaded;
  loaded.load_list({{"Aa", "Aa"}, {"BB", "BB"}});
  EXPECT_EQ(loaded.names('l'), (std::vector<std::string>{"BB", "Aa"}));  // InitHMMSet: newest first
  HtkNameTable swapped;
  swapped.replace_with(loaded);  // SwapLists walks the bucket and inserts each at its head
  EXPECT_EQ(swapped.names('l'), (std::vector<std::string>{"Aa", "BB"}));
}

}  // namespace
}  // namespace glossa::tree
