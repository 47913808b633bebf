// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include "../test_util.h"
#include "glossa/tree/cluster.h"
#include "glossa/tree/context.h"
#include "glossa/tree/decision_tree.h"
#include "glossa/tree/hhed_script.h"

namespace glossa::tree {
namespace {

TEST(ItemList, PatternsAndTargets) {
  ItemList a = parse_item_list("{(a,*-a+*,\"a+*\").state[2]}", "x");
  EXPECT_EQ(a.patterns, (std::vector<std::string>{"a", "*-a+*", "a+*"}));
  EXPECT_EQ(a.target, ItemList::Target::state);
  EXPECT_EQ(a.states, std::vector<int>{2});
  ItemList b = parse_item_list("{*.state[2-4]}", "x");
  EXPECT_EQ(b.states, (std::vector<int>{2, 3, 4}));
  ItemList c = parse_item_list("{ *-a+*.transP }", "x");
  EXPECT_EQ(c.target, ItemList::Target::transitions);
  EXPECT_EQ(parse_item_list("{ m-*, n-* }", "x").patterns, (std::vector<std::string>{"m-*", "n-*"}));
  EXPECT_GLOSSA_ERROR(parse_item_list("{(a,b}", "q.hed: line 3"), "q.hed: line 3: unbalanced");
  EXPECT_GLOSSA_ERROR(parse_item_list("{a.mix[2]}", "x"), "unsupported item part '.mix[2]'");
  EXPECT_GLOSSA_ERROR(parse_item_list("{a.state[2],b.transP}", "x"), "same part");
  // HTS's per-stream items and HHEd's mixtures for MU
  ItemList d = parse_item_list("{*.state[2].stream[2-4]}", "x");
  EXPECT_EQ(d.states, std::vector<int>{2});
  EXPECT_EQ(d.streams, (std::vector<int>{2, 3, 4}));
  EXPECT_FALSE(d.mixtures);
  ItemList mix = parse_item_list("{*.state[2-6].mix}", "x");
  EXPECT_EQ(mix.states, (std::vector<int>{2, 3, 4, 5, 6}));
  EXPECT_TRUE(mix.streams.empty());
  EXPECT_TRUE(mix.mixtures);
  EXPECT_TRUE(parse_item_list("{a.state[3].stream[1].mix}", "x").mixtures);
  EXPECT_GLOSSA_ERROR(parse_item_list("{a.state[2].mix[1-2]}", "x"), "single mixture components (.mix[1-2]) are not taken");
  EXPECT_GLOSSA_ERROR(parse_item_list("{a.state[2].stream[0]}", "x"), "bad stream index '0'");
  EXPECT_GLOSSA_ERROR(parse_item_list("{a.state[2].mix,b.state[2]}", "x"), "same part");
}

TEST(HhedScript, CommandsCommentsAndErrors) {
  auto cmds = parse_hhed_script("// comment\nRO 100 stats\nQS \"L-a\" {a-*}\nTB 350 \"s2_\" {*.state[2]}\n# more\nAU full\nSH\n", "t.hed");
  ASSERT_EQ(cmds.size(), 5u);
  EXPECT_EQ(cmds[0].args, (std::vector<std::string>{"100", "stats"}));
  EXPECT_EQ(cmds[1].items.patterns, std::vector<std::string>{"a-*"});
  EXPECT_EQ(cmds[2].args[1], "s2_");
  EXPECT_EQ(cmds[2].line, 4);
  EXPECT_GLOSSA_ERROR(parse_hhed_script("SH\nFOO x\n", "t.hed"), "t.hed: line 2: unknown or unsupported command 'FOO'");
  EXPECT_GLOSSA_ERROR(parse_hhed_script("TB 350\n", "t.hed"), "t.hed: line 1: TB expects 2 argument(s)");
  EXPECT_GLOSSA_ERROR(parse_hhed_script("QS \"a\"\n", "t.hed"), "t.hed: line 1: QS expects an item list");
  EXPECT_GLOSSA_ERROR(parse_hhed_script("SH extra\n", "t.hed"), "unexpected 'extra' after SH");
}

TEST(Trees, RoundTripAndLookup) {
  TreeSet ts;
  ts.questions = {{"R-Nasal", {"*+m", "*+n"}}, {"L-a", {"a-*"}}};
  DecisionTree t;
  t.patterns = {"*-b+*"};
  t.state = 3;
  t.nodes = {{0, {1, ""}, {-1, "b_s3_3"}}, {1, {-1, "b_s3_1"}, {-1, "b_s3_2"}}};
  ts.trees.push_back(t);
  DecisionTree single;
  single.patterns = {"*-b+*"};
  single.state = 2;
  single.single_leaf = "b_s2_1";
  ts.trees.push_back(single);
  const std::string text = format_trees(ts);
  TreeSet back = parse_trees(text, "trees");
  EXPECT_EQ(format_trees(back), text);
  EXPECT_EQ(*back.leaf_for("x-b+m", 3), "b_s3_3");
  EXPECT_EQ(*back.leaf_for("a-b+x", 3), "b_s3_2");
  EXPECT_EQ(*back.leaf_for("c-b+x", 3), "b_s3_1");
  EXPECT_EQ(*back.leaf_for("c-b+x", 2), "b_s2_1");
  EXPECT_EQ(back.leaf_for("c-d+x", 3), nullptr);
  // HTK 3.4.1's layout: id, question (single-quoted), no, yes; a tree over patterns as HHEd -p names it.
  EXPECT_NE(text.find("{(*-b+*)}[3]\n{\n   0                'R-Nasal'      -1      \"b_s3_3\" \n"), std::string::npos) << text;
}

TEST(Trees, HtkBasePhoneTreesServeEveryModelOfThatPhone) {
  const std::string htk =
      "QS 'L-a' { \"a-*\" }\nQS 'R\\'q' { \"*+q\" }\n\n"
      "b[2]\n{\n   0  'L-a'  -1  \"ST_b_2_1\" \n  -1  'R\\'q'  \"ST_b_2_2\"  \"ST_b_2_1\" \n}\n\n"
      "sil[3]\n   \"ST_sil_3_1\"\n\n";
  TreeSet ts = parse_trees(htk, "trees");
  ASSERT_EQ(ts.trees.size(), 2u);
  EXPECT_EQ(ts.trees[0].base, "b");
  EXPECT_EQ(ts.questions[1].name, "R'q");
  EXPECT_EQ(*ts.leaf_for("a-b+x", 2), "ST_b_2_1");
  EXPECT_EQ(*ts.leaf_for("b+q", 2), "ST_b_2_1");  // a merged leaf under two parents
  EXPECT_EQ(*ts.leaf_for("b", 2), "ST_b_2_2");
  EXPECT_EQ(*ts.leaf_for("sil", 3), "ST_sil_3_1");
  EXPECT_EQ(ts.leaf_for("a-c+x", 2), nullptr);
  EXPECT_EQ(format_trees(parse_trees(format_trees(ts), "again")), format_trees(ts));
  EXPECT_NE(format_trees(ts).find("QS 'R\\'q' { \"*+q\" }\n"), std::string::npos);
  EXPECT_GLOSSA_ERROR(parse_trees("QS 'a' { \"a-*\" }\nb\n   \"x\"\n", "t"), "trees over whole models are not supported");
  EXPECT_GLOSSA_ERROR(parse_trees("QS 'a' { \"a-*\" }\nb[2].stream[1]\n   \"x\"\n", "t"), "is for one stream");
}

TEST(Trees, ReadsHtsPatternHeadersAndWritesThemBack) {
  // HTS's HHEd -p names a tree by its TB item list: {(sil)}[2], {(*-a+*,a+*)}[3]; bare QS names.
  TreeSet ts = parse_trees("QS R-x { \"*+x\" }\n\n{(sil)}[2]\n   \"s2\"\n\n{(*-a+*,a+*)}[3]\n{\n   0 R-x \"a3_1\" \"a3_2\"\n}\n", "t");
  ASSERT_EQ(ts.trees.size(), 2u);
  EXPECT_TRUE(ts.trees[0].base.empty());
  EXPECT_EQ(ts.trees[0].patterns, std::vector<std::string>{"sil"});
  EXPECT_EQ(*ts.leaf_for("sil", 2), "s2");
  EXPECT_EQ(*ts.leaf_for("a+x", 3), "a3_2");
  EXPECT_EQ(ts.leaf_for("x-a", 3), nullptr);  // not one of its patterns
  const std::string text = format_trees(ts);
  EXPECT_NE(text.find("{(*-a+*,a+*)}[3]\n"), std::string::npos) << text;
  EXPECT_EQ(format_trees(parse_trees(text, "again")), text);
  // names that would end a bare word are escaped and read back
  TreeSet odd;
  odd.questions = {{"q", {"*"}}};
  DecisionTree t;
  t.base = "a,b c";
  t.state = 2;
  t.single_leaf = "x";
  odd.trees.push_back(t);
  const std::string o = format_trees(odd);
  EXPECT_EQ(parse_trees(o, "odd").trees.at(0).base, "a,b c") << o;
}

TEST(Trees, ReadsHtsStyleTreesAndRejectsBrokenOnes) {
  TreeSet ts = parse_trees(
      "QS C-a { \"*-a+*\" }\nQS R-b { \"*+b\" }\n\n{*}[2]\n{\n   0 C-a  -1  \"s2_1\"\n  -1 R-b  \"s2_2\"  \"s2_3\"\n}\n\n{*}[3]\n   "
      "\"s3_1\"\n",
      "t");
  ASSERT_EQ(ts.trees.size(), 2u);
  EXPECT_EQ(*ts.leaf_for("x-a+b", 2), "s2_1");
  EXPECT_EQ(*ts.leaf_for("x-c+b", 2), "s2_3");
  EXPECT_EQ(*ts.leaf_for("x-c+d", 3), "s3_1");
  EXPECT_GLOSSA_ERROR(parse_trees("QS C-a { \"*-a+*\" }\n{*}[2]\n{\n 0 C-z -1 \"x\"\n}\n", "t"), "question 'C-z' is not defined");
  EXPECT_GLOSSA_ERROR(parse_trees("QS C-a { \"*-a+*\" }\n{*}[2]\n{\n 0 C-a 0 \"x\"\n}\n", "t"), "cannot lead back to the root");
  EXPECT_GLOSSA_ERROR(parse_trees("QS C-a { \"*-a+*\" }\n{*}[2]\n{\n 0 C-a -3 \"x\"\n}\n", "t"), "missing or not below it");
}

TEST(Cluster, SplitsOnTheQuestionThatSeparatesTheMeans) {
  // Four triphones of b: right context m or n raises the mean by 10.
  std::vector<ClusterItem> items = {
      {"a-b+m", 100, {10}, {1}}, {"c-b+n", 100, {10}, {1}}, {"a-b+x", 100, {0}, {1}}, {"c-b+y", 100, {0}, {1}}};
  std::vector<Question> qs = {{"L-a", {"a-*"}}, {"R-Nasal", {"*+m", "*+n"}}};
  ClusterOptions o;
  o.threshold = 1;
  ClusterResult r = cluster(items, qs, o, "b_s2_");
  ASSERT_EQ(r.tree.nodes.size(), 1u);
  EXPECT_EQ(r.tree.nodes[0].question, 1);
  ASSERT_EQ(r.members.size(), 2u);
  // Pooled leaves: each side is exactly its two identical states.
  for (const auto& s : r.leaf_states) {
    EXPECT_NEAR(s.gaussian().var[0], 1.0, 1e-12);
    EXPECT_TRUE(std::abs(s.gaussian().mean[0]) < 1e-12 || std::abs(s.gaussian().mean[0] - 10) < 1e-12);
  }
  // The gain of that split: L(root) has variance 1 + 25 = 26.
  EXPECT_NEAR(r.log_likelihood_leaves - r.log_likelihood_root, 0.5 * 400 * std::log(26.0), 1e-9);
  // A threshold above the gain, a minimum occupancy above a side, or MDL with a large factor: no split.
  o.threshold = 1e6;
  EXPECT_EQ(cluster(items, qs, o, "p").members.size(), 1u);
  o.threshold = 0;
  o.min_occupancy = 250;
  EXPECT_EQ(cluster(items, qs, o, "p").members.size(), 1u);
  o.min_occupancy = 0;
  o.mdl = true;
  o.mdl_factor = 1;  // 1/2 * 2 * ln 400 = 6.0, far below the gain
  EXPECT_EQ(cluster(items, qs, o, "p").members.size(), 2u);
}

TEST(Context, NamesAndCentres) {
  EXPECT_EQ(centre_phone("a-b+c"), "b");
  EXPECT_EQ(centre_phone("b+c"), "b");
  EXPECT_EQ(centre_phone("a-b"), "b");
  EXPECT_EQ(centre_phone("sil"), "sil");
}

}  // namespace
}  // namespace glossa::tree
