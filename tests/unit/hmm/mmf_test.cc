// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/mmf.h"

#include <cmath>
#include <numbers>

#include "../test_util.h"

namespace glossa::hmm {
namespace {

// What HTK 3.4.1's HHEd writes after tying (upper-case tags, %e numbers, macros first) and
// what HTS 2.3 adds (<MSDINFO>, <STREAM>, <SWEIGHTS>), mixed with a prototype's lower case.
const char* kHandWritten = R"(~o
<STREAMINFO> 1 2
<MSDINFO> 1 0
<VECSIZE> 2<NULLD><USER><DIAGC>
~v "varFloor1"
<VARIANCE> 2
 1.000000e-02 2.000000e-02
~s "shared_s2"
<MEAN> 2
 1.000000e+00 -1.000000e+00
<VARIANCE> 2
 5.000000e-01 2.500000e-01
<GCONST> 1.000000e+00
~t "T_lr"
<TRANSP> 4
 0.000000e+00 1.000000e+00 0.000000e+00 0.000000e+00
 0.000000e+00 6.000000e-01 4.000000e-01 0.000000e+00
 0.000000e+00 0.000000e+00 7.000000e-01 3.000000e-01
 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00
~h "a-b+c"
<BEGINHMM>
<NUMSTATES> 4
<STATE> 2
~s "shared_s2"
<STATE> 3
<SWEIGHTS> 1
 1.000000e+00
<STREAM> 1
<MEAN> 2
 3.000000e+00 4.000000e+00
<VARIANCE> 2
 1.000000e+00 1.000000e+00
<GCONST> 3.675754e+00
~t "T_lr"
<ENDHMM>
~h "x-b+y"
<BeginHMM>
  <NumStates> 4
  <State> 2 ~s "shared_s2"
  <State> 3 <NumMixes> 1 <Mixture> 1 1.0
    <Mean> 2
      0.0 0.0
    ~v "varFloor1"
  ~t "T_lr"
<EndHMM>
)";

TEST(Mmf, HandWrittenHtkAndHtsSyntaxWithTiedStatesLoads) {
  ModelSet set;
  parse_mmf(kHandWritten, "hand.mmf", set);
  EXPECT_EQ(set.vecsize(), 2);
  ASSERT_EQ(set.models.size(), 2u);
  const Model* a = set.find("a-b+c");
  const Model* x = set.find("x-b+y");
  ASSERT_TRUE(a && x);
  EXPECT_EQ(a->states[0], x->states[0]);  // tied through ~s
  EXPECT_EQ(a->trans, x->trans);          // tied through ~t
  EXPECT_EQ(set.states[a->states[0]].macro, "shared_s2");
  EXPECT_EQ(set.states[x->states[1]].gaussian().var, (std::vector<double>{0.01, 0.02}));
  EXPECT_DOUBLE_EQ(set.transitions[a->trans].at(1, 2), 0.4);
  ASSERT_NE(set.variance_floor(), nullptr);
  // GCONST is D ln 2pi + sum ln var, whatever the file said.
  const State& s3 = set.states[a->states[1]];
  EXPECT_NEAR(s3.gaussian().gconst(), 2 * std::log(2 * std::numbers::pi), 1e-12);
}

TEST(Mmf, RoundTripIsExact) {
  ModelSet set;
  parse_mmf(kHandWritten, "hand.mmf", set);
  set.states[0].gaussian().mean[0] = 1.0 / 3.0;  // a value %e would not keep
  set.transitions[0].at(1, 1) = 0.1 + 0.2;
  set.transitions[0].at(1, 2) = 1 - (0.1 + 0.2);
  std::string text = format_mmf(set);
  ModelSet back;
  parse_mmf(text, "back.mmf", back);
  EXPECT_EQ(format_mmf(back), text);
  ASSERT_EQ(back.states.size(), set.states.size());
  for (std::size_t i = 0; i < set.states.size(); ++i) {
    EXPECT_EQ(back.states[i].gaussian().mean, set.states[i].gaussian().mean);
    EXPECT_EQ(back.states[i].gaussian().var, set.states[i].gaussian().var);
    EXPECT_EQ(back.states[i].macro, set.states[i].macro);
  }
  EXPECT_EQ(back.transitions[0].a, set.transitions[0].a);
  EXPECT_NE(text.find("<GCONST>"), std::string::npos);
  EXPECT_NE(text.find("<VECSIZE> 2<NULLD><USER><DIAGC>"), std::string::npos);
}

TEST(Mmf, PrototypeWithoutModelMacroAndOldExponents) {
  // A shell-made HTS prototype: options in any order, <BeginHMM> without ~h (named after the
  // file), numbers with three-digit exponents as old Windows HTK builds print them.
  ModelSet set;
  parse_mmf(
      "~o\n<VecSize> 2 <USER>\n<MSDINFO> 1 0\n<StreamInfo> 1 2\n<BeginHMM>\n<NumStates> 3\n"
      "<State> 2\n<Mean> 2\n -1.000000e+001 2.5e-001\n<Variance> 2\n 1.0e+000 1.0e+000\n"
      "<TransP> 3\n 0 1 0\n 0 0.9 0.1\n 0 0 0\n<EndHMM>\n",
      "dir/proto", set);
  ASSERT_EQ(set.models.size(), 1u);
  EXPECT_EQ(set.models[0].name, "proto");
  EXPECT_DOUBLE_EQ(set.states[0].gaussian().mean[0], -10.0);
  EXPECT_DOUBLE_EQ(set.states[0].gaussian().mean[1], 0.25);
}

TEST(Mmf, PrototypeFileAndSeveralFiles) {
  test::TempDir dir;
  ModelSet proto = make_prototype("proto", 5, 18, "USER");
  write_mmf(dir.file("proto"), proto);
  ModelSet floors;
  floors.options = proto.options;
  floors.variance_floors["varFloor1"] = std::vector<double>(18, 0.01);
  write_mmf(dir.file("vFloors"), floors);
  ModelSet both = read_mmfs({dir.file("proto"), dir.file("vFloors")});
  EXPECT_EQ(both.models.size(), 1u);
  EXPECT_EQ(both.models[0].num_states(), 7);
  EXPECT_NE(both.variance_floor(), nullptr);
}

TEST(Mmf, ErrorsNameTheLine) {
  ModelSet s1;
  EXPECT_GLOSSA_ERROR(parse_mmf("~o <VECSIZE> 2 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<MEAN> 3\n", "m", s1),
                      "m: line 6: vector of size 3 where 2 fit");
  ModelSet s2;
  EXPECT_GLOSSA_ERROR(parse_mmf("~o <VECSIZE> 1 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n~s \"nope\"\n", "m", s2),
                      "~s \"nope\" is used before it is defined");
  ModelSet s3;
  EXPECT_GLOSSA_ERROR(parse_mmf("~o <STREAMINFO> 2 1 1 <VECSIZE> 2\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<STREAM> 1\n<MEAN> 1 "
                                "0\n<VARIANCE> 1 1\n<TRANSP> 3\n",
                                "m", s3),
                      "m: line 9: the state has no stream 2");
  ModelSet s4;
  EXPECT_GLOSSA_ERROR(
      parse_mmf("~o <VECSIZE> 1 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<NUMMIXES> 2\n<MIXTURE> 3 0.5\n", "m", s4),
      "m: line 7: mixture component 3 of 2");
  ModelSet s5;
  EXPECT_GLOSSA_ERROR(
      parse_mmf("~o <VECSIZE> 1 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<MEAN> 1 0\n<INVCOVAR> 1 1\n", "m", s5),
      "m: line 7: only diagonal covariances (<VARIANCE>) are supported, found <INVCOVAR>");
  ModelSet s6;
  EXPECT_GLOSSA_ERROR(
      parse_mmf("~o <VECSIZE> 1 <USER>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<MEAN> 1 0\n<VARIANCE> 1 1\n<TRANSP> 4\n"
                "0 1 0 0 0 .5 .5 0 0 0 .5 .5 0 0 0 0\n<ENDHMM>\n",
                "m", s6),
      "has 3 states but its transition matrix 4");
}

// A state of two streams: four Gaussians in one, HTS's voiced and unvoiced log F0 in the other.
constexpr const char* kHtkMixtures =
    "~o\n<STREAMINFO> 2 2 1\n<VECSIZE> 3<NULLD><USER><DIAGC>\n~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n"
    "<NUMMIXES> 2 1\n<SWEIGHTS> 2\n 1.0 0.5\n<STREAM> 1\n<MIXTURE> 1 0.25\n<MEAN> 2\n 0 1\n<VARIANCE> 2\n 1 1\n"
    "<MIXTURE> 2 0.75\n<MEAN> 2\n 1 2\n<VARIANCE> 2\n 0.5 0.5\n<STREAM> 2\n<MEAN> 1\n 3\n<VARIANCE> 1\n 2\n"
    "<TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n<ENDHMM>\n";
constexpr const char* kHtsMsd =
    "~o\n<STREAMINFO> 2 1 1\n<MSDINFO> 2 0 1\n<VECSIZE> 2<NULLD><USER><DIAGC>\n~p \"lf0\"\n<STREAM> 2\n<NUMMIXES> 2\n"
    "<MIXTURE> 1 0.6\n<MEAN> 1\n 4.5\n<VARIANCE> 1\n 0.01\n<MIXTURE> 2 0.4\n<MEAN> 0\n<VARIANCE> 0\n<GCONST> 0\n"
    "~h \"a\"\n<BEGINHMM>\n<NUMSTATES> 3\n<STATE> 2\n<STREAM> 1\n<MEAN> 1\n 0\n<VARIANCE> 1\n 1\n<STREAM> 2\n~p \"lf0\"\n"
    "<TRANSP> 3\n 0 1 0\n 0 0.5 0.5\n 0 0 0\n<ENDHMM>\n";

double log_normal(double x, double m, double v) { return -0.5 * (std::log(2 * std::numbers::pi * v) + (x - m) * (x - m) / v); }

TEST(Mmf, MixturesAndWeightedStreamsAsHtkWritesThem) {
  ModelSet set;
  parse_mmf(kHtkMixtures, "m", set);
  ASSERT_EQ(set.options.num_streams(), 2);
  const State& s = set.states[0];
  EXPECT_FALSE(s.is_single_gaussian());
  ASSERT_EQ(s.streams[0].components.size(), 2u);
  EXPECT_EQ(s.streams[0].components[1].weight, 0.75);
  EXPECT_EQ(s.stream_weights, (std::vector<double>{1.0, 0.5}));
  EXPECT_GLOSSA_ERROR(s.gaussian(), "where one Gaussian was expected");
  EXPECT_GLOSSA_ERROR(set.require_single_gaussian("TB"), "model \"a\" state 2 has 2 streams: TB takes one Gaussian per state");
  // b(x) = log(0.25 N1 + 0.75 N2) + 0.5 log N3, in double
  const float x[] = {0.5f, 1.5f, 2.0f};
  const double m1 = log_normal(0.5, 0, 1) + log_normal(1.5, 1, 1), m2 = log_normal(0.5, 1, 0.5) + log_normal(1.5, 2, 0.5);
  const double want = std::log(0.25 * std::exp(m1) + 0.75 * std::exp(m2)) + 0.5 * log_normal(2.0, 3, 2);
  EXPECT_NEAR(log_output(s, set.options, x), want, 1e-12);
  // written with HTK's <NUMMIXES> before the streams, read back the same
  const std::string text = format_mmf(set);
  EXPECT_NE(text.find("<NUMMIXES> 2 1\n<SWEIGHTS> 2\n"), std::string::npos) << text;
  ModelSet back;
  parse_mmf(text, "back", back);
  EXPECT_EQ(back.states[0].streams, s.streams);
  EXPECT_EQ(format_mmf(back), text);
}

TEST(Mmf, MsdStreamsTiedByStreamAsHtsWritesThem) {
  ModelSet set;
  parse_mmf(kHtsMsd, "m", set);
  EXPECT_TRUE(set.options.is_msd(1));
  const State& s = set.states[0];
  EXPECT_EQ(s.streams[1].macro, "lf0");
  EXPECT_EQ(s.streams[1].components[1].pdf.size(), 0);
  // voiced: the 1-dimensional space; unvoiced (-1e10, HTS's ignore value): the 0-dimensional one
  const float voiced[] = {0.25f, 4.0f}, unvoiced[] = {0.25f, kMsdIgnoreValue};
  EXPECT_NEAR(log_output(s, set.options, voiced), log_normal(0.25, 0, 1) + std::log(0.6) + log_normal(4.0, 4.5, 0.01), 1e-12);
  EXPECT_NEAR(log_output(s, set.options, unvoiced), log_normal(0.25, 0, 1) + std::log(0.4), 1e-12);
  const std::string text = format_mmf(set);
  EXPECT_NE(text.find("<MSDINFO> 2 0 1\n"), std::string::npos);
  EXPECT_NE(text.find("~p \"lf0\"\n<STREAM> 2\n<NUMMIXES> 2\n"), std::string::npos) << text;  // HTS's order
  EXPECT_NE(text.find("<STREAM> 2\n~p \"lf0\"\n"), std::string::npos);
  ModelSet back;
  parse_mmf(text, "back", back);
  EXPECT_EQ(format_mmf(back), text);
  // copies of one macro that no longer agree are an error, not a file that says otherwise
  set.states[0].streams[1].components[0].weight = 0.5;
  set.models.push_back(set.models[0]);
  set.models.back().name = "b";
  set.states.push_back(State(set.states[0]));
  set.models.back().states = {1};
  set.states[0].streams[1].components[0].weight = 0.6;
  EXPECT_GLOSSA_ERROR(set.check(), "the copies of ~p \"lf0\" differ");
}

TEST(HmmList, LogicalAndPhysicalNames) {
  test::TempDir dir;
  std::FILE* f = std::fopen(dir.file("list").c_str(), "w");
  std::fputs("a\nb-a+c a\n\n", f);
  std::fclose(f);
  auto l = read_hmm_list(dir.file("list"));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1].logical, "b-a+c");
  EXPECT_EQ(l[1].physical, "a");
}

}  // namespace
}  // namespace glossa::hmm
