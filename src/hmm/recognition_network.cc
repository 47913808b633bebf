// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/recognition_network.h"

#include <map>
#include <utility>

#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

using Node = RecognitionNetwork::Node;

class Builder {
 public:
  Builder(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict, const PhoneContexts* contexts,
          const std::string& where)
      : set_(set), list_(list), net_(net), dict_(dict), contexts_(contexts), where_(where) {
    has_in_.assign(net.nodes.size(), false);
    has_out_.assign(net.nodes.size(), false);
    for (const auto& a : net.arcs) has_out_[static_cast<std::size_t>(a.start)] = has_in_[static_cast<std::size_t>(a.end)] = true;
  }

  RecognitionNetwork within_words(bool with_contexts);
  RecognitionNetwork across_words();

 private:
  int add(Node n) {
    out_.nodes.push_back(std::move(n));
    return static_cast<int>(out_.nodes.size()) - 1;
  }
  void link(int from, int to, float lm) { out_.nodes[static_cast<std::size_t>(from)].links.push_back({to, lm}); }
  int add_model(int m, const std::string& phone) {
    const Model& model = set_.models[static_cast<std::size_t>(m)];
    if (model.states.size() > 60) throw Error(where_, "", "the model of '" + phone + "' has more than 60 emitting states");
    Node h;
    h.model = m;
    const Transitions& tr = set_.transitions[static_cast<std::size_t>(model.trans)];
    h.tee = tr.at(0, tr.n - 1) > 0;
    return add(h);
  }
  // a chain of models (phones [from, to) of a word, each with its model index); returns its
  // first and last node, or -1 for none
  std::pair<int, int> chain(const std::vector<int>& models, const std::vector<std::string>& phones, std::size_t from, std::size_t to) {
    int first = -1, last = -1;
    for (std::size_t k = from; k < to; ++k) {
      const int n = add_model(models[k], phones[k]);
      if (last >= 0) link(last, n, 0.0f);
      if (first < 0) first = n;
      last = n;
    }
    return {first, last};
  }
  const std::vector<Pronunciation>& prons_of(std::size_t i) const {
    const std::string& w = net_.nodes[i];
    const std::vector<Pronunciation>* prons = dict_.find(w);
    if (!prons) throw Error(where_, "", "node " + std::to_string(i) + ": the word '" + w + "' is not in the dictionary");
    return *prons;
  }
  Node word_end(std::size_t i, const Pronunciation* pron) const {
    Node n;
    n.word = net_.nodes[i];
    n.pron = pron;
    if (pron) n.pron_number = static_cast<int>(pron - prons_of(i).data()) + 1;
    n.ends = !has_out_[i];
    return n;
  }
  [[noreturn]] void missing(const std::string& word, const std::string& phone, const std::string& name) const {
    throw Error(where_, "", "the word '" + word + "' has the phone '" + phone + "' (as " + name + "), which the HMM list does not have");
  }

  const ModelSet& set_;
  const ModelList& list_;
  const WordNetwork& net_;
  const Dictionary& dict_;
  const PhoneContexts* contexts_;
  const std::string& where_;
  std::vector<bool> has_in_, has_out_;
  RecognitionNetwork out_;
};

RecognitionNetwork Builder::within_words(bool with_contexts) {
  const std::size_t W = net_.nodes.size();
  // each network node: its entries (where tokens come in) and its word ends (where they leave)
  std::vector<std::vector<int>> entries(W), ends(W);
  for (std::size_t i = 0; i < W; ++i) {
    if (net_.nodes[i] == WordNetwork::kNull) {
      const int k = add(word_end(i, nullptr));
      entries[i].push_back(k);
      ends[i].push_back(k);
      continue;
    }
    for (const Pronunciation& p : prons_of(i)) {
      std::vector<int> models;
      for (std::size_t k = 0; k < p.phones.size(); ++k) {
        int m = -1;
        if (with_contexts) {  // the word's own phones around it; none past its ends
          int l = 0, r = 0;
          for (std::size_t j = k; j-- > 0;)
            if ((l = contexts_->context_of(p.phones[j], false)) >= 0) break;
          for (std::size_t j = k + 1; j < p.phones.size(); ++j)
            if ((r = contexts_->context_of(p.phones[j], false)) >= 0) break;
          m = contexts_->model(list_, l, p.phones[k], r);
          if (m < 0) missing(net_.nodes[i], p.phones[k], contexts_->describe(l, p.phones[k], r));
        } else {
          m = list_.find(p.phones[k]);
          if (m < 0) missing(net_.nodes[i], p.phones[k], "itself");
        }
        models.push_back(m);
      }
      const auto [first, last] = chain(models, p.phones, 0, models.size());
      const int e = add(word_end(i, &p));
      if (last >= 0) link(last, e, 0.0f);
      entries[i].push_back(first >= 0 ? first : e);
      ends[i].push_back(e);
    }
  }
  for (const auto& a : net_.arcs)
    for (int from : ends[static_cast<std::size_t>(a.start)])
      for (int to : entries[static_cast<std::size_t>(a.end)]) link(from, to, a.lm);
  for (std::size_t i = 0; i < W; ++i)
    if (!has_in_[i]) out_.starts = entries[i];
  return std::move(out_);
}

