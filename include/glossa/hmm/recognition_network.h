// SPDX-License-Identifier: GPL-3.0-or-later
// A word network expanded into the network of HMMs a recogniser passes tokens through (HTK's
// HNet): each word node becomes, per pronunciation, a chain of its phones' models and a word-end
// node; null nodes and words without phones are word-end nodes alone. Links join word ends to the
// next words' first models and carry the arcs' language model log probabilities.
//
// With contexts (PhoneContexts), each phone's model is the one for its neighbours. Within words,
// a word's first and last phones have no context outside it. Across words, the first phone's
// left context is the last phone of the word before and the last phone's right context the
// first of the word after, through null nodes and words without phones: a word has a first
// model for each left context that leads into it and a word end for each right context it leads
// to, and a null node a copy for each pair of contexts around it, so that every path through the
// network meets models of its own neighbours. Where the network starts or ends there is no
// context.
#pragma once
#include <string>
#include <vector>

#include "glossa/hmm/dictionary.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/phone_contexts.h"
#include "glossa/hmm/training_data.h"
#include "glossa/hmm/word_network.h"

namespace glossa::hmm {

struct RecognitionNetwork {
  struct Link {
    int to;
    float lm;
  };
  struct Node {
    int model = -1;  // an HMM's model index, or -1: a word end
    bool tee = false;
    const Pronunciation* pron = nullptr;  // a word end's (nullptr: a null node)
    int pron_number = 1;                  // its place among the word's pronunciations, from 1
    std::string word;
    std::vector<Link> links;
    bool ends = false;  // a word end of the network's end node
  };
  std::vector<Node> nodes;
  std::vector<int> starts;  // the nodes the first tokens enter
};

// Throws glossa::Error (`where` naming the network) for a word the dictionary lacks, a phone
// (or a phone in its context) the list has no model for, or a model of more than 60 states.
// With across_words or within_words, contexts must be given.
RecognitionNetwork expand_network(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict,
                                  ContextExpansion expansion, const PhoneContexts* contexts, const std::string& where);

}  // namespace glossa::hmm
