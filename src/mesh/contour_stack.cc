// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/contour_stack.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::mesh {

namespace {
// Coordinates in mm: anything beyond a kilometre is a unit mistake or damage, and would not fit
// the fixed-point text format_contours writes.
constexpr double kMaxCoordinate = 1e6;
constexpr std::size_t kMaxApexes = 64;  // points of one end's ridge
std::optional<double> coordinate(std::string_view token) {
  auto v = parse_double(token);
  if (v && !(std::fabs(*v) <= kMaxCoordinate)) return std::nullopt;
  return v;
}
}  // namespace

ContourStack parse_contours(std::string_view text, const std::string& name) {
  ContourStack out;
  std::vector<Contour>& stack = out.contours;
  std::vector<long> starts;
  bool apex_after = false;
  io::TextLines lines(text, name, io::kHashComments);
  while (lines.next()) {
    const auto& tok = lines.fields();
    if (tok[0] == "apex") {
      if (tok.size() != 4) lines.fail("expected 'apex x y z' in mm");
      const auto x = coordinate(tok[1]), y = coordinate(tok[2]), z = coordinate(tok[3]);
      if (!x || !y || !z) lines.fail("expected 'apex x y z' in mm");
      auto& ridge = stack.empty() ? out.first_apex : out.last_apex;
      if (ridge.size() >= kMaxApexes) lines.fail("more than " + std::to_string(kMaxApexes) + " apex points at one end");
      ridge.push_back(Vec3{*x, *y, *z});
      apex_after = !stack.empty();
      continue;
    }
    if (apex_after) lines.fail("an apex line after the last contour must end the file");
    if (tok[0] == "contour") {
      std::string label;
      for (std::size_t i = 1; i < tok.size(); ++i) label += (i > 1 ? " " : "") + std::string(tok[i]);
      stack.push_back({label, {}});
      starts.push_back(lines.number());
      continue;
    }
    if (stack.empty()) lines.fail("points before the first 'contour' line");
    if (tok.size() != 3) lines.fail("expected 'x y z' in mm");
    Vec3 p;
    double* xyz[3] = {&p.x, &p.y, &p.z};
    for (int k = 0; k < 3; ++k) {
      auto v = coordinate(tok[k]);
      if (!v) lines.fail_at(k, "expected a finite number of mm (within 1e6), found '" + std::string(tok[k]) + "'");
      *xyz[k] = *v;
    }
    stack.back().points.push_back(p);
  }
  if (stack.empty()) throw Error(name, at_line(1), "empty contour stack: no 'contour' blocks");
  for (std::size_t i = 0; i < stack.size(); ++i)
    if (stack[i].points.size() < 3)
      throw Error(name, at_line(starts[i]),
                  "contour " + std::to_string(i + 1) + " has " + std::to_string(stack[i].points.size()) + " points, fewer than 3");
  return out;
}

ContourStack read_contours(const std::string& path) { return parse_contours(read_file(path), path); }

std::string format_contours(const ContourStack& all) {
  std::string out = "# glossa contour stack: mm, x anterior +, y up +, z lateral\n";
  char buf[96];
  const auto& stack = all.contours;
  for (const Vec3& a : all.first_apex) {
    std::snprintf(buf, sizeof buf, "apex %.6f %.6f %.6f\n", a.x, a.y, a.z);
    out += buf;
  }
  for (std::size_t i = 0; i < stack.size(); ++i) {
    out += "contour " + (stack[i].label.empty() ? std::to_string(i + 1) : stack[i].label) + "\n";
    for (const Vec3& p : stack[i].points) {
      std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f\n", p.x, p.y, p.z);
      out += buf;
    }
  }
  for (const Vec3& a : all.last_apex) {
    std::snprintf(buf, sizeof buf, "apex %.6f %.6f %.6f\n", a.x, a.y, a.z);
    out += buf;
  }
  return out;
}

void write_contours(const std::string& path, const ContourStack& stack) { write_file(path, format_contours(stack)); }

}  // namespace glossa::mesh
