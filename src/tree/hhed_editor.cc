// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/hhed_editor.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include "glossa/hmm/mixture_splitting.h"
#include "glossa/tree/context.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/glob.h"
#include "glossa/util/text.h"

namespace glossa::tree {
namespace {

std::vector<std::string> read_names(const std::string& path) {
  std::vector<std::string> out;
  for (const auto& e : hmm::read_hmm_list(path)) out.push_back(e.logical);
  return out;
}

}  // namespace

HhedEditor::HhedEditor(hmm::ModelSet& set, std::vector<hmm::HmmListEntry> list, EditorOptions options, std::ostream& log)
    : set_(set), list_(std::move(list)), options_(options), log_(log) {
  std::vector<hmm::Model> keep;
  std::set<std::string> seen;
  for (const auto& e : list_) {
    const hmm::Model* m = set_.find(e.physical);
    if (!m) throw Error("model '" + e.physical + "' of the HMM list is not in the loaded models");
    if (seen.insert(e.physical).second) keep.push_back(*m);
  }
  set_.models = std::move(keep);
  set_.compact();
  names_.load_list(list_);
}

void HhedEditor::run(const std::vector<Command>& commands, const std::string& script) {
  for (const Command& c : commands) {
    try {
      apply(c);
    } catch (const Error& e) {
      throw Error(script, at_line(c.line), c.name + ": " + e.what());
    }
  }
}

std::vector<int> HhedEditor::matching(const ItemList& items) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < set_.models.size(); ++i)
    for (const auto& p : items.patterns)
      if (glob_match(p, set_.models[i].name)) {
        out.push_back(static_cast<int>(i));
        break;
      }
  return out;
}

void HhedEditor::apply(const Command& c) {
  auto number = [&](const std::string& s) {
    auto v = parse_double(s);
    if (!v) throw Error("expected a number, found '" + s + "'");
    return *v;
  };
  if (c.name == "CL")
    clone(c.args[0]);
  else if (c.name == "TI")
    tie(c.args[0], c.items);
  else if (c.name == "LS")
    stats_ = hmm::read_stats_file(c.args[0]);
  else if (c.name == "RO") {
    min_occupancy_ = number(c.args[0]);
    if (c.args.size() > 1) stats_ = hmm::read_stats_file(c.args[1]);
  } else if (c.name == "QS") {
    if (trees_.find_question(c.args[0]) >= 0) throw Error("question '" + c.args[0] + "' is defined twice");
    if (c.items.target != ItemList::Target::model) throw Error("a question's patterns name models, not states");
    trees_.questions.push_back({c.args[0], c.items.patterns});
  } else if (c.name == "TB")
    tree_cluster(number(c.args[0]), c.args[1], c.items);
  else if (c.name == "AU")
    add_unseen(c.args[0]);
  else if (c.name == "CO")
    compact_list(c.args[0]);
  else if (c.name == "ST")
    write_trees(c.args[0], trees_);
  else if (c.name == "LT")
    trees_ = read_trees(c.args[0]);
  else if (c.name == "SH")
    show();
  else if (c.name == "MU")
    mix_up(c.args[0], c.items);
  else if (c.name == "TR")
    options_.trace = static_cast<int>(number(c.args[0]));
}

