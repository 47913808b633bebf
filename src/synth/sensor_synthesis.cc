// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/synth/sensor_synthesis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "glossa/synth/random_stream.h"
#include "glossa/util/error.h"

namespace glossa::synth {

namespace {

struct Point {
  double time;
  std::vector<double> x, y, log_weight;  // per sensor
};

// The timed, scattered targets of an utterance.
std::vector<Point> target_points(const Articulation& a, const io::Labels& labels, const std::string& utt, std::uint64_t seed,
                                 const std::string& where) {
  RandomStream scatter(seed, utt, "target");
  RandomStream timing(seed, utt, "timing");
  std::vector<Point> points;
  long long last_end = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const io::Label& l = labels[i];
    const std::string place = "label " + std::to_string(i + 1);
    if (!l.timed()) throw Error(where, place, "label has no times; emasynth needs timed labels");
    if (l.end <= l.start) throw Error(where, place, "label '" + l.name + "' ends before it starts");
    if (l.start < last_end) throw Error(where, place, "label '" + l.name + "' overlaps the one before");
    last_end = l.end;
    const double t0 = static_cast<double>(l.start) * 1e-7, dur = static_cast<double>(l.end - l.start) * 1e-7;
    for (const SubTarget& st : a.phone(l.name, where)) {
      const Target& tg = a.targets.at(st.target);
      Point p;
      // Timing scatter stays inside the phone, so the order of targets is kept.
      double shift = a.variation.timing * timing.normal();
      p.time = t0 + std::clamp(st.fraction * dur + shift, 0.0, dur);
      for (std::size_t s = 0; s < a.sensors.size(); ++s) {
        p.x.push_back(tg.x[s] + a.variation.target * scatter.normal());
        p.y.push_back(tg.y[s] + a.variation.target * scatter.normal());
        p.log_weight.push_back(std::log(tg.weight[s]));
      }
      points.push_back(std::move(p));
    }
  }
  if (points.empty()) throw Error(where, "", "no labels");
  return points;
}

// Dominance-weighted goal of sensor s at time t. Log-domain weights keep long pauses finite.
void goal_at(const Articulation& a, const std::vector<Point>& pts, std::size_t s, double t, double& gx, double& gy) {
  double best = -std::numeric_limits<double>::infinity();
  thread_local std::vector<double> logd;
  logd.resize(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    double d = pts[k].time - t;
    logd[k] = pts[k].log_weight[s] - (d > 0 ? a.anticipation * d : -a.carryover * d);
    best = std::max(best, logd[k]);
  }
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    double w = std::exp(logd[k] - best);
    if (w < 1e-12) continue;
    sw += w;
    sx += w * pts[k].x[s];
    sy += w * pts[k].y[s];
  }
  gx = sx / sw;
  gy = sy / sw;
}

}  // namespace

SensorTracks synthesise_sensors(const Articulation& a, const io::Labels& labels, const std::string& utt, std::uint64_t seed,
                                const std::string& where) {
  const std::vector<Point> pts = target_points(a, labels, utt, seed, where);
  SensorTracks out;
  out.rate = a.rate;
  out.channels = a.channel_names();
  const double end = static_cast<double>(labels.back().end) * 1e-7;
  const auto frames = static_cast<std::size_t>(std::llround(end * a.rate));
  const std::size_t nch = out.channels.size();
  out.values.assign(frames * nch, 0.0f);

  // Integrate at >= 1 kHz with the goal held over each step (exact for the damped system).
  const int sub = std::max(1, static_cast<int>(std::ceil(1000.0 / a.rate)));
  const double h = 1.0 / (a.rate * sub);
  for (std::size_t s = 0; s < a.sensors.size(); ++s) {
    const double w = 1.0 / a.sensors[s].tau, decay = std::exp(-w * h);
    double gx, gy;
    goal_at(a, pts, s, 0.0, gx, gy);
    double x = gx, y = gy, vx = 0, vy = 0;
    auto step = [&](double& pos, double& vel, double goal) {
      double e = pos - goal;
      double e1 = decay * ((1 + w * h) * e + h * vel);
      double v1 = decay * (-w * w * h * e + (1 - w * h) * vel);
      pos = goal + e1;
      vel = v1;
    };
    for (std::size_t i = 0; i < frames; ++i) {
      out.values[i * nch + 2 * s] = static_cast<float>(x);
      out.values[i * nch + 2 * s + 1] = static_cast<float>(y);
      for (int k = 0; k < sub; ++k) {
        goal_at(a, pts, s, (static_cast<double>(i * sub + k) + 0.5) * h, gx, gy);
        step(x, vx, gx);
        step(y, vy, gy);
      }
    }
  }

  // Drift and noise, each from its own stream, drawn in a fixed order whatever their sizes.
  RandomStream drift(seed, utt, "drift"), noise(seed, utt, "noise");
  for (std::size_t c = 0; c < nch; ++c) {
    double f[2], ph[2];
    for (int j = 0; j < 2; ++j) {
      f[j] = 0.05 + 0.25 * drift.uniform();  // Hz
      ph[j] = 2 * std::numbers::pi * drift.uniform();
    }
    for (std::size_t i = 0; i < frames; ++i) {
      double t = static_cast<double>(i) / a.rate;
      double d = std::sin(2 * std::numbers::pi * f[0] * t + ph[0]) + std::sin(2 * std::numbers::pi * f[1] * t + ph[1]);
      out.values[i * nch + c] += static_cast<float>(a.variation.drift * d);  // two unit sinusoids: rms 1
    }
  }
  for (std::size_t i = 0; i < out.values.size(); ++i) out.values[i] += static_cast<float>(a.variation.noise * noise.normal());
  return out;
}

}  // namespace glossa::synth
