// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/phone_contexts.h"

#include "../test_util.h"

namespace glossa::hmm {
namespace {

// A set with one model per physical name, and the list mapping logical names to them.
struct Listed {
  ModelSet set;
  std::vector<HmmListEntry> entries;
  Listed(std::initializer_list<std::pair<const char*, const char*>> names) {
    for (const auto& [logical, physical] : names) {
      if (!set.find(physical)) set.models.push_back({physical, {}, -1});
      entries.push_back({logical, physical});
    }
  }
  std::string name_of(const ModelList& list, const PhoneContexts& c, int l, const char* p, int r) const {
    const int m = c.model(list, l, p, r);
    return m < 0 ? "-" : set.models[static_cast<std::size_t>(m)].name;
  }
};

TEST(PhoneContexts, ContextsIndependentAndContextFreePhones) {
  const Listed t{{"sil", "sil"}, {"sp", "sp"}, {"a", "a"}, {"sil-a+b", "A1"}, {"b-a+sil", "A2"}, {"a-b+a", "B"}};
  const PhoneContexts c(t.entries);
  ASSERT_EQ(c.count(), 3u);  // a, b, sil: sorted
  EXPECT_EQ(c.name(1), "a");
  EXPECT_EQ(c.name(3), "sil");
  EXPECT_TRUE(c.independent("sil"));            // only its own name
  EXPECT_FALSE(c.independent("a"));             // a-b+a and others
  EXPECT_EQ(c.context_of("sil-a+b", true), 1);  // by the centre phone
  EXPECT_EQ(c.context_of("sp", true), -1);      // no context: seen through across words
  EXPECT_EQ(c.context_of("sp", false), 0);      // a word boundary within words
  EXPECT_EQ(c.context_of("zz", true), 0);
}

TEST(PhoneContexts, TheModelForAPhoneBetweenTwoContextsAsHNetFindsIt) {
  const Listed t{{"sil", "sil"}, {"a", "a"}, {"b", "b"}, {"sil-a+b", "A1"}, {"a+b", "A3"}, {"b-a", "A4"}, {"a-b+a", "B"}};
  const ModelList list(t.set, t.entries);
  const PhoneContexts c(t.entries);                   // contexts a=1, b=2, sil=3
  EXPECT_EQ(t.name_of(list, c, 3, "a", 2), "A1");     // l-p+r
  EXPECT_EQ(t.name_of(list, c, 0, "a", 2), "A3");     // no left context: p+r
  EXPECT_EQ(t.name_of(list, c, 2, "a", 0), "A4");     // no right context: l-p
  EXPECT_EQ(t.name_of(list, c, 1, "a", 1), "a");      // a-a+a is not listed: the phone itself
  EXPECT_EQ(t.name_of(list, c, 0, "b", 0), "b");      // no contexts
  EXPECT_EQ(t.name_of(list, c, 1, "sil", 2), "sil");  // context-independent
  EXPECT_EQ(c.describe(0, "a", 2), "\?\?\?-a+b");
  const Listed only{{"sil", "sil"}, {"sil-a+b", "A"}, {"a-b+sil", "B"}};
  const ModelList list2(only.set, only.entries);
  const PhoneContexts c2(only.entries);
  EXPECT_EQ(c2.model(list2, 0, "a", 2), -1);  // neither a+sil nor a
}

TEST(PhoneContexts, WhichExpansionHviteMakes) {
  const Listed t{{"sil", "sil"}, {"a", "a"}, {"b", "b"}, {"sil-a+b", "A1"}, {"a-b+sil", "B"}};
  const ModelList list(t.set, t.entries);
  const PhoneContexts c(t.entries);
  const Dictionary phones = parse_dictionary("a a\nb b\nsil sil\n", "d");
  EXPECT_EQ(choose_context_expansion(false, true, phones, list, c), ContextExpansion::none);  // every phone a model
  EXPECT_EQ(choose_context_expansion(true, false, phones, list, c), ContextExpansion::within_words);
  EXPECT_EQ(choose_context_expansion(true, true, phones, list, c), ContextExpansion::across_words);
  // no model "a": contexts inside the word spell "sab" (sil-a+b, then b), not "ab" (a+b, a)
  const Listed no_a{{"sil", "sil"}, {"b", "b"}, {"sil-a+b", "A1"}, {"a-b+sil", "B"}};
  const ModelList list3(no_a.set, no_a.entries);
  const PhoneContexts c3(no_a.entries);
  EXPECT_EQ(choose_context_expansion(false, true, parse_dictionary("sab sil a b\n", "d"), list3, c3), ContextExpansion::within_words);
  EXPECT_EQ(choose_context_expansion(false, true, parse_dictionary("ab a b\n", "d"), list3, c3), ContextExpansion::across_words);
  const Listed mono{{"a", "a"}, {"b", "b"}};
  const ModelList list2(mono.set, mono.entries);
  EXPECT_GLOSSA_ERROR(choose_context_expansion(true, true, phones, list2, PhoneContexts(mono.entries)), "no contexts");
}

}  // namespace
}  // namespace glossa::hmm
