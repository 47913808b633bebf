// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/recognition_labels.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "glossa/io/label.h"

namespace glossa::hmm {
namespace {

// HLabel's label: times in 100 ns (-1: none), scores in float as HTK keeps them, and up to
// two auxiliary labels (HTK's auxLab[1], auxLab[2]: here aux[0], aux[1])
struct Line {
  double start = 0, end = 0;
  std::string name;
  float score = 0;
  std::optional<std::string> aux[2];
  float aux_score[2] = {0, 0};
};

std::string state_name(const AlignedSegment& g, bool models) {
  return models ? "s" + std::to_string(g.state) : g.model + "[" + std::to_string(g.state) + "]";
}

}  // namespace

char unknown_output_option(const std::string& format) {
  for (char c : format)
    if (std::string("NCSTWMX").find(c) == std::string::npos) return c;
  return 0;
}

std::string recognition_labels(const Recognition& r, long long sample_period, const TranscriptionOptions& o) {
  const double period = static_cast<double>(sample_period);
  // TranscriptionFromLattice: the levels there are, unless a word has no alignment
  bool states = false, models = false;
  for (const RecognisedWord& w : r.words) {
    if (w.segments.empty()) {
      states = models = false;
      break;
    }
    for (const AlignedSegment& g : w.segments) (g.state < 0 ? models : states) = true;
  }
  const int n_aux = (states ? 1 : 0) + (models ? 1 : 0);
  std::vector<Line> lines;
  if (n_aux > 0) {
    for (const RecognisedWord& w : r.words) {
      double start = static_cast<double>(w.start) * period;
      std::optional<std::string> word = w.word, model;
      float lm = static_cast<float>(w.lm), model_score = 0;
      for (const AlignedSegment& g : w.segments) {
        if (g.state < 0 && states) {
          model = g.model;
          model_score = static_cast<float>(g.score);
          continue;
        }
        Line l;
        l.name = g.state < 0 ? g.model : state_name(g, o.models);
        l.score = static_cast<float>(g.score);
        l.start = start;
        l.end = start + static_cast<double>(g.frames) * period;
        start = l.end;
        l.aux[n_aux - 1] = word;
        l.aux_score[n_aux - 1] = lm;
        word.reset();
        lm = 0;
        if (states && models) {
          l.aux[0] = model;
          l.aux_score[0] = model_score;
          model.reset();
          model_score = 0;
        }
        lines.push_back(std::move(l));
      }
    }
  } else {
    for (const RecognisedWord& w : r.words) {
      if (!w.output || w.output->empty()) continue;
      Line l;
      l.name = *w.output;
      l.score = static_cast<float>(w.score);
      l.start = static_cast<double>(w.start) * period;
      l.end = static_cast<double>(w.end) * period;
      lines.push_back(std::move(l));
    }
  }

  // FormatTranscription, in its order
  auto has = [&](char c) { return o.format.find(c) != std::string::npos; };
  if (has('S'))
    for (Line& l : lines) l.score = l.aux_score[0] = l.aux_score[1] = 0;
  if (has('X'))
    for (Line& l : lines) {
      const std::size_t bracket = o.states && !o.models ? l.name.rfind('[') : std::string::npos;
      l.name = bracket == std::string::npos ? io::tri_strip(l.name) : io::tri_strip(l.name.substr(0, bracket)) + l.name.substr(bracket);
      for (auto& a : l.aux)
        if (a) a = io::tri_strip(*a);
    }
  if (has('N'))
    for (std::size_t i = 0; i < lines.size(); ++i) {
      Line& l = lines[i];
      const int frames = static_cast<int>(std::floor((l.end - l.start) / period + 0.4));
      l.score = frames == 0 ? 0.0f : l.score / static_cast<float>(frames);
      if (o.states && o.models && n_aux > 0 && l.aux[0]) {
        double end = l.end;  // HLabel's AuxLabEndTime: up to the next line with a model
        for (std::size_t k = i + 1; k < lines.size() && !lines[k].aux[0]; ++k) end = lines[k].end;
        const int model_frames = static_cast<int>(std::floor((end - l.start) / period + 0.4));
        l.aux_score[0] = model_frames == 0 ? 0.0f : l.aux_score[0] / static_cast<float>(model_frames);
      }
    }
  if (has('T'))
    for (Line& l : lines) l.start = l.end = -1;
  if (has('C'))
    for (Line& l : lines) l.start += period / 2, l.end -= period / 2;
  if (has('W') && n_aux > 0)
    for (Line& l : lines) l.aux[n_aux - 1].reset();
  if (has('M') && o.models && o.states && n_aux == 2)
    for (Line& l : lines) {
      l.aux[0] = l.aux[1];
      l.aux_score[0] = l.aux_score[1];
      l.aux[1].reset();
    }

  // SaveHTKLabels: a column's scores only if one of them is not 0
  bool scored[3] = {false, false, false};
  for (const Line& l : lines) {
    scored[0] = scored[0] || l.score != 0;
    for (int j = 0; j < n_aux; ++j) scored[j + 1] = scored[j + 1] || l.aux_score[j] != 0;
  }
  std::string out;
  char buf[64];
  for (const Line& l : lines) {
    if (l.start >= 0) {
      std::snprintf(buf, sizeof buf, "%.0f ", l.start);
      out += buf;
      if (l.end >= 0) {
        std::snprintf(buf, sizeof buf, "%.0f ", l.end);
        out += buf;
      }
    }
    out += l.name;
    if (scored[0]) {
      std::snprintf(buf, sizeof buf, " %f", static_cast<double>(l.score));
      out += buf;
    }
    for (int j = 0; j < n_aux; ++j)
      if (l.aux[j]) {
        out += " " + *l.aux[j];
        if (scored[j + 1]) {
          std::snprintf(buf, sizeof buf, " %f", static_cast<double>(l.aux_score[j]));
          out += buf;
        }
      }
    out += "\n";
  }
  return out;
}

}  // namespace glossa::hmm
