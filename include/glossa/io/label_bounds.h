// SPDX-License-Identifier: GPL-3.0-or-later
// Checking labels against the features they describe.
#pragma once

#include <string>

#include "glossa/io/label.h"

namespace glossa::io {

struct LabelBounds {
  long long end = 0;        // 100 ns: end of the features (frames * sample period)
  long long tolerance = 0;  // 100 ns a label may overshoot without complaint
  bool clip = false;        // cut labels at the end (dropping those that start after it)
};

// Labels must be timed, in order and not overlapping, and end by bounds.end + tolerance
// (or be clipped). Throws glossa::Error naming `source` and the label ("label 3": the third).
Labels fit_labels(const Labels& labels, const LabelBounds& bounds, const std::string& source, const std::string& features);

}  // namespace glossa::io