RecognitionNetwork Builder::across_words() {
  const PhoneContexts& cx = *contexts_;
  const std::size_t C = cx.count() + 1;  // contexts 0 (none) .. count()
  // A pronunciation of a network node (HNet's PronHolder); a null node is one without phones.
  struct Instance {
    std::size_t node;
    const Pronunciation* pron = nullptr;
    std::vector<int> ctx;           // each phone's context (-1: context-free)
    int first = 0, last = 0;        // the contexts the word shows its neighbours
    std::vector<char> left, right;  // the contexts around it: left[c], right[c]
    // built: a null's copies by (left, right); a word's entries by left context, ends by right
    std::map<std::pair<int, int>, int> copies;
    std::vector<std::vector<int>> entries;
    std::vector<int> ends;
    bool transparent() const { return ctx.empty(); }
  };
  std::vector<Instance> inst;
  std::vector<std::vector<std::size_t>> of_node(net_.nodes.size());
  for (std::size_t i = 0; i < net_.nodes.size(); ++i) {
    auto add_instance = [&](const Pronunciation* p) {
      Instance x;
      x.node = i;
      x.pron = p;
      x.left.assign(C, 0);
      x.right.assign(C, 0);
      if (p && !p->phones.empty()) {
        int a = -1, b = -1;
        for (std::size_t k = 0; k < p->phones.size(); ++k) {
          x.ctx.push_back(cx.context_of(p->phones[k], true));
          if (x.ctx.back() >= 0) {
            if (a < 0) a = static_cast<int>(k);
            b = static_cast<int>(k);
          }
        }
        if (a < 0)
          throw Error(where_, "", "the word '" + net_.nodes[i] + "' has only context-free phones: every word must define a context");
        x.first = x.ctx[static_cast<std::size_t>(a)];
        x.last = x.ctx[static_cast<std::size_t>(b)];
      }
      of_node[i].push_back(inst.size());
      inst.push_back(std::move(x));
    };
    if (net_.nodes[i] == WordNetwork::kNull) {
      add_instance(nullptr);
    } else {
      for (const Pronunciation& p : prons_of(i)) add_instance(&p);
    }
  }
  // the contexts around each instance: none at the network's ends, the neighbours' through null
  // nodes (grown until nothing changes: a chain of nulls passes them on)
  for (Instance& x : inst) {
    if (!has_in_[x.node]) x.left[0] = 1;
    if (!has_out_[x.node]) x.right[0] = 1;
  }
  for (bool changed = true; changed;) {
    changed = false;
    auto set = [&](std::vector<char>& s, int c) {
      if (!s[static_cast<std::size_t>(c)]) s[static_cast<std::size_t>(c)] = 1, changed = true;
    };
    for (const auto& a : net_.arcs)
      for (std::size_t u : of_node[static_cast<std::size_t>(a.start)])
        for (std::size_t v : of_node[static_cast<std::size_t>(a.end)]) {
          Instance& i = inst[u];
          Instance& j = inst[v];
          if (!i.transparent()) {
            set(j.left, i.last);
          } else {
            for (std::size_t c = 0; c < C; ++c)
              if (i.left[c]) set(j.left, static_cast<int>(c));
          }
          if (!j.transparent()) {
            set(i.right, j.first);
          } else {
            for (std::size_t c = 0; c < C; ++c)
              if (j.right[c]) set(i.right, static_cast<int>(c));
          }
        }
  }
  // the nodes
  for (Instance& x : inst) {
    if (x.transparent()) {
      for (std::size_t l = 0; l < C; ++l)
        for (std::size_t r = 0; r < C; ++r)
          if (x.left[l] && x.right[r]) x.copies[{static_cast<int>(l), static_cast<int>(r)}] = add(word_end(x.node, x.pron));
      continue;
    }
    const std::vector<std::string>& ph = x.pron->phones;
    const std::size_t n = ph.size();
    const std::string& word = net_.nodes[x.node];
    std::size_t a = n, b = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (x.ctx[k] >= 0) a = std::min(a, k), b = k;
    // a phone's context inside the word, or the one outside it
    auto left_of = [&](std::size_t k, int outside) {
      for (std::size_t j = k; j-- > 0;)
        if (x.ctx[j] >= 0) return x.ctx[j];
      return outside;
    };
    auto right_of = [&](std::size_t k, int outside) {
      for (std::size_t j = k + 1; j < n; ++j)
        if (x.ctx[j] >= 0) return x.ctx[j];
      return outside;
    };
    auto model = [&](std::size_t k, int l, int r) {
      const int m = cx.model(list_, l, ph[k], r);
      if (m < 0) missing(word, ph[k], cx.describe(l, ph[k], r));
      return m;
    };
    // context-free phones before the first context and after the last take no context
    std::vector<int> fixed(n, -1);
    for (std::size_t k = 0; k < n; ++k)
      if (k < a || k > b || (k > a && k < b)) fixed[k] = model(k, left_of(k, 0), right_of(k, 0));
    x.entries.assign(C, {});
    x.ends.assign(C, -1);
    std::vector<int> tail_first(C, -1);  // by right context: what follows phone b
    for (std::size_t r = 0; r < C; ++r) {
      if (!x.right[r]) continue;
      x.ends[r] = add(word_end(x.node, x.pron));
      auto [f, l] = chain(fixed, ph, b + 1, n);
      if (l >= 0) link(l, x.ends[r], 0.0f);
      tail_first[r] = f >= 0 ? f : x.ends[r];
    }
    auto head = [&] { return chain(fixed, ph, 0, a); };  // the context-free phones before phone a: a copy per left context
    // Models the same physical HMM share a node (as HNet's do): the first models of a longer word
    // across left contexts, the last ones across right contexts, a one-phone word's across right
    // contexts for each left context.
    if (a < b) {
      const auto [mid_first, mid_last] = chain(fixed, ph, a + 1, b);
      std::map<int, int> last_models;  // model -> node
      for (std::size_t r = 0; r < C; ++r) {
        if (!x.right[r]) continue;
        const int m = model(b, left_of(b, 0), static_cast<int>(r));
        auto [it, fresh] = last_models.emplace(m, -1);
        if (fresh) it->second = add_model(m, ph[b]);
        link(it->second, tail_first[r], 0.0f);
      }
      std::map<int, int> first_models;
      for (std::size_t l = 0; l < C; ++l) {
        if (!x.left[l]) continue;
        const int m = model(a, static_cast<int>(l), right_of(a, 0));
        auto [it, fresh] = first_models.emplace(m, -1);
        if (fresh) {
          it->second = add_model(m, ph[a]);
          if (mid_first >= 0) {
            link(it->second, mid_first, 0.0f);
          } else {
            for (const auto& [lm, node] : last_models) link(it->second, node, 0.0f);
          }
        }
        const auto [hf, hl] = head();
        if (hl >= 0) link(hl, it->second, 0.0f);
        x.entries[l] = {hf >= 0 ? hf : it->second};
      }
      if (mid_last >= 0)
        for (const auto& [lm, node] : last_models) link(mid_last, node, 0.0f);
    } else {  // one phone with context: a model for each pair around it
      for (std::size_t l = 0; l < C; ++l) {
        if (!x.left[l]) continue;
        const auto [hf, hl] = head();
        std::map<int, int> models;
        for (std::size_t r = 0; r < C; ++r) {
          if (!x.right[r]) continue;
          const int m = model(a, static_cast<int>(l), static_cast<int>(r));
          auto [it, fresh] = models.emplace(m, -1);
          if (fresh) {
            it->second = add_model(m, ph[a]);
            if (hl >= 0) {
              link(hl, it->second, 0.0f);
            } else {
              x.entries[l].push_back(it->second);
            }
          }
          link(it->second, tail_first[r], 0.0f);
        }
        if (hf >= 0) x.entries[l] = {hf};
      }
    }
  }
  // the arcs, between the copies whose contexts are each other's
  for (const auto& a : net_.arcs)
    for (std::size_t u : of_node[static_cast<std::size_t>(a.start)])
      for (std::size_t v : of_node[static_cast<std::size_t>(a.end)]) {
        const Instance& i = inst[u];
        const Instance& j = inst[v];
        if (!i.transparent() && !j.transparent()) {
          for (int to : j.entries[static_cast<std::size_t>(i.last)]) link(i.ends[static_cast<std::size_t>(j.first)], to, a.lm);
        } else if (!i.transparent()) {
          for (std::size_t r = 0; r < C; ++r)
            if (j.right[r]) link(i.ends[r], j.copies.at({i.last, static_cast<int>(r)}), a.lm);
        } else if (!j.transparent()) {
          for (std::size_t l = 0; l < C; ++l)
            if (i.left[l])
              for (int to : j.entries[l]) link(i.copies.at({static_cast<int>(l), j.first}), to, a.lm);
        } else {
          for (const auto& [lr, from] : i.copies)
            if (auto it = j.copies.find(lr); it != j.copies.end()) link(from, it->second, a.lm);
        }
      }
  for (const Instance& x : inst) {
    if (has_in_[x.node]) continue;
    if (x.transparent()) {
      for (const auto& [lr, k] : x.copies)
        if (lr.first == 0) out_.starts.push_back(k);
    } else {
      out_.starts.insert(out_.starts.end(), x.entries[0].begin(), x.entries[0].end());
    }
  }
  return std::move(out_);
}

}  // namespace

RecognitionNetwork expand_network(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict,
                                  ContextExpansion expansion, const PhoneContexts* contexts, const std::string& where) {
  if (expansion != ContextExpansion::none && !contexts) throw Error("expand_network: contexts are needed to expand in context");
  Builder b(set, list, net, dict, contexts, where);
  return expansion == ContextExpansion::across_words ? b.across_words() : b.within_words(expansion == ContextExpansion::within_words);
}

}  // namespace glossa::hmm
