// SPDX-License-Identifier: GPL-3.0-or-later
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

// Which frames a label [start, end) gives. HTK's HInit and HRest (LoadSegment) take frames
// floor(start/period) to floor(end/period) inclusive, so a segment also holds the frame its
// end falls in; `rounded` takes the frames the label covers after rounding both times, as the
// embedded tools do, so neighbouring segments never share a frame.
enum class SegmentFrames { htk, rounded };

// Every segment labelled `phone` in the utterances.
std::vector<Segment> segments_of(const std::vector<Utterance>& data, const std::string& phone, SegmentFrames frames = SegmentFrames::htk);

// The fewest frames a path through the model can take (entry to exit), or -1 if the exit
// cannot be reached.
int min_duration(const Transitions& t);

}  // namespace glossa::hmm
