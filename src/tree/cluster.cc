// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/cluster.h"

#include <algorithm>
#include <cmath>

#include "glossa/util/error.h"

namespace glossa::tree {
namespace {

// HHEd's constants: its 2 pi, its log of zero and the smallest argument it takes a log of.
constexpr double kTwoPi = 6.28318530717959;
constexpr double kLogZero = -1.0e10;
constexpr double kLogSmall = -0.5e10;
constexpr double kMinLogArg = 2.45e-308;

// Sufficient statistics of a set of states: occupancy, sum of G*mean, sum of G*(var + mean^2).
struct Acc {
  double occ = 0;
  std::vector<double> sum, sqr;
  explicit Acc(std::size_t D = 0) : sum(D, 0), sqr(D, 0) {}
  void add(const Acc& o) {
    occ += o.occ;
    for (std::size_t d = 0; d < sum.size(); ++d) {
      sum[d] += o.sum[d];
      sqr[d] += o.sqr[d];
    }
  }
};

// HHEd's AccSumProb: a collapsed variance makes the cluster impossible rather than floored.
double log_likelihood(const Acc& a, const std::vector<double>* floor) {
  if (!(a.occ > 0)) return 0;
  double prob = 0;
  for (std::size_t d = 0; d < a.sum.size(); ++d) {
    double v = (a.sqr[d] - a.sum[d] * a.sum[d] / a.occ) / a.occ;
    if (v <= kMinLogArg) return kLogZero;
    if (floor && v < (*floor)[d]) v = (*floor)[d];
    prob += -0.5 * a.occ * (1.0 + std::log(kTwoPi * v));
  }
  return prob;
}

struct Node {
  std::vector<std::size_t> members;
  double occ = 0, t_prob = 0, s_prob = 0;  // HHEd's names: this node's L, L after its best split
  int quest = -1;
  int yes = -1, no = -1;
  int snum = -1;           // split order = node number in the trees file
  std::vector<int> qlist;  // HTS: the questions this node's children may ask, in HTS's order
  double gain() const { return s_prob - t_prob; }
};

class Grower {
 public:
  Grower(const std::vector<ClusterItem>& items, const std::vector<Question>& questions, const ClusterOptions& o)
      : o_(o), D_(items.front().mean.size()) {
    for (const ClusterItem& it : items) {
      Acc a(D_);
      a.occ = it.occ;
      for (std::size_t d = 0; d < D_; ++d) {
        a.sum[d] = it.mean[d] * it.occ;
        a.sqr[d] = (it.var[d] + it.mean[d] * it.mean[d]) * it.occ;
      }
      acc_.push_back(std::move(a));
    }
    answer_.assign(questions.size(), std::vector<char>(items.size()));
    for (std::size_t q = 0; q < questions.size(); ++q)
      for (std::size_t i = 0; i < items.size(); ++i) answer_[q][i] = questions[q].matches(items[i].model);
    // HTS keeps its questions in a list it prepends to: the last defined comes first.
    for (std::size_t q = 0; q < questions.size(); ++q) {
      in_order_.push_back(static_cast<int>(q));
      hts_order_.push_back(static_cast<int>(questions.size() - 1 - q));
    }
    if (o.mdl && !o.var_floor.empty()) floor_ = &o_.var_floor;
  }

  Acc pooled(const std::vector<std::size_t>& members) const {
    Acc a(D_);
    for (std::size_t i : members) a.add(acc_[i]);
    return a;
  }
  double log_likelihood_of(const std::vector<std::size_t>& members) const { return log_likelihood(pooled(members), floor_); }

