// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/textgrid.h"

#include "../test_util.h"

namespace glossa::io {
namespace {

const char* kLong =
    "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0 \nxmax = 0.9 \ntiers? <exists> \n"
    "size = 2 \nitem []: \n    item [1]:\n        class = \"IntervalTier\" \n        name = \"phones\" \n"
    "        xmin = 0 \n        xmax = 0.9 \n        intervals: size = 3 \n"
    "        intervals [1]:\n            xmin = 0 \n            xmax = 0.3 \n            text = \"sil\" \n"
    "        intervals [2]:\n            xmin = 0.3 \n            xmax = 0.6 \n            text = \"a\"\"b\" \n"
    "        intervals [3]:\n            xmin = 0.6 \n            xmax = 0.9 \n            text = \"\" \n"
    "    item [2]:\n        class = \"TextTier\" \n        name = \"events\" \n        xmin = 0 \n"
    "        xmax = 0.9 \n        points: size = 1 \n        points [1]:\n            number = 0.45 \n"
    "            mark = \"click\" \n";

const char* kShort =
    "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n0.9\n<exists>\n1\n\"IntervalTier\"\n"
    "\"words\"\n0\n0.9\n2\n0\n0.4\n\"ni\"\n0.4\n0.9\n\"hao\"\n";

TEST(TextGrid, LongForm) {
  TextGrid g = parse_textgrid(kLong, "a.TextGrid");
  ASSERT_EQ(g.tiers.size(), 2u);
  const TextGridTier* p = g.tier("phones");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->items.size(), 3u);
  EXPECT_EQ(p->items[1].text, "a\"b");
  EXPECT_DOUBLE_EQ(p->items[2].xmax, 0.9);
  EXPECT_EQ(g.tier("events")->items[0].text, "click");
}

TEST(TextGrid, ShortForm) {
  TextGrid g = parse_textgrid(kShort, "b.TextGrid");
  ASSERT_EQ(g.tiers.size(), 1u);
  EXPECT_EQ(g.tiers[0].name, "words");
  EXPECT_EQ(g.tiers[0].items[1].text, "hao");
}

TEST(TextGrid, Utf16WithBom) {
  std::string s = "\xFF\xFE";
  for (char c : std::string(kShort)) {
    s += c;
    s += '\0';
  }
  TextGrid g = parse_textgrid(s, "c.TextGrid");
  EXPECT_EQ(g.tiers[0].items[0].text, "ni");
}

TEST(TextGrid, Errors) {
  EXPECT_GLOSSA_ERROR(parse_textgrid("File type = \"ooTextFile\"\nObject class = \"Sound\"\n", "s"), "not a TextGrid");
  std::string cut(kShort);
  cut.resize(cut.size() - 12);
  EXPECT_GLOSSA_ERROR(parse_textgrid(cut, "t"), "file ends where");
}

}  // namespace
}  // namespace glossa::io
