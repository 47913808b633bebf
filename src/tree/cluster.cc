#include "glossa/tree/cluster.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "glossa/util/error.h"

namespace glossa::tree {
namespace {

// Sufficient statistics of a set of states: occupancy, sum of G*mean, sum of G*(var + mean^2).
struct Stats {
  double occ = 0;
  std::vector<double> s1, s2;
  explicit Stats(std::size_t D = 0) : s1(D, 0), s2(D, 0) {}
  void add(const Stats& o) {
    occ += o.occ;
    for (std::size_t d = 0; d < s1.size(); ++d) {
      s1[d] += o.s1[d];
      s2[d] += o.s2[d];
    }
  }
};

double log_likelihood(const Stats& s, double floor) {
  if (s.occ <= 0) return 0;
  const double D = static_cast<double>(s.s1.size());
  double sum_log = 0;
  for (std::size_t d = 0; d < s.s1.size(); ++d) {
    const double m = s.s1[d] / s.occ;
    sum_log += std::log(std::max(s.s2[d] / s.occ - m * m, floor));
  }
  return -0.5 * s.occ * (D * (1.0 + std::log(2.0 * std::numbers::pi)) + sum_log);
}

hmm::State pooled(const Stats& s, double floor, const std::string& macro) {
  hmm::State st;
  st.macro = macro;
  for (std::size_t d = 0; d < s.s1.size(); ++d) {
    const double m = s.s1[d] / s.occ;
    st.mean.push_back(m);
    st.var.push_back(std::max(s.s2[d] / s.occ - m * m, floor));
  }
  return st;
}

}  // namespace

ClusterResult cluster(const std::vector<ClusterItem>& items, const std::vector<Question>& questions,
                      const ClusterOptions& o, const std::string& leaf_prefix,
                      const std::vector<std::string>& patterns, int state) {
  if (items.empty()) throw Error("clustering " + leaf_prefix + ": no states to cluster");
  const std::size_t D = items.front().mean.size();
  std::vector<Stats> item_stats;
  Stats root(D);
  for (const ClusterItem& it : items) {
    Stats s(D);
    s.occ = it.occ;
    for (std::size_t d = 0; d < D; ++d) {
      s.s1[d] = it.occ * it.mean[d];
      s.s2[d] = it.occ * (it.var[d] + it.mean[d] * it.mean[d]);
    }
    root.add(s);
    item_stats.push_back(std::move(s));
  }
  if (!(root.occ > 0)) throw Error("clustering " + leaf_prefix + ": the states have no occupancy (load statistics with LS)");
  // Which items each question says yes to, once.
  std::vector<std::vector<char>> answer(questions.size(), std::vector<char>(items.size()));
  for (std::size_t q = 0; q < questions.size(); ++q)
    for (std::size_t i = 0; i < items.size(); ++i) answer[q][i] = questions[q].matches(items[i].model);

  const double min_gain = o.mdl ? o.mdl_factor * 0.5 * static_cast<double>(2 * D) * std::log(root.occ) : o.threshold;

  ClusterResult r;
  r.tree.patterns = patterns;
  r.tree.state = state;
  r.log_likelihood_root = log_likelihood(root, o.var_floor);

  struct Work {
    std::vector<std::size_t> members;
    Stats stats;
    int parent;      // node index, -1 for the root
    bool yes_side;
  };
  std::vector<Work> stack{{{}, root, -1, false}};
  for (std::size_t i = 0; i < items.size(); ++i) stack[0].members.push_back(i);
  std::vector<std::pair<int, bool>> leaf_slots;  // where each leaf hangs: (node, yes side)
  while (!stack.empty()) {
    Work w = std::move(stack.back());
    stack.pop_back();
    const double here = log_likelihood(w.stats, o.var_floor);
    double best_gain = -1;
    int best_q = -1;
    Stats best_yes(D), best_no(D);
    for (std::size_t q = 0; q < questions.size(); ++q) {
      Stats yes(D);
      std::size_t n_yes = 0;
      for (std::size_t i : w.members)
        if (answer[q][i]) {
          yes.add(item_stats[i]);
          ++n_yes;
        }
      if (n_yes == 0 || n_yes == w.members.size()) continue;
      Stats no = w.stats;
      no.occ -= yes.occ;
      for (std::size_t d = 0; d < D; ++d) {
        no.s1[d] -= yes.s1[d];
        no.s2[d] -= yes.s2[d];
      }
      if (yes.occ < o.min_occupancy || no.occ < o.min_occupancy || yes.occ <= 0 || no.occ <= 0) continue;
      const double gain = log_likelihood(yes, o.var_floor) + log_likelihood(no, o.var_floor) - here;
      if (gain > best_gain) {
        best_gain = gain;
        best_q = static_cast<int>(q);
        best_yes = std::move(yes);
        best_no = std::move(no);
      }
    }
    if (best_q < 0 || best_gain < min_gain) {
      const std::size_t k = r.members.size();
      const std::string leaf = leaf_prefix + std::to_string(k + 1);
      r.members.push_back(w.members);
      r.leaf_states.push_back(pooled(w.stats, o.var_floor, leaf));
      r.log_likelihood_leaves += here;
      if (w.parent < 0) {
        r.tree.single_leaf = leaf;
      } else {
        TreeNode::Child& c = w.yes_side ? r.tree.nodes[static_cast<std::size_t>(w.parent)].yes
                                        : r.tree.nodes[static_cast<std::size_t>(w.parent)].no;
        c.node = -1;
        c.leaf = leaf;
      }
      continue;
    }
    const int id = static_cast<int>(r.tree.nodes.size());
    r.tree.nodes.push_back({best_q, {}, {}});
    if (w.parent >= 0) {
      TreeNode::Child& c = w.yes_side ? r.tree.nodes[static_cast<std::size_t>(w.parent)].yes
                                      : r.tree.nodes[static_cast<std::size_t>(w.parent)].no;
      c.node = id;
    }
    Work yes{{}, std::move(best_yes), id, true}, no{{}, std::move(best_no), id, false};
    for (std::size_t i : w.members) (answer[static_cast<std::size_t>(best_q)][i] ? yes : no).members.push_back(i);
    // The 'no' side is expanded first, so node ids follow HHEd's written order top-down.
    stack.push_back(std::move(yes));
    stack.push_back(std::move(no));
  }
  return r;
}

}  // namespace glossa::tree