  // HHEd's ValidProbNode: the node's likelihood and its best question.
  void evaluate(Node& n, const Node* parent) {
    const Acc all = pooled(n.members);
    n.t_prob = log_likelihood(all, floor_);
    n.occ = all.occ;
    n.quest = -1;
    double best = n.t_prob;
    std::vector<int> added;  // HTS: prepended to the node's list, so reversed at the end
    const std::vector<int>& asked = !o_.mdl ? in_order_ : parent ? parent->qlist : hts_order_;
    for (int q : asked) {
      const std::vector<char>& ans = answer_[q];
      std::size_t n_yes = 0;
      for (std::size_t i : n.members) n_yes += ans[i] ? 1 : 0;
      if (n_yes == 0 || n_yes == n.members.size()) continue;  // no split: HHEd's gain is 0 here too
      Acc yes(D_), no(D_);
      for (std::size_t i : n.members) (ans[i] ? yes : no).add(acc_[i]);
      double s = log_likelihood(no, floor_) + log_likelihood(yes, floor_);
      if (n.occ <= 0 || (o_.min_occupancy >= 0 && (no.occ < o_.min_occupancy || yes.occ < o_.min_occupancy))) s = n.t_prob;
      if (s > best) {
        if (n.quest >= 0) added.push_back(n.quest);
        best = s;
        n.quest = q;
      } else if (s > kLogSmall) {
        added.push_back(q);
      }
    }
    n.s_prob = best;
    if (o_.mdl) n.qlist.assign(added.rbegin(), added.rend());
  }

  int split(std::vector<Node>& nodes, int id, int snum) {
    nodes[id].snum = snum;
    Node yes, no;
    const Node& p = nodes[id];
    const std::vector<char>& ans = answer_[p.quest];
    for (std::size_t i : p.members) (ans[i] ? yes : no).members.push_back(i);
    nodes.push_back(std::move(yes));
    nodes.push_back(std::move(no));
    const int y = static_cast<int>(nodes.size() - 2);
    nodes[id].yes = y;
    nodes[id].no = y + 1;
    nodes[id].members.clear();
    evaluate(nodes[y], &nodes[id]);
    evaluate(nodes[y + 1], &nodes[id]);
    nodes[id].qlist.clear();
    return y;
  }

  const std::vector<double>* floor() const { return floor_; }