void HhedEditor::clone(const std::string& list_path) {
  std::vector<hmm::Model> models;
  std::set<std::string> done;
  for (const std::string& name : read_names(list_path)) {
    if (!done.insert(name).second) continue;
    if (const hmm::Model* m = set_.find(name)) {
      models.push_back(*m);
      continue;
    }
    const std::string centre = centre_phone(name);
    const hmm::Model* src = set_.find(centre);
    if (!src) throw Error(list_path + ": no model '" + centre + "' to clone '" + name + "' from");
    hmm::Model m;
    m.name = name;
    for (int s : src->states) {
      hmm::State st = set_.states[s];
      st.macro.clear();
      set_.states.push_back(std::move(st));
      m.states.push_back(static_cast<int>(set_.states.size() - 1));
    }
    // A tied (named) matrix stays shared by the clones, as in HHEd; an untied one is copied.
    if (!set_.transitions[src->trans].macro.empty()) {
      m.trans = src->trans;
    } else {
      set_.transitions.push_back(set_.transitions[src->trans]);
      m.trans = static_cast<int>(set_.transitions.size() - 1);
    }
    models.push_back(std::move(m));
  }
  set_.models = std::move(models);
  set_.compact();
  list_.clear();
  for (const auto& m : set_.models) list_.push_back({m.name, m.name});
  HtkNameTable cloned;
  cloned.load_list(list_);
  names_.replace_with(cloned);
  log_ << "hhed-cluster: CL: " << set_.models.size() << " models\n";
}

// MU n {items.mix} or MU +n: HHEd's mixture splitting of each listed state's streams
void HhedEditor::mix_up(const std::string& target, const ItemList& items) {
  const bool increment = !target.empty() && target[0] == '+';
  const auto n = parse_int(increment ? std::string_view(target).substr(1) : std::string_view(target));
  if (!n || *n < 1 || *n > 100000) throw Error("expected a number of mixture components (n or +n), found '" + target + "'");
  if (items.target != ItemList::Target::state || !items.mixtures) throw Error("MU takes the mixtures of states: {(...).state[N].mix}");
  set_.require_positive_variances("MU");
  std::vector<hmm::StreamRef> streams;
  std::set<std::pair<int, int>> seen;
  for (int mi : matching(items)) {
    const hmm::Model& m = set_.models[static_cast<std::size_t>(mi)];
    for (int s : items.states) {
      if (s - 2 >= static_cast<int>(m.states.size())) continue;
      const int pool = m.states[static_cast<std::size_t>(s - 2)];
      const int S = static_cast<int>(set_.states[static_cast<std::size_t>(pool)].streams.size());
      std::vector<int> which = items.streams;
      if (which.empty())
        for (int k = 1; k <= S; ++k) which.push_back(k);
      for (int k : which) {
        if (k > S) throw Error("model \"" + m.name + "\" has no stream " + std::to_string(k));
        if (seen.insert({pool, k - 1}).second) streams.push_back({pool, k - 1});
      }
    }
  }
  if (streams.empty()) throw Error("no mixtures to increase: the item list matches no state");
  const hmm::MixUpResult r = hmm::mix_up(set_, streams, static_cast<int>(*n), increment);
  log_ << "hhed-cluster: MU: " << streams.size() << " streams, " << r.before << " mixture components to " << r.after;
  if (r.restored > 0) log_ << " (" << r.restored << " defunct restored)";
  log_ << "\n";
}

void HhedEditor::tie(const std::string& macro, const ItemList& items) {
  const std::vector<int> ms = matching(items);
  if (ms.empty()) throw Error("the item list matches no model");
  if (items.target == ItemList::Target::transitions) {
    if (set_.transitions_macro(macro) >= 0) throw Error("macro ~t \"" + macro + "\" already exists");
    const int t = set_.models[ms.front()].trans;
    const int n = set_.transitions[t].n;
    for (int mi : ms) {
      if (set_.models[mi].num_states() != n)
        throw Error("cannot tie transition matrices of different sizes (" + set_.models[mi].name + ")");
      set_.models[mi].trans = t;
    }
    set_.transitions[t].macro = macro;
  } else if (items.target == ItemList::Target::state) {
    if (items.states.size() != 1) throw Error("TI ties one state position at a time");
    if (set_.state_macro(macro) >= 0) throw Error("macro ~s \"" + macro + "\" already exists");
    const int s = items.states.front();
    int first = -1;
    for (int mi : ms) {
      hmm::Model& m = set_.models[mi];
      if (s < 2 || s > m.num_states() - 1) throw Error("model " + m.name + " has no state " + std::to_string(s));
      int& slot = m.states[s - 2];
      if (first < 0) first = slot;
      slot = first;
    }
    set_.states[first].macro = macro;
  } else {
    throw Error("TI ties .transP or .state[N] items");
  }
  set_.compact();
}

