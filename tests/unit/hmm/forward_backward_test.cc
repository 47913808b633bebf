// SPDX-License-Identifier: GPL-3.0-or-later
// Forward-backward against brute force: every state path of a small composite model summed
// one by one must give the same likelihood, occupancies and transition counts.
#include "glossa/hmm/forward_backward.h"

#include <cmath>
#include <functional>

#include "../test_util.h"
#include "glossa/hmm/model_update.h"

namespace glossa::hmm {
namespace {

// Two 2-state models and a 1-state tee model ("sp": entry may go straight to exit).
ModelSet small_set() {
  ModelSet s;
  s.options.vecsize = 1;
  auto add = [&](const std::string& name, std::vector<std::pair<double, double>> st, std::vector<double> a) {
    Model m;
    m.name = name;
    for (auto [mu, var] : st) {
      s.states.push_back(State::of_gaussian({mu}, {var}));
      m.states.push_back(static_cast<int>(s.states.size() - 1));
    }
    Transitions t;
    t.n = static_cast<int>(st.size()) + 2;
    t.a = std::move(a);
    s.transitions.push_back(t);
    m.trans = static_cast<int>(s.transitions.size() - 1);
    s.models.push_back(m);
  };
  add("a", {{0.0, 1.0}, {2.0, 0.5}}, {0, 0.8, 0.2, 0, 0, 0.6, 0.3, 0.1, 0, 0, 0.7, 0.3, 0, 0, 0, 0});
  add("sp", {{1.0, 2.0}}, {0, 0.4, 0.6, 0, 0.5, 0.5, 0, 0, 0});
  add("b", {{-1.0, 1.5}, {3.0, 1.0}}, {0, 1, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0.4, 0.6, 0, 0, 0, 0});
  return s;
}

struct Brute {
  double total = 0;
  std::vector<double> occ;                 // per pool state
  std::vector<std::vector<double>> trans;  // per matrix, unnormalised by total
};

// Enumerates every path through the composite: at each frame one emitting state; between
// models through exits and entries, with tees skipped in zero time.
Brute brute_force(const ModelSet& set, const std::vector<int>& seq, const std::vector<float>& x) {
  Brute b;
  b.occ.assign(set.states.size(), 0);
  for (const auto& t : set.transitions) b.trans.emplace_back(t.a.size(), 0.0);
  struct Step {
    int q, i, j;
  };  // transition i->j (model-local, 0 = entry, n-1 = exit) in model q
  std::vector<Step> steps;
  std::vector<std::pair<int, int>> visits;  // (q, local state) per frame
  std::function<void(std::size_t, int, int, double)> walk = [&](std::size_t t, int q, int i, double p) {
    // At model q, local state i (0 = entry), having emitted frames < t.
    const Model& m = set.models[seq[q]];
    const Transitions& tr = set.transitions[m.trans];
    const int n = tr.n;
    for (int j = 1; j < n; ++j) {
      const double a = tr.at(i, j);
      if (a == 0) continue;
      steps.push_back({q, i, j});
      if (j == n - 1) {  // exit
        if (static_cast<std::size_t>(q) + 1 == seq.size()) {
          if (t == x.size()) {
            const double w = p * a;
            b.total += w;
            for (auto [vq, vs] : visits) b.occ[set.models[seq[vq]].states[vs - 1]] += w;
            for (const Step& s : steps) {
              const Model& mm = set.models[seq[s.q]];
              const int nn = set.transitions[mm.trans].n;
              b.trans[mm.trans][s.i * nn + s.j] += w;
            }
          }
        } else {
          walk(t, q + 1, 0, p * a);
        }
      } else if (t < x.size()) {
        const State& st = set.states[m.states[j - 1]];
        visits.push_back({q, j});
        walk(t + 1, q, j, p * a * std::exp(st.gaussian().log_density(&x[t])));
        visits.pop_back();
      }
      steps.pop_back();
    }
  };
  walk(0, 0, 0, 1.0);
  return b;
}

// The sequences of the small set the brute-force tests run, and the frames they align.
const std::vector<std::vector<int>> kSequences{{0, 1, 2}, {0, 2}, {1, 0, 1, 2, 1}};
io::ParamFile small_frames() {
  io::ParamFile f;
  f.dim = 1;
  f.data = {0.3f, 1.9f, 2.2f, 1.0f, -0.8f, 2.9f, 3.1f};
  return f;
}

// fb's statistics of every sequence at this beam against the sums over every path.
void expect_brute_force(const ModelSet& set, const ForwardBackward& fb, double beam) {
  const io::ParamFile f = small_frames();
  for (const std::vector<int>& seq : kSequences) {
    Brute b = brute_force(set, seq, f.data);
    ASSERT_GT(b.total, 0);
    Accumulators acc(set);
    auto ll = fb.accumulate(f, 0, f.frames(), seq, beam, acc);
    ASSERT_TRUE(ll);
    EXPECT_NEAR(*ll, std::log(b.total), 1e-10);
    for (std::size_t s = 0; s < set.states.size(); ++s) EXPECT_NEAR(acc.occ[s], b.occ[s] / b.total, 1e-10) << s;
    for (std::size_t m = 0; m < set.transitions.size(); ++m)
      for (std::size_t k = 0; k < b.trans[m].size(); ++k)
        EXPECT_NEAR(acc.trans[m][k], b.trans[m][k] / b.total, 1e-10) << "matrix " << m << " entry " << k;
  }
}

TEST(ForwardBackward, MatchesBruteForceWithTeeModels) {
  const ModelSet set = small_set();
  expect_brute_force(set, ForwardBackward(set), 0);
}

// HERest's beam, wide enough to keep every model it can reach: the exact sums, tees included;
// the forward beam likewise. A narrow backward beam still sums to its frames.
TEST(ForwardBackward, BackwardBeamWideIsExactAndNarrowStaysConsistent) {
  const ModelSet set = small_set();
  for (BeamKind kind : {BeamKind::backward, BeamKind::forward}) expect_brute_force(set, ForwardBackward(set, kind), 1e6);
  const io::ParamFile f = small_frames();
  for (const std::vector<int>& seq : kSequences) {
    const Brute b = brute_force(set, seq, f.data);
    ForwardBackward narrow(set, BeamKind::backward);
    Accumulators acc(set);
    if (auto ll = narrow.accumulate(f, 0, f.frames(), seq, 1e-9, acc)) {
      EXPECT_LE(*ll, std::log(b.total) + 1e-10);
      double occ = 0;
      for (double o : acc.occ) occ += o;
      EXPECT_NEAR(occ, static_cast<double>(f.frames()), 1e-9);
    }
  }
}

TEST(ForwardBackward, ImpossibleAlignmentIsReportedNotGuessed) {
  ModelSet set = small_set();
  io::ParamFile f;
  f.dim = 1;
  f.data = {0.0f, 1.0f};  // a needs at least 1 frame and b 2
  ForwardBackward fb(set);
  Accumulators acc(set);
  EXPECT_FALSE(fb.accumulate(f, 0, 2, {0, 2}, 0, acc));
  EXPECT_EQ(acc.frames, 0);
}

// A state the forward mass barely reaches (here through an exit of probability 1e-310, below
// the reciprocal of the largest double) but whose output probability dwarfs every other: the
// backward pass must still give each frame an occupancy of 1, not inf * 0.
TEST(ForwardBackward, PeakedStateReachedThroughASubnormalExit) {
  ModelSet s;
  s.options.vecsize = 1;
  auto add = [&](const std::string& name, double mu, double var, std::vector<double> a) {
    s.states.push_back(State::of_gaussian({mu}, {var}));
    s.transitions.push_back({3, std::move(a), ""});
    s.models.push_back({name, {static_cast<int>(s.states.size() - 1)}, static_cast<int>(s.transitions.size() - 1)});
  };
  const double tiny = 1e-310;
  add("rest", 0.0, 1.0, {0, 1, 0, 0, 1, tiny, 0, 0, 0});
  add("peak", 100.0, 1e-6, {0, 1, 0, 0, 0.5, 0.5, 0, 0, 0});
  io::ParamFile f;
  f.dim = 1;
  f.data = {0, 0, 0, 0, 0, 100, 100, 100, 100, 100};
  ForwardBackward fb(s);
  Accumulators acc(s);
  auto ll = fb.accumulate(f, 0, f.frames(), {0, 1}, 0, acc);
  ASSERT_TRUE(ll);
  const double expected = std::log(tiny) + 5 * std::log(0.5) + 5 * s.states[0].gaussian().log_density(&f.data[0]) +
                          5 * s.states[1].gaussian().log_density(&f.data[5]);
  EXPECT_NEAR(*ll, expected, 1e-9);
  EXPECT_NEAR(acc.occ[0], 5, 1e-9);
  EXPECT_NEAR(acc.occ[1], 5, 1e-9);
  EXPECT_NEAR(acc.trans[0][4], 4, 1e-9);  // rest's self-loop
  EXPECT_NEAR(acc.trans[0][5], 1, 1e-9);  // its exit
  EXPECT_NEAR(acc.trans[1][5], 1, 1e-9);
}

// The only complete path is 1000 nats below the frame's best at frame 8: "tight" fits the
// frames at 0 far better than "end" does, but the sequence must finish in end's two states.
// A forward pass that lets that path underflow finds no alignment at all.
TEST(ForwardBackward, PathFarBelowTheFrameBestIsFollowed) {
  ModelSet s;
  s.options.vecsize = 1;
  s.states = {State::of_gaussian({0.0}, {1e-6}), State::of_gaussian({0.1}, {5e-6}), State::of_gaussian({0.1}, {5e-6})};
  s.transitions = {{3, {0, 1, 0, 0, 0.5, 0.5, 0, 0, 0}, ""}, {4, {0, 1, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0}, ""}};
  s.models = {{"tight", {0}, 0}, {"end", {1, 2}, 1}};
  io::ParamFile f;
  f.dim = 1;
  f.data = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0.1f};
  ForwardBackward fb(s);
  Accumulators acc(s);
  auto ll = fb.accumulate(f, 0, f.frames(), {0, 1}, 0, acc);
  ASSERT_TRUE(ll);
  // Every path: tight for frames 0..k-1, end's first state at k, its second at k+1..9.
  const double h = std::log(0.5);
  double top = -1e300, terms[9];
  for (int k = 1; k <= 8; ++k) {
    double v = k * s.states[0].gaussian().log_density(&f.data[0]) + k * h +
               s.states[1].gaussian().log_density(&f.data[static_cast<std::size_t>(k)]) + h;
    for (int t = k + 1; t <= 9; ++t) v += s.states[2].gaussian().log_density(&f.data[static_cast<std::size_t>(t)]) + h;
    terms[k] = v;
    top = std::max(top, v);
  }
  double sum = 0;
  for (int k = 1; k <= 8; ++k) sum += std::exp(terms[k] - top);
  EXPECT_NEAR(*ll, top + std::log(sum), 1e-9);
  EXPECT_GT(s.states[0].gaussian().log_density(&f.data[0]) - s.states[1].gaussian().log_density(&f.data[0]), 900);  // that deep at frame 8
  EXPECT_NEAR(acc.occ[0], 8, 1e-9);
  EXPECT_NEAR(acc.occ[1], 1, 1e-9);
  EXPECT_NEAR(acc.occ[2], 1, 1e-9);
}

TEST(ModelUpdate, FloorsMinimumExamplesAndKeptStates) {
  ModelSet set = small_set();
  set.variance_floors["varFloor1"] = {0.3};
  Accumulators acc(set);
  acc.examples = {5, 1, 5};
  acc.occ[0] = 2.0;  // mean 1, variance 0.01 -> floored to 0.3
  acc.sum_of(0)[0] = 2.0;
  acc.sq_of(0)[0] = 2.02;
  acc.occ[1] = 0.0;  // no occupancy -> kept
  UpdateOptions o;
  UpdateReport r = update_models(set, acc, o);
  EXPECT_DOUBLE_EQ(set.states[0].gaussian().mean[0], 1.0);
  EXPECT_DOUBLE_EQ(set.states[0].gaussian().var[0], 0.3);
  EXPECT_EQ(r.floored, 1);
  EXPECT_DOUBLE_EQ(set.states[1].gaussian().mean[0], 2.0);
  bool sp_kept = false;
  for (const auto& k : r.kept) sp_kept |= k.find("model sp not updated: 1 examples") != std::string::npos;
  EXPECT_TRUE(sp_kept);
  EXPECT_DOUBLE_EQ(set.states[2].gaussian().mean[0], 1.0);  // sp's state, too few examples
}

}  // namespace
}  // namespace glossa::hmm
