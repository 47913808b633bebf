// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include "../test_util.h"
#include "glossa/hmm/dictionary.h"
#include "glossa/hmm/grammar_network.h"
#include "glossa/hmm/word_network.h"
#include "glossa/util/atomic_file.h"

namespace glossa::hmm {
namespace {

TEST(Slf, ReadsWhatHBuildAndHParseWriteBackToTheSameText) {
  const WordNetwork loop = word_loop({"a", "b", "c"}, "sil", "sil");
  const std::string text = format_slf(loop);
  const WordNetwork back = parse_slf(text, "net");
  EXPECT_EQ(back.nodes, loop.nodes);
  EXPECT_EQ(format_slf(back), text);
  const WordNetwork gram = network_from_grammar("$w = a | b;\n( sil < $w > sil )\n", "gram");
  EXPECT_EQ(format_slf(parse_slf(format_slf(gram, true), "net"), true), format_slf(gram, true));
  check_recognition_network(gram, "gram");
  check_recognition_network(loop, "loop");
}

TEST(Slf, HeaderFieldsBaseAndIgnoredScores) {
  const WordNetwork net =
      parse_slf("# a comment\nVERSION=1.0\nUTTERANCE=x\nbase=10\nN=2 L=1\nI=0 t=0.00 W=a\nI=1 W=!NULL v=1\nJ=0 S=0 E=1 a=-3.5 l=-1\n", "n");
  ASSERT_EQ(net.nodes.size(), 2u);
  EXPECT_EQ(net.nodes[0], "a");
  EXPECT_EQ(net.nodes[1], WordNetwork::kNull);
  ASSERT_EQ(net.arcs.size(), 1u);
  EXPECT_FLOAT_EQ(net.arcs[0].lm, static_cast<float>(-std::log(10.0)));
  const WordNetwork p = parse_slf("base=0\nN=2 L=1\nI=0\nI=1\nJ=0 S=0 E=1 l=0.5\n", "n");
  EXPECT_FLOAT_EQ(p.arcs[0].lm, static_cast<float>(std::log(0.5)));
}

TEST(Slf, MalformedNetworksNameTheLine) {
  EXPECT_GLOSSA_ERROR(parse_slf("N=1 L=0\nI=1 W=a\n", "n"), "n: line 2");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0\nI=0\nJ=0 S=0 E=1\n", "n"), "given twice");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0\nI=1\nJ=0 S=0 E=2\n", "n"), "node 2 of 2");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=2\nI=0\nI=1\nJ=0 S=0 E=1\n", "n"), "arc 1 of L=2");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0\nI=1\nJ=0 S=0 E=1 W=a\n", "n"), "words on arcs");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0 L=sub\nI=1\nJ=0 S=0 E=1\n", "n"), "sub-lattices");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0 Q=1\nI=1\nJ=0 S=0 E=1\n", "n"), "not an SLF field");
  EXPECT_GLOSSA_ERROR(parse_slf("I=0\n", "n"), "before N=");
  EXPECT_GLOSSA_ERROR(parse_slf("VERSION=1.0\n", "n"), "no N=");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0\nI=1\nJ=0 S=0 E=1 l=nan\n", "n"), "finite");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2 L=1\nI=0\nI=1\nJ=0 S=0 E=1 l=-2.4e104\n", "n"), "n: line 4");
  EXPECT_GLOSSA_ERROR(parse_slf("N=2\nL=3\nI=0\nI=1\nJ=2 S=0 E=1\n", "n"), "arc 0 of L=3 is not given");
}

TEST(Slf, WhatARecogniserCannotUse) {
  WordNetwork empty;
  EXPECT_GLOSSA_ERROR(check_recognition_network(empty, "n"), "empty network");
  // start -> null -> null -> start of the loop again ... -> a -> end
  WordNetwork loop{{"!NULL", "!NULL", "!NULL", "a", "!NULL"}, {{0, 1, 0}, {1, 2, 0}, {2, 1, 0}, {2, 3, 0}, {3, 4, 0}}};
  EXPECT_GLOSSA_ERROR(check_recognition_network(loop, "n"), "loop of null nodes");
  WordNetwork two_ends{{"!NULL", "a", "b"}, {{0, 1, 0}, {0, 2, 0}}};
  EXPECT_GLOSSA_ERROR(check_recognition_network(two_ends, "n"), "one end");
  WordNetwork stray{{"!NULL", "a", "!NULL", "b"}, {{0, 1, 0}, {1, 2, 0}, {3, 3, 0}, {3, 2, 0}}};
  EXPECT_GLOSSA_ERROR(check_recognition_network(stray, "n"), "on no path");
}

}  // namespace
}  // namespace glossa::hmm

namespace glossa::hmm {
namespace {

TEST(Slf, HtkFilesOfTheRecognitionFixture) {
  GLOSSA_REQUIRE_SHARED_DATA();
  const std::string r = test::shared_data() + "/htk-written/recognition/";
  // HBuild's and HParse's networks read and are written back byte for byte, but for the sign of
  // a log probability that rounds to zero (HBuild's "-0.00", the -0.004 it stood for now lost)
  for (const char* name : {"bgnet", "wdnet"}) {
    std::string text = read_file(r + name);
    const WordNetwork net = parse_slf(text, name);
    check_recognition_network(net, name);
    for (std::size_t at; (at = text.find("l=-0.00    ")) != std::string::npos;) text.replace(at, 11, "l=0.00     ");
    EXPECT_EQ(format_slf(net, std::string(name) == "wdnet"), text) << name;
  }
  EXPECT_EQ(read_slf(r + "bgnet").arcs.size(), 1212u);
  // HVite's dictionary: every word of the networks is in it, !ENTER and !EXIT without phones or output
  const Dictionary d = read_dictionary(r + "dict");
  EXPECT_EQ(d.words.size(), 63u);
  for (const std::string& w : read_slf(r + "wdnet").nodes) {
    if (w != WordNetwork::kNull) {
      EXPECT_TRUE(d.find(w)) << w;
    }
  }
  EXPECT_TRUE(d.find("!ENTER")->front().phones.empty());
  EXPECT_FALSE(d.find("!EXIT")->front().output);
  EXPECT_EQ(format_dictionary(d), read_file(r + "dict"));
}

}  // namespace
}  // namespace glossa::hmm