void HhedEditor::tree_cluster(double threshold, const std::string& prefix, const ItemList& items) {
  set_.require_single_gaussian("TB");
  if (stats_.empty()) throw Error("no statistics loaded: TB needs LS (or RO with a file) first");
  if (items.target != ItemList::Target::state || items.states.size() != 1)
    throw Error("TB clusters one state position per tree: {(...).state[N]}");
  const int s = items.states.front();
  const std::vector<int> ms = matching(items);
  if (ms.empty()) throw Error("the item list matches no model");
  std::vector<ClusterItem> ci;
  std::vector<std::vector<int>> owners;  // models per item (a state may already be tied)
  std::map<int, std::size_t> by_pool;
  for (int mi : ms) {
    const hmm::Model& m = set_.models[mi];
    if (s < 2 || s > m.num_states() - 1) throw Error("model " + m.name + " has no state " + std::to_string(s));
    const int pool = m.states[s - 2];
    auto [it, fresh] = by_pool.emplace(pool, ci.size());
    if (fresh) {
      const hmm::Gaussian& st = set_.states[pool].gaussian();
      double occ = 0;
      if (auto f = stats_.find(m.name); f != stats_.end() && f->second.occupancy.size() > static_cast<std::size_t>(s - 2))
        occ = f->second.occupancy[s - 2];
      ci.push_back({m.name, occ, st.mean, st.var});
      owners.emplace_back();
    }
    owners[it->second].push_back(mi);
  }
  if (set_.state_macro(prefix + "1") >= 0)  // leaf names must be new
    throw Error("macros ~s \"" + prefix + "1\"... already exist: give TB another prefix");
  ClusterOptions co;
  co.threshold = threshold;
  co.mdl = options_.mdl;
  co.mdl_factor = options_.mdl_factor;
  co.min_occupancy = min_occupancy_;
  co.merge = options_.tree_merge;
  if (const auto* vf = set_.variance_floor()) co.var_floor = *vf;
  ClusterResult r = cluster(ci, trees_.questions, co, prefix);
  // HTK names a tree by the base phone its models share; a tree over several (HTS's -p) by its patterns.
  r.tree.state = s;
  r.tree.base = centre_phone(set_.models[ms.front()].name);
  for (int mi : ms)
    if (centre_phone(set_.models[mi].name) != r.tree.base) {
      r.tree.base.clear();
      r.tree.patterns = items.patterns;
      break;
    }
  for (std::size_t leaf = 0; leaf < r.members.size(); ++leaf) {
    set_.states.push_back(r.leaf_states[leaf]);
    const int pool = static_cast<int>(set_.states.size() - 1);
    for (std::size_t item : r.members[leaf])
      for (int mi : owners[item]) set_.models[mi].states[s - 2] = pool;
  }
  set_.compact();
  clustered_[s].first += ci.size();
  clustered_[s].second += r.members.size();
  trees_.trees.push_back(std::move(r.tree));
  char buf[200];
  std::snprintf(buf, sizeof buf, "hhed-cluster: TB %s: %zu states -> %zu leaves (%zu merged), log likelihood %.1f -> %.1f\n",
                prefix.c_str(), ci.size(), r.members.size(), r.merged, r.log_likelihood_root, r.log_likelihood_leaves);
  log_ << buf;
}