 private:
  const ClusterOptions& o_;
  std::size_t D_;
  std::vector<Acc> acc_;
  std::vector<std::vector<char>> answer_;
  std::vector<int> hts_order_, in_order_;
  const std::vector<double>* floor_ = nullptr;  // HTS floors the variances it scores; HTK does not
};

hmm::State leaf_state(const Acc& a, const std::vector<double>& var_floor) {
  hmm::State state = hmm::State::of_gaussian({}, {});
  hmm::Gaussian& st = state.gaussian();
  for (std::size_t d = 0; d < a.sum.size(); ++d) {
    const double m = a.sum[d] / a.occ;
    double v = a.sqr[d] / a.occ - m * m;
    if (d < var_floor.size() && v < var_floor[d]) v = var_floor[d];
    st.mean.push_back(m);
    st.var.push_back(std::max(v, 1e-30));  // a pooled variance cannot be zero; HHEd would write it so
  }
  return state;
}

}  // namespace

ClusterResult cluster(const std::vector<ClusterItem>& items, const std::vector<Question>& questions, const ClusterOptions& o,
                      const std::string& leaf_prefix) {
  if (items.empty()) throw Error("clustering " + leaf_prefix + ": no states to cluster");
  Grower g(items, questions, o);
  std::vector<Node> nodes(1);
  for (std::size_t i = 0; i < items.size(); ++i) nodes[0].members.push_back(i);
  g.evaluate(nodes[0], nullptr);
  if (!(nodes[0].occ > 0)) throw Error("clustering " + leaf_prefix + ": the states have no occupancy (load statistics with LS)");
  const double threshold =
      o.mdl ? std::max(0.0, o.mdl_factor * 0.5 * static_cast<double>(2 * items.front().mean.size()) * std::log(nodes[0].occ)) : o.threshold;
  ClusterResult r;
  r.log_likelihood_root = nodes[0].t_prob;

  // Grow. `chain` is HHEd's leaf chain: the order its leaves are merged and named in.
  std::vector<int> chain{0};
  int snum = 0;
  if (!o.mdl) {
    for (;;) {  // HTK: the largest gain anywhere; the split node's place goes to yes, then no
      std::size_t best = chain.size();
      double imp = 0;
      for (std::size_t k = 0; k < chain.size(); ++k) {
        const double s = nodes[chain[k]].gain();
        if (s > imp && s > threshold) {
          best = k;
          imp = s;
        }
      }
      if (best == chain.size()) break;
      const int y = g.split(nodes, chain[best], snum++);
      chain[best] = y;
      chain.insert(chain.begin() + static_cast<long>(best) + 1, y + 1);
    }
  } else {
    auto insert = [&](int id) {  // HTS's AddLeafList: sorted by gain, before the first one below threshold
      const double imp = nodes[id].gain();
      std::size_t k = 0;
      while (k < chain.size() && imp < nodes[chain[k]].gain()) {
        if (nodes[chain[k]].gain() < threshold) break;
        ++k;
      }
      chain.insert(chain.begin() + static_cast<long>(k), id);
    };
    while (!chain.empty() && nodes[chain.front()].gain() > threshold) {
      const int head = chain.front();
      const int y = g.split(nodes, head, snum++);
      chain.erase(chain.begin());
      insert(y);
      insert(y + 1);
    }
  }

  // HTK's MergeLeaves: each leaf in turn absorbs the later leaf that costs least, if below threshold.
  std::vector<int> rep(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) rep[n] = static_cast<int>(n);
  if (!o.mdl && o.merge) {
    for (std::size_t k = 0; k < chain.size(); ++k) {
      Node& a = nodes[chain[k]];
      double min_cost = threshold;
      std::size_t min = chain.size();
      for (std::size_t j = k + 1; j < chain.size(); ++j) {
        const Node& b = nodes[chain[j]];
        std::vector<std::size_t> both = a.members;
        both.insert(both.end(), b.members.begin(), b.members.end());
        const double cost = a.t_prob + b.t_prob - g.log_likelihood_of(both);
        if (cost < min_cost) {
          min_cost = cost;
          min = j;
        }
      }
      if (min == chain.size()) continue;
      Node& b = nodes[chain[min]];
      a.members.insert(a.members.end(), b.members.begin(), b.members.end());
      a.t_prob += b.t_prob - min_cost;
      a.occ += b.occ;
      rep[chain[min]] = chain[k];
      chain.erase(chain.begin() + static_cast<long>(min));
      ++r.merged;
    }
  }

  // Name the leaves along the chain, from the number of leaves down to 1.
  const std::size_t n_leaves = chain.size();
  std::vector<std::string> leaf_name(nodes.size());
  r.members.resize(n_leaves);
  r.leaf_states.resize(n_leaves);
  for (std::size_t k = 0; k < n_leaves; ++k) {
    const std::size_t number = n_leaves - k;
    const Node& leaf = nodes[chain[k]];
    leaf_name[chain[k]] = leaf_prefix + std::to_string(number);
    r.members[number - 1] = leaf.members;
    const Acc a = g.pooled(leaf.members);
    r.leaf_states[number - 1] = leaf_state(a, o.var_floor);
    r.leaf_states[number - 1].macro = leaf_prefix + std::to_string(number);
    r.log_likelihood_leaves += log_likelihood(a, g.floor());
  }
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (rep[n] != static_cast<int>(n)) leaf_name[n] = leaf_name[rep[n]];

  // The written tree: node k is the k-th split.
  if (snum == 0) {
    r.tree.single_leaf = leaf_name[0];
    return r;
  }
  r.tree.nodes.resize(static_cast<std::size_t>(snum));
  for (const Node& n : nodes) {
    if (n.snum < 0) continue;
    TreeNode& t = r.tree.nodes[n.snum];
    t.question = n.quest;
    auto child = [&](int c) {
      TreeNode::Child ch;
      const Node& cn = nodes[c];
      if (cn.snum >= 0)
        ch.node = cn.snum;
      else
        ch.leaf = leaf_name[c];
      return ch;
    };
    t.yes = child(n.yes);
    t.no = child(n.no);
  }
  return r;
}

}  // namespace glossa::tree
