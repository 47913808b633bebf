// SPDX-License-Identifier: GPL-3.0-or-later
// Decision trees over model names, as HHEd builds them and hts_engine reads them.
//
// A question is a named set of HTK patterns ("R-Nasal" = { *+m, *+n }): a model name answers
// yes if any pattern matches it. A tree belongs to one state position of the models it serves:
// as HTK names trees, those whose base phone is its name (a[3]: state 3 of a, a+b, x-a+y, ...),
// or as HTS's HHEd -p names them, those its patterns match ({(*-a+*)}[3]). Its internal nodes
// ask questions and its leaves name tied states (~s macros).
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
  std::string base;                   // the base phone of the models it serves (HTK's tree name), or
  std::vector<std::string> patterns;  // when base is empty: the patterns of the models it serves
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

// HHEd's ST format (docs/formats/trees.md): QS lines, then per tree a header "base[state]" or
// "{patterns}[state]" and a single quoted leaf or a braced node list "id question no yes"
// (ids 0, -1, -2, ...; leaves quoted macro names). Written as HTK 3.4.1's HHEd writes it.
std::string format_trees(const TreeSet& trees);
TreeSet parse_trees(std::string_view text, const std::string& name);
TreeSet read_trees(const std::string& path);
void write_trees(const std::string& path, const TreeSet& trees);  // atomic

}  // namespace glossa::tree
