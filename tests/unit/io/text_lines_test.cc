// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/text_lines.h"

#include <fstream>

#include "../test_util.h"

namespace glossa::io {
namespace {

TEST(TextLines, SkipsBlankLinesAndCommentsAndCountsEveryLine) {
  const std::string text = "# header\n\n  a 1  \r\n\t# indented comment\nb 2 3\n";
  TextLines lines(text, "f.txt", kHashComments);
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.number(), 3);
  EXPECT_EQ(lines.line(), "a 1");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "1");
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.number(), 5);
  EXPECT_EQ(lines.fields().size(), 3u);
  EXPECT_EQ(lines.real(2), 3.0);
  EXPECT_FALSE(lines.next());
}

TEST(TextLines, CommentsAnywhereAndNone) {
  const std::string text = "KEY = 1 # why\n#\nx # y\n";
  TextLines hash(text, "c", {'#', true});
  ASSERT_TRUE(hash.next());
  EXPECT_EQ(hash.line(), "KEY = 1");
  ASSERT_TRUE(hash.next());
  EXPECT_EQ(hash.line(), "x");
  EXPECT_FALSE(hash.next());
  TextLines plain(text, "c");
  int n = 0;
  while (plain.next()) ++n;
  EXPECT_EQ(n, 3);
}

TEST(TextLines, ErrorsNameTheFileTheLineAndTheField) {
  const std::string text = "\n1 x\n";
  TextLines lines(text, "data.tsv", kNoComments, 10);
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.number(), 11);
  EXPECT_GLOSSA_ERROR(lines.real(1, "a time"), "data.tsv: line 11: expected a time, found 'x'");
  EXPECT_GLOSSA_ERROR(lines.integer(2), "line 11: expected an integer in field 3, found 2 fields");
  EXPECT_GLOSSA_ERROR(lines.fail_at(1, "bad"), "data.tsv: line 11, column 2: bad");
  EXPECT_EQ(lines.integer(0), 1);
}

TEST(TextLines, OffsetsLeadToWhatFollowsALine) {
  const std::string text = "EST_File Track\r\nEST_Header_End\nBINARY";
  TextLines lines(text, "t");
  ASSERT_TRUE(lines.next());
  ASSERT_TRUE(lines.next());
  EXPECT_EQ(lines.line(), "EST_Header_End");
  EXPECT_EQ(text.substr(lines.line_end()), "BINARY");
  EXPECT_EQ(lines.line_start(), 16u);
}

TEST(TextLines, ReadsAFileAndKeepsItsText) {
  test::TempDir d;
  std::ofstream(d.file("x")) << "1\n2\n";
  TextLines lines = TextLines::read(d.file("x"));
  long sum = 0;
  while (lines.next()) sum += lines.integer(0);
  EXPECT_EQ(sum, 3);
  EXPECT_GLOSSA_ERROR(TextLines::read(d.file("missing")), "missing");
}

}  // namespace
}  // namespace glossa::io