void HhedEditor::add_unseen(const std::string& list_path) {
  std::size_t added = 0;
  std::vector<hmm::HmmListEntry> list;
  std::set<std::string> present;
  std::map<std::string, std::size_t> like_of;  // centre phone -> the first model with it (its transitions)
  for (std::size_t i = 0; i < set_.models.size(); ++i) {
    present.insert(set_.models[i].name);
    like_of.emplace(centre_phone(set_.models[i].name), i);
  }
  std::map<std::string, int> pool_of;
  for (std::size_t i = 0; i < set_.states.size(); ++i)
    if (!set_.states[i].macro.empty()) pool_of.emplace(set_.states[i].macro, static_cast<int>(i));
  for (const std::string& name : read_names(list_path)) {
    list.push_back({name, name});
    if (!present.insert(name).second) continue;
    const std::string centre = centre_phone(name);
    const auto like = like_of.find(centre);
    if (like == like_of.end()) throw Error(list_path + ": no model with centre phone '" + centre + "' to build '" + name + "' like");
    const hmm::Model& proto = set_.models[like->second];
    hmm::Model m;
    m.name = name;
    m.trans = proto.trans;
    for (int s = 2; s < proto.num_states(); ++s) {
      const std::string* leaf = trees_.leaf_for(name, s);
      if (!leaf) throw Error(list_path + ": no tree covers state " + std::to_string(s) + " of '" + name + "'");
      const auto pool = pool_of.find(*leaf);
      if (pool == pool_of.end()) throw Error("tree leaf ~s \"" + *leaf + "\" is not in the models (load the clustered MMF with the trees)");
      m.states.push_back(pool->second);
    }
    set_.models.push_back(std::move(m));
    ++added;
  }
  list_ = std::move(list);
  HtkNameTable fresh;
  fresh.load_list(list_);
  names_.replace_with(fresh);
  log_ << "hhed-cluster: AU: " << added << " models synthesised from the trees, " << set_.models.size() << " in all\n";
}

void HhedEditor::compact_list(const std::string& list_path) {
  std::map<std::string, std::string> physical_of;
  for (const auto& e : list_) physical_of[e.logical] = e.physical;
  std::map<std::string, const hmm::Model*> by_name;
  for (const hmm::Model& m : set_.models) by_name.emplace(m.name, &m);
  auto identity = [&](const std::string& name) {  // HHEd's EquivHMM: the same states and transitions
    std::vector<int> id;
    if (auto it = by_name.find(name); it != by_name.end()) {
      id.push_back(it->second->trans);
      id.insert(id.end(), it->second->states.begin(), it->second->states.end());
    }
    return id;
  };
  std::vector<hmm::HmmListEntry> list = names_.compact(physical_of, identity);
  std::set<std::string> physical;
  std::string out;
  for (const auto& e : list) {
    physical.insert(e.physical);
    out += e.logical == e.physical ? e.logical + "\n" : e.logical + " " + e.physical + "\n";
  }
  std::vector<hmm::Model> keep;
  for (const hmm::Model& m : set_.models)
    if (physical.count(m.name)) keep.push_back(m);
  set_.models = std::move(keep);
  set_.compact();
  list_ = std::move(list);
  write_file(list_path, out);
  log_ << "hhed-cluster: CO: " << list_.size() << " logical models, " << set_.models.size() << " physical\n";
}

std::string HhedEditor::leaves_per_state() const {
  std::string out;
  for (const auto& [state, n] : clustered_)
    out += (out.empty() ? "" : ", ") + std::string("state ") + std::to_string(state) + ": " + std::to_string(n.second) + " leaves from " +
           std::to_string(n.first) + " states";
  return out;
}

void HhedEditor::show() const {
  std::size_t named = 0;
  for (const auto& s : set_.states) named += !s.macro.empty();
  log_ << "hhed-cluster: SH: " << set_.models.size() << " models, " << set_.states.size() << " states (" << named << " tied macros), "
       << set_.transitions.size() << " transition matrices, " << trees_.questions.size() << " questions, " << trees_.trees.size()
       << " trees\n";
  if (!clustered_.empty()) log_ << "hhed-cluster: SH: " << leaves_per_state() << "\n";
}

}  // namespace glossa::tree
