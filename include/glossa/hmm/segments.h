// Labelled stretches of feature frames: the training examples of one phone (HInit, HRest).
#pragma once

#include <string>
#include <vector>

#include "glossa/hmm/training_data.h"

namespace glossa::hmm {

struct Segment {
  const io::ParamFile* feats = nullptr;
  std::size_t first = 0, last = 0;  // frames [first, last)
  std::string where;                // "file: label k", for messages
  std::size_t length() const { return last - first; }
};

// Every segment labelled `phone` in the utterances.
std::vector<Segment> segments_of(const std::vector<Utterance>& data, const std::string& phone);

// The fewest frames a path through the model can take (entry to exit), or -1 if the exit
// cannot be reached.
int min_duration(const Transitions& t);

}  // namespace glossa::hmm
