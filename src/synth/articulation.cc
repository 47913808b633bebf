// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/synth/articulation.h"

#include <cmath>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::synth {

std::vector<SubTarget> Articulation::phone(const std::string& name, const std::string& where) const {
  if (auto it = phones.find(name); it != phones.end()) return it->second;
  if (targets.count(name)) return {{name, 0.5}};
  throw Error(where, "phone '" + name + "'", "has no target in the articulation configuration");
}

std::vector<std::string> Articulation::channel_names() const {
  std::vector<std::string> out;
  for (const Sensor& s : sensors) {
    out.push_back(s.name + "x");
    out.push_back(s.name + "y");
  }
  return out;
}

namespace {

class Parser {
 public:
  Parser(const std::string& file, long line) : file_(file), line_(line) {}
  [[noreturn]] void fail(const std::string& msg) const { throw Error(file_, at_line(line_), msg); }
  double number(std::string_view tok, const char* what, double lo, double hi) const {
    auto v = parse_double(tok);
    if (!v || *v < lo || *v > hi)
      fail(std::string("expected ") + what + " in [" + fmt(lo) + ", " + fmt(hi) + "], got '" + std::string(tok) + "'");
    return *v;
  }

 private:
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
  const std::string& file_;
  long line_;
};

}  // namespace

Articulation parse_articulation(std::string_view text, const std::string& name) {
  Articulation a;
  std::map<std::string, long> target_lines, phone_lines;
  io::TextLines lines(text, name, {'#', true});
  while (lines.next()) {
    const auto& f = lines.fields();
    Parser p(name, lines.number());
    const std::string key(f[0]);
    if (key == "rate") {
      if (f.size() != 2) p.fail("expected 'rate HZ'");
      a.rate = p.number(f[1], "a frame rate in Hz", 1, 100000);
    } else if (key == "sensor") {
      if (!a.targets.empty()) p.fail("sensors must come before the targets");
      if (f.size() != 3) p.fail("expected 'sensor NAME TAU_SECONDS'");
      a.sensors.push_back({std::string(f[1]), p.number(f[2], "a time constant in seconds", 1e-4, 10)});
    } else if (key == "coarticulation") {
      if (f.size() != 3) p.fail("expected 'coarticulation ANTICIPATION CARRYOVER' (decay rates, 1/s)");
      a.anticipation = p.number(f[1], "a decay rate in 1/s", 0.1, 1000);
      a.carryover = p.number(f[2], "a decay rate in 1/s", 0.1, 1000);
    } else if (key == "variation") {
      if (f.size() % 2 != 1) p.fail("expected 'variation KIND VALUE ...' (target, timing, drift, noise)");
      for (std::size_t i = 1; i < f.size(); i += 2) {
        double v = p.number(f[i + 1], "a non-negative size", 0, 100);
        if (f[i] == "target")
          a.variation.target = v;
        else if (f[i] == "timing")
          a.variation.timing = v;
        else if (f[i] == "drift")
          a.variation.drift = v;
        else if (f[i] == "noise")
          a.variation.noise = v;
        else
          p.fail("unknown variation '" + std::string(f[i]) + "' (target, timing, drift, noise)");
      }
    } else if (key == "target") {
      if (a.sensors.empty()) p.fail("a target before any sensor line");
      if (f.size() != 2 + 3 * a.sensors.size())
        p.fail("expected 'target NAME' and x y weight for each of the " + std::to_string(a.sensors.size()) + " sensors");
      std::string t(f[1]);
      if (target_lines.count(t)) p.fail("target '" + t + "' defined twice (first at line " + std::to_string(target_lines[t]) + ")");
      target_lines[t] = lines.number();
      Target& tg = a.targets[t];
      for (std::size_t s = 0; s < a.sensors.size(); ++s) {
        tg.x.push_back(p.number(f[2 + 3 * s], "a position in mm", -1000, 1000));
        tg.y.push_back(p.number(f[3 + 3 * s], "a position in mm", -1000, 1000));
        tg.weight.push_back(p.number(f[4 + 3 * s], "a positive weight", 1e-6, 1e6));
      }
    } else if (key == "phone") {
      if (f.size() < 3) p.fail("expected 'phone NAME TARGET@FRACTION ...'");
      std::string ph(f[1]);
      if (phone_lines.count(ph)) p.fail("phone '" + ph + "' defined twice");
      phone_lines[ph] = lines.number();
      auto& subs = a.phones[ph];
      for (std::size_t i = 2; i < f.size(); ++i) {
        std::size_t at = f[i].rfind('@');
        SubTarget st;
        st.target = std::string(f[i].substr(0, at));
        if (at != std::string_view::npos) st.fraction = p.number(f[i].substr(at + 1), "a fraction", 0, 1);
        if (!subs.empty() && st.fraction < subs.back().fraction) p.fail("sub-target fractions must not decrease");
        subs.push_back(st);
      }
    } else {
      p.fail("unknown keyword '" + key + "' (rate, sensor, coarticulation, variation, target, phone)");
    }
  }
  if (a.sensors.empty()) throw Error(name, "", "no sensor lines");
  if (a.targets.empty()) throw Error(name, "", "no target lines");
  for (const auto& [ph, subs] : a.phones)
    for (const SubTarget& st : subs)
      if (!a.targets.count(st.target))
        throw Error(name, at_line(phone_lines[ph]), "phone '" + ph + "' aims at unknown target '" + st.target + "'");
  return a;
}

Articulation read_articulation(const std::string& path) { return parse_articulation(read_file(path), path); }

}  // namespace glossa::synth
