// Decision trees over model names, as HHEd builds them and hts_engine reads them.
//
// A question is a named set of HTK patterns ("R-Nasal" = { *+m, *+n }): a model name answers
// yes if any pattern matches it. A tree belongs to one state position of the models its
// patterns cover ({*-a+*}[3]: state 3 of every triphone of a); its internal nodes ask
// questions and its leaves name tied states (~s macros).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::tree {

struct Question {
  std::string name;
  std::vector<std::string> patterns;
  bool matches(std::string_view model) const;
};

struct TreeNode {
  int question = -1;  // index into TreeSet::questions
  // A child is another node (index into nodes, > 0) or a leaf (node < 0, leaf named).
  struct Child {
    int node = -1;
    std::string leaf;
  };
  Child no, yes;
};

struct DecisionTree {
  std::vector<std::string> patterns;  // which models the tree serves
  int state = 2;                      // HTK state number (2..N-1)
  std::vector<TreeNode> nodes;        // nodes[0] is the root; empty when the tree is one leaf
  std::string single_leaf;            // the leaf of a tree without questions

  bool covers(std::string_view model, int state_number) const;
  std::size_t leaves() const { return nodes.empty() ? 1 : nodes.size() + 1; }
};

struct TreeSet {
  std::vector<Question> questions;
  std::vector<DecisionTree> trees;

  int find_question(std::string_view name) const;  // -1 if absent
  // The leaf a model's state reaches, or nullptr if no tree covers it.
  const std::string* leaf_for(std::string_view model, int state_number) const;
};

// HHEd's ST format: QS lines, then per tree "{patterns}[state]" and a braced node list
// "id question no-child yes-child" (ids 0, -1, -2, ...; leaves quoted macro names).
std::string format_trees(const TreeSet& trees);
TreeSet parse_trees(std::string_view text, const std::string& name);
TreeSet read_trees(const std::string& path);
void write_trees(const std::string& path, const TreeSet& trees);  // atomic

}  // namespace glossa::tree
