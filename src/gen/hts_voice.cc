// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/gen/hts_voice.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <iterator>
#include <set>
#include <unordered_map>

#include "glossa/tree/context.h"
#include "glossa/util/error.h"

namespace glossa::gen {
namespace {

// A tree as the voice writes it, with the pdf of each of its leaves in leaf-number order.
struct VoiceTree {
  tree::DecisionTree tree;
  std::vector<const hmm::State*> pdfs;
};

void append_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

void append_floats(std::string& out, const std::vector<double>& v) {
  for (double x : v) append_u32(out, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
}

std::string leaf_name(const std::string& prefix, int state, std::size_t k) {
  return prefix + "_s" + std::to_string(state) + "_" + std::to_string(k);
}

bool context_dependent(const std::string& name) { return name.find_first_of("-+") != std::string::npos; }

// The trees hts_engine needs for one set of models with `states` emitting states each, in the
// order it must try them. hts_engine 1.10's matcher recurses past the end of a label shorter
// than a pattern's fixed characters unless the pattern is *text* (a substring search), so
// every pattern written here is one: first the decision trees, centre phone c as *-c+* (no
// bare name contains "-c+"); then the trees of bare names (context-free models, monophones) as
// *name*, longest first, which only bare labels reach and where no shorter name can take a
// longer one's label.
std::vector<VoiceTree> voice_trees(const VoiceModels& m, int states, const std::string& prefix) {
  const hmm::ModelSet& set = *m.set;
  std::unordered_map<std::string, const hmm::State*> macros;
  for (const hmm::State& s : set.states)
    if (!s.macro.empty()) macros.emplace(s.macro, &s);
  std::unordered_map<std::string, const hmm::Model*> models;
  for (const hmm::Model& x : set.models) {
    if (static_cast<int>(x.states.size()) != states)
      throw Error(m.source, "",
                  "model '" + x.name + "' has " + std::to_string(x.states.size()) + " emitting states, not " + std::to_string(states) +
                      " as the voice's every model must");
    models.emplace(x.name, &x);
  }
  // Every name a label may carry: the list's, or the models' own.
  std::vector<std::pair<std::string, std::string>> names;  // logical, physical
  if (m.list) {
    for (const hmm::HmmListEntry& e : *m.list) names.emplace_back(e.logical, e.physical);
  } else {
    for (const hmm::Model& x : set.models) names.emplace_back(x.name, x.name);
  }
  std::set<std::string> bare;
  for (const auto& [logical, physical] : names)
    if (!context_dependent(logical)) bare.insert(logical);

  std::vector<VoiceTree> decision, bare_trees;
  std::vector<std::set<std::string>> bases(static_cast<std::size_t>(states) + 2);  // per state: HTK-named trees
  std::vector<std::vector<const tree::DecisionTree*>> pattern_trees(bases.size());
  if (m.trees) {
    for (const tree::DecisionTree& t : m.trees->trees) {
      if (t.state < 2 || t.state > states + 1)
        throw Error(m.source, "", "a tree for state " + std::to_string(t.state) + " of models with " + std::to_string(states) + " states");
      VoiceTree v{t, {}};
      auto pdf_of = [&](const std::string& leaf) {
        auto it = macros.find(leaf);
        if (it == macros.end()) throw Error(m.source, "", "tree leaf '" + leaf + "' is not a state (~s) of the models");
        v.pdfs.push_back(it->second);
        return leaf_name(prefix, t.state, v.pdfs.size());
      };
      if (v.tree.nodes.empty()) {
        v.tree.single_leaf = pdf_of(v.tree.single_leaf);
      } else {
        for (tree::TreeNode& n : v.tree.nodes)
          for (tree::TreeNode::Child* c : {&n.no, &n.yes})
            if (c->node < 0) c->leaf = pdf_of(c->leaf);
      }
      if (t.base.empty()) {
        pattern_trees[static_cast<std::size_t>(t.state)].push_back(&t);
        decision.push_back(std::move(v));
        continue;
      }
      bases[static_cast<std::size_t>(t.state)].insert(t.base);
      v.tree.base.clear();
      if (bare.count(t.base)) {
        VoiceTree b = v;
        b.tree.patterns = {"*" + t.base + "*"};
        bare_trees.push_back(std::move(b));
      }
      v.tree.patterns = {"*-" + t.base + "+*"};
      decision.push_back(std::move(v));
    }
  }
  for (const auto& [logical, physical] : names) {
    if (context_dependent(logical) && (logical.find('-') == std::string::npos || logical.find('+') == std::string::npos))
      throw Error(m.source, "", "'" + logical + "' has context on one side only; the voice's trees serve l-c+r and bare names");
    const std::string centre = tree::centre_phone(logical);
    for (int s = 2; s <= states + 1; ++s) {
      bool covered = bases[static_cast<std::size_t>(s)].count(centre) > 0;
      for (const tree::DecisionTree* t : pattern_trees[static_cast<std::size_t>(s)]) covered = covered || t->covers(logical, s);
      if (covered) continue;
      if (context_dependent(logical))
        throw Error(m.source, "", "'" + logical + "' state " + std::to_string(s) + ": no tree covers it; give the trees (--tree) that do");
      if (logical.find_first_of("*?, \t{}()") != std::string::npos)
        throw Error(m.source, "", "model name '" + logical + "' cannot be an hts_engine pattern");
      auto it = models.find(physical);
      if (it == models.end()) throw Error(m.source, "", "'" + logical + "' names model '" + physical + "', which is not in the models");
      VoiceTree v;
      v.tree.state = s;
      v.tree.patterns = {"*" + logical + "*"};
      v.pdfs.push_back(&set.states[static_cast<std::size_t>(it->second->states[static_cast<std::size_t>(s - 2)])]);
      v.tree.single_leaf = leaf_name(prefix, s, 1);
      bare_trees.push_back(std::move(v));
    }
  }
  std::stable_sort(bare_trees.begin(), bare_trees.end(),
                   [](const VoiceTree& a, const VoiceTree& b) { return a.tree.patterns[0].size() > b.tree.patterns[0].size(); });
  decision.insert(decision.end(), std::make_move_iterator(bare_trees.begin()), std::make_move_iterator(bare_trees.end()));
  if (decision.empty()) throw Error(m.source, "", "no models");
  return decision;
}

std::string tree_text(const std::vector<VoiceTree>& trees, const tree::TreeSet* source) {
  tree::TreeSet ts;
  if (source) ts.questions = source->questions;
  for (const VoiceTree& v : trees) ts.trees.push_back(v.tree);
  return tree::format_trees(ts);
}

std::string pdf_bytes(const std::vector<VoiceTree>& trees, std::size_t length, const std::string& source) {
  std::string out;
  for (const VoiceTree& v : trees) append_u32(out, static_cast<std::uint32_t>(v.pdfs.size()));
  for (const VoiceTree& v : trees)
    for (const hmm::State* state : v.pdfs) {
      const hmm::Gaussian* p = &state->gaussian();
      if (p->mean.size() != length || p->var.size() != length)
        throw Error(source, "",
                    "a state of " + std::to_string(p->mean.size()) + " dimensions where " + std::to_string(length) + " are due");
      append_floats(out, p->mean);
      append_floats(out, p->var);
    }
  return out;
}

}  // namespace

std::string format_hts_voice(const VoiceSpec& spec) {
  static_assert(sizeof(float) == 4);
  if (!spec.stream.set || !spec.durations.set) throw Error("an HTS voice needs its models and their duration models");
  const hmm::ModelSet& set = *spec.stream.set;
  if (set.models.empty()) throw Error(spec.stream.source, "", "no models");
  const int states = static_cast<int>(set.models.front().states.size());
  const int windows = static_cast<int>(spec.windows.size());
  const int D = set.vecsize();
  if (windows < 1 || D % windows != 0)
    throw Error(spec.stream.source, "",
                "vector size " + std::to_string(D) + " does not split into " + std::to_string(windows) + " windows");
  if (spec.durations.set->vecsize() != states)
    throw Error(spec.durations.source, "",
                "duration models of " + std::to_string(spec.durations.set->vecsize()) + " states for models of " + std::to_string(states));
  if (spec.stream_name.empty() || spec.stream_name.find_first_of(",[]: \t\n") != std::string::npos)
    throw Error("stream name '" + spec.stream_name + "' cannot name an HTS stream");
  if (spec.comment.find('\n') != std::string::npos) throw Error("the voice's comment must be one line");

  const std::vector<VoiceTree> dur = voice_trees(spec.durations, 1, "dur");
  const std::vector<VoiceTree> str = voice_trees(spec.stream, states, spec.stream_name);
  // The data section, and each part's place in it ("first-last", bytes from its start).
  std::string data;
  auto place = [&](const std::string& part) {
    const std::size_t first = data.size();
    data += part;
    return std::to_string(first) + "-" + std::to_string(data.size() - 1);
  };
  const std::string dur_pdf = place(pdf_bytes(dur, static_cast<std::size_t>(states), spec.durations.source));
  const std::string dur_tree = place(tree_text(dur, spec.durations.trees));
  std::string wins;
  for (int w = 0; w < windows; ++w) wins += (w ? "," : "") + place(io::format_window(spec.windows[static_cast<std::size_t>(w)]));
  const std::string str_pdf = place(pdf_bytes(str, static_cast<std::size_t>(D), spec.stream.source));
  const std::string str_tree = place(tree_text(str, spec.stream.trees));

  const std::string& s = spec.stream_name;
  std::string out = "[GLOBAL]\n";
  out += "HTS_VOICE_VERSION:1.0\n";
  out += "SAMPLING_FREQUENCY:10000000\n";  // HTK's 100 ns units, so the frame period is exact
  out += "FRAME_PERIOD:" + std::to_string(spec.period) + "\n";
  out += "NUM_STATES:" + std::to_string(states) + "\n";
  out += "NUM_STREAMS:1\n";
  out += "STREAM_TYPE:" + s + "\n";
  out += "FULLCONTEXT_FORMAT:HTK\n";
  out += "FULLCONTEXT_VERSION:1.0\n";
  if (!spec.comment.empty()) out += "COMMENT:" + spec.comment + "\n";
  out += "[STREAM]\n";
  out += "VECTOR_LENGTH[" + s + "]:" + std::to_string(D / windows) + "\n";
  out += "IS_MSD[" + s + "]:0\n";
  out += "NUM_WINDOWS[" + s + "]:" + std::to_string(windows) + "\n";
  out += "USE_GV[" + s + "]:0\n";
  out += "OPTION[" + s + "]:\n";
  out += "[POSITION]\n";
  out += "DURATION_PDF:" + dur_pdf + "\n";
  out += "DURATION_TREE:" + dur_tree + "\n";
  out += "STREAM_WIN[" + s + "]:" + wins + "\n";
  out += "STREAM_PDF[" + s + "]:" + str_pdf + "\n";
  out += "STREAM_TREE[" + s + "]:" + str_tree + "\n";
  out += "[DATA]\n";
  return out + data;
}

}  // namespace glossa::gen
