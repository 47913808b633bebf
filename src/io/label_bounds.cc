// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/label_bounds.h"

#include <cstdio>

#include "glossa/util/error.h"

namespace glossa::io {
namespace {

std::string secs(long long t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f s", static_cast<double>(t) * 1e-7);
  return buf;
}

}  // namespace

Labels fit_labels(const Labels& labels, const LabelBounds& bounds, const std::string& source, const std::string& features) {
  Labels out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Label lab = labels[i];
    const std::string place = "label " + std::to_string(i + 1);
    if (!lab.timed()) throw Error(source, place, "label '" + lab.name + "' has no times");
    if (!out.empty() && lab.start < out.back().end)
      throw Error(source, place, "label '" + lab.name + "' starts before the previous one ends");
    if (lab.end > bounds.end + bounds.tolerance) {
      if (!bounds.clip)
        throw Error(source, place,
                    "label '" + lab.name + "' ends at " + secs(lab.end) + ", past the end of the features (" + features + ": " +
                        secs(bounds.end) + "); use --clip to cut it");
      if (lab.start >= bounds.end) continue;
      lab.end = bounds.end;
    }
    out.push_back(std::move(lab));
  }
  if (out.empty()) throw Error(source, "", "no labels left inside the features");
  return out;
}

}  // namespace glossa::io
