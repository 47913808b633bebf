// SPDX-License-Identifier: GPL-3.0-or-later
// The word lattice of an N-best recognition (HVite -n N with -z), as HRec makes it from its
// word-end records, and the N best word sequences through it (HRec's TranscriptionFromLattice).
//
// A node per word end a token passed (its time, word and pronunciation), the start (time 0, no
// word) and the end (the last frame, no word); an arc from each word end a token came from, the
// best and the alternatives the N tokens of a state kept (one per word history), with the
// acoustic and the language model log likelihoods between them.
//
// The N best: the lattice's paths in order of their whole log likelihood (acoustic, the language
// model scaled, the penalty of each word), found best first (A* with the best completion of
// each node); a path with the words of a better one is left out.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace glossa::hmm {

// The scales of HVite's lattice scores and its arithmetic of an arc, in single precision where
// HTK keeps floats: a word's score in any transcription HVite writes is its arc's total.
struct LatticeScales {
  float lm_scale = 1, penalty = 0, pron_scale = 1;
  // LatFromPaths: the acoustic log likelihood of an arc whose token went from prev_like to like,
  // less its scaled language model and, into a word, the penalty and its scaled pronunciation
  float acoustic(double like, double prev_like, float lm, float pron, bool word) const;
  // LArcTotLike: acoustic + scaled language model + scaled pronunciation + the penalty (none into
  // a node without a word), the scaled sum in single precision as HTK keeps it
  double total(float ac, float lm, float pron, bool word) const;
};

struct WordLattice {
  struct Node {
    std::size_t frame = 0;              // its time: frames done
    std::string word;                   // "" for the start and the end
    std::optional<std::string> output;  // what the word writes (nullopt: nothing)
    int pron = 1;                       // the pronunciation's number, from 1 (SLF v=)
    double score = 0;                   // the log likelihood there (orders nodes of one time)
  };
  struct Arc {
    int start, end;
    float ac;  // acoustic log likelihood (SLF a=)
    float lm;  // language model log probability, unscaled (SLF l=)
    float pr;  // pronunciation log probability
  };
  std::vector<Node> nodes;  // nodes[0] is the start
  std::vector<Arc> arcs;
  LatticeScales scales;

  double total(const Arc& a) const;  // LatticeScales::total of the arc
};

// One word of an N-best path.
struct LatticeWord {
  std::string word;
  std::optional<std::string> output;
  std::size_t start = 0, end = 0;  // frames
  double score = 0;                // the arc's total
};

// The n best word sequences, best first (fewer if the lattice has fewer distinct ones).
std::vector<std::vector<LatticeWord>> best_paths(const WordLattice& lat, int n);

// The SLF text as HVite writes it with its default -q tvaldmn: VERSION, UTTERANCE, lmname,
// lmscale and wdpenalty, acscale, vocab; nodes (I= t= W= v=) in order of time, arcs (J= S= E=
// a= l=) in order of end and start node. frame_seconds: the sample period in seconds.
struct LatticeHeader {
  std::string utterance, lm_name, vocab;
};
std::string format_lattice(const WordLattice& lat, const LatticeHeader& h, double frame_seconds);

}  // namespace glossa::hmm
