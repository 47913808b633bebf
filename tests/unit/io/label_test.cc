// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/label.h"
#include "glossa/io/mlf.h"
#include "glossa/io/script.h"

#include "../test_util.h"

namespace glossa::io {
namespace {

TEST(Label, ParsesTimesScoresAndStateLevelLines) {
  Labels l = parse_htk_labels(
      "0 2000000 sp\n"
      "2000000 2399000 DH -12.5\n"
      "\n"
      "2399000 2500000 a-b+c[2] a-b+c\n"
      "2500000 2698000 a-b+c[3]\n"
      "sil\n",
      "x.lab");
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[0].start, 0);
  EXPECT_EQ(l[0].end, 2000000);
  EXPECT_EQ(l[1].name, "DH");
  EXPECT_DOUBLE_EQ(*l[1].score, -12.5);
  EXPECT_EQ(l[2].name, "a-b+c[2]");
  ASSERT_EQ(l[2].aux.size(), 1u);
  EXPECT_EQ(l[2].aux[0].name, "a-b+c");
  EXPECT_FALSE(l[4].timed());
  EXPECT_EQ(format_htk_labels(l),
            "0 2000000 sp\n2000000 2399000 DH -12.5\n2399000 2500000 a-b+c[2] a-b+c\n"
            "2500000 2698000 a-b+c[3]\nsil\n");
}

TEST(Label, RoundTripsThroughAFile) {
  test::TempDir dir;
  Labels l = {{0, 50000, "x^a-b+c=d", std::nullopt, {}}, {50000, 150000, "b", -3.25, {{"word", 1.5}}}};
  write_htk_labels(dir.file("a.lab"), l);
  Labels r = read_htk_labels(dir.file("a.lab"));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].name, "b");
  EXPECT_DOUBLE_EQ(*r[1].score, -3.25);
  EXPECT_EQ(r[1].aux[0].name, "word");
  EXPECT_DOUBLE_EQ(*r[1].aux[0].score, 1.5);
}

TEST(Label, ErrorsNameTheLine) {
  EXPECT_GLOSSA_ERROR(parse_htk_labels("0 10 a\n20 10 b\n", "bad.lab"), "bad.lab: line 2: label ends");
  EXPECT_GLOSSA_ERROR(parse_htk_labels("0 10 a\n5 3\n", "n.lab"), "line 2");
}

TEST(Mlf, ParsesFindsAndRoundTrips) {
  const char* text =
      "#!MLF!#\n"
      "\"*/utt1.lab\"\n0 100 a\n100 200 b\n.\n"
      "\"utt2.lab\"\n0 300 c\n.\n";
  Mlf m = parse_mlf(text, "x.mlf");
  ASSERT_EQ(m.entries.size(), 2u);
  ASSERT_NE(m.find("feat/utt1.htk"), nullptr);
  EXPECT_EQ(m.find("feat/utt1.htk")->at(1).name, "b");
  ASSERT_NE(m.find("other/dir/utt2.htk"), nullptr);
  EXPECT_EQ(m.find("utt3.htk"), nullptr);
  ASSERT_NE(m.find("utt1.htk"), nullptr);  // no folder: "./utt1.lab" matches "*/utt1.lab"
  EXPECT_EQ(format_mlf(m), "#!MLF!#\n\"*/utt1.lab\"\n0 100 a\n100 200 b\n.\n\"utt2.lab\"\n0 300 c\n.\n");
}

TEST(Mlf, ErrorsNameTheLine) {
  EXPECT_GLOSSA_ERROR(parse_mlf("\"a.lab\"\n", "m.mlf"), "m.mlf: line 1: expected '#!MLF!#'");
  EXPECT_GLOSSA_ERROR(parse_mlf("#!MLF!#\n\"a.lab\"\n0 1 a\n", "m.mlf"), "not ended by a '.'");
  EXPECT_GLOSSA_ERROR(parse_mlf("#!MLF!#\n\"a.lab\"\n0 1 a\n2 1 b\n.\n", "m.mlf"), "m.mlf: line 4");
  EXPECT_GLOSSA_ERROR(parse_mlf("#!MLF!#\n\"*.lab\" -> dir\n", "m.mlf"), "not supported");
}

TEST(Mlf, AlternativesAfterEachTripleSlashRoundTrip) {
  const std::string text = "#!MLF!#\n\"*/u.rec\"\n0 1 a -3.5\n1 2 b\n///\n0 2 c\n///\n0 1 a\n.\n";
  Mlf m = parse_mlf(text, "n.mlf");
  ASSERT_EQ(m.entries.size(), 1u);
  EXPECT_EQ(m.entries[0].labels.size(), 2u);
  ASSERT_EQ(m.entries[0].alternatives.size(), 2u);
  EXPECT_EQ(m.entries[0].alternatives[0][0].name, "c");
  EXPECT_EQ(m.entries[0].alternatives[1][0].name, "a");
  EXPECT_EQ(format_mlf(m), text);
  // a label file too; a bad line is placed in the file, not in its alternative
  auto alts = parse_htk_label_alternatives("a\n///\nb\nc\n", "u.rec");
  ASSERT_EQ(alts.size(), 2u);
  EXPECT_EQ(alts[1].size(), 2u);
  EXPECT_EQ(format_htk_label_alternatives(alts[0], {alts.begin() + 1, alts.end()}), "a\n///\nb\nc\n");
  EXPECT_GLOSSA_ERROR(parse_htk_label_alternatives("a\n///\nb\n5 1 c\n", "u.rec"), "u.rec: line 4");
  EXPECT_GLOSSA_ERROR(parse_htk_labels("a\n///\nb\n", "u.lab"), "u.lab: line 2");
}

TEST(Mlf, PatternsFollowHtk) {
  EXPECT_TRUE(mlf_pattern_matches("*/a.lab", "x/y/a.lab"));
  EXPECT_TRUE(mlf_pattern_matches("*", "anything"));
  EXPECT_TRUE(mlf_pattern_matches("a?c.lab", "abc.lab"));
  EXPECT_TRUE(mlf_pattern_matches("a%c.lab", "abc.lab"));
  EXPECT_FALSE(mlf_pattern_matches("*/a.lab", "x/b.lab"));
}

TEST(Script, OneOrTwoColumns) {
  auto s = parse_script("a.ema a.htk\n\nb.ema b.htk\n", "l.scp", ScriptColumns::two);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].in, "b.ema");
  EXPECT_EQ(s[1].out, "b.htk");
  EXPECT_EQ(s[1].line, 3);
  EXPECT_GLOSSA_ERROR(parse_script("a b c\n", "l.scp"), "l.scp: line 1: expected one path or an 'in out' pair");
  EXPECT_GLOSSA_ERROR(parse_script("a\n", "l.scp", ScriptColumns::two), "expected an 'in out' pair");
}

TEST(Label, TriStripIsHtks) {
  EXPECT_EQ(tri_strip("a-b+c"), "b");
  EXPECT_EQ(tri_strip("a-b"), "b");
  EXPECT_EQ(tri_strip("b+c"), "b");
  EXPECT_EQ(tri_strip("sil"), "sil");
  EXPECT_EQ(tri_strip("a-b+c+d"), "b+c");  // the last '+', as HLabel cuts
  EXPECT_EQ(tri_strip("a-b-c+d"), "b-c");  // the first '-'
}

}  // namespace
}  // namespace glossa::io
