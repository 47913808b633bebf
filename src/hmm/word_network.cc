// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/word_network.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "glossa/util/error.h"

namespace glossa::hmm {

WordNetwork network_from_bigram(const BackoffBigram& lm, const std::vector<std::string>& word_list, const BigramNetworkOptions& o) {
  const int enter = lm.index_of(o.enter), exit = lm.index_of(o.exit);
  if (enter < 0) throw Error("bigram: it has no start word " + o.enter);
  if (exit < 0) throw Error("bigram: it has no end word " + o.exit);
  const std::set<std::string> known(word_list.begin(), word_list.end());
  WordNetwork net;
  net.nodes.push_back(WordNetwork::kNull);
  std::vector<int> node(lm.words.size(), -1);
  auto dropped = [&](std::size_t w) { return o.drop_unknown && lm.words[w] == o.unknown; };
  for (std::size_t w = 0; w < lm.words.size(); ++w) {
    if (dropped(w)) continue;
    if (!known.count(lm.words[w])) throw Error("bigram: the word '" + lm.words[w] + "' is not in the word list");
    node[w] = static_cast<int>(net.nodes.size());
    net.nodes.push_back(lm.words[w]);
    if (static_cast<int>(w) != enter) net.arcs.push_back({0, node[w], lm.log_unigram[w]});
  }
  for (std::size_t w = 0; w < lm.words.size(); ++w) {
    if (dropped(w) || static_cast<int>(w) == exit) continue;
    net.arcs.push_back({node[w], 0, lm.backoff[w].value_or(0.0f)});
    for (const auto& n : lm.next[w])
      if (n.word != enter && !dropped(static_cast<std::size_t>(n.word)))
        net.arcs.push_back({node[w], node[static_cast<std::size_t>(n.word)], n.log_prob});
  }
  return net;
}

WordNetwork word_loop(const std::vector<std::string>& word_list, const std::string& bracket_start, const std::string& bracket_end) {
  WordNetwork net;
  const int W = static_cast<int>(word_list.size()), N = W + 4;
  net.nodes.assign(static_cast<std::size_t>(N), WordNetwork::kNull);
  std::copy(word_list.begin(), word_list.end(), net.nodes.begin() + 2);
  if (!bracket_start.empty()) net.nodes.front() = bracket_start, net.nodes.back() = bracket_end;
  net.arcs = {{0, 1, 0.0f}, {N - 2, N - 1, 0.0f}, {N - 2, 1, 0.0f}};
  const float enter = static_cast<float>(std::log(1.0 / static_cast<float>(W)));
  for (int i = 0; i < W; ++i) net.arcs.push_back({1, 2 + i, enter});
  for (int i = 0; i < W; ++i) net.arcs.push_back({2 + i, N - 2, 0.0f});
  return net;
}

std::string format_slf(const WordNetwork& net, bool without_lm) {
  char buf[256];
  std::string out = "VERSION=1.0\n";
  std::snprintf(buf, sizeof buf, "N=%-4zu L=%-5zu\n", net.nodes.size(), net.arcs.size());
  out += buf;
  for (std::size_t i = 0; i < net.nodes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "I=%-4zu W=%-19s \n", i, net.nodes[i].c_str());
    out += buf;
  }
  std::vector<std::size_t> order(net.arcs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto &x = net.arcs[a], &y = net.arcs[b];
    return x.end != y.end ? x.end < y.end : x.start < y.start;
  });
  for (std::size_t j = 0; j < order.size(); ++j) {
    const auto& a = net.arcs[order[j]];
    const float l = a.lm * 1.0f + 0.0f;  // HBuild writes lm * scale + penalty: a -0 shows as 0.00
    if (without_lm)
      std::snprintf(buf, sizeof buf, "J=%-5zu S=%-4d E=%-4d \n", j, a.start, a.end);
    else
      std::snprintf(buf, sizeof buf, "J=%-5zu S=%-4d E=%-4d l=%-8.2f \n", j, a.start, a.end, static_cast<double>(l));
    out += buf;
  }
  return out;
}

}  // namespace glossa::hmm
