// SPDX-License-Identifier: GPL-3.0-or-later
// Stacks of tongue contours, as traced on MR slices: one closed polygon per slice.
//
// Text format (docs/formats/contours.md): '#' comments; "contour" starts a block (anything
// after the word is a free label); then one point per line, "x y z" in mm in the glossa frame
// (x anterior +, y up +, z lateral). The polygon closes itself (do not repeat the first point).
// Optional "apex x y z" lines before the first contour or after the last give the point the
// end of the tongue runs out to (its tip or root) — or, several in a row, the ridge it runs out
// to (a root ending in two lobes: lobe, notch, lobe); without one, the end is capped flat.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glossa::mesh {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct Contour {
  std::string label;
  std::vector<Vec3> points;
};

struct ContourStack {
  std::vector<Contour> contours;
  std::vector<Vec3> first_apex, last_apex;  // empty, one point, or a ridge (a polyline)
  std::size_t size() const { return contours.size(); }
};

// Throws glossa::Error naming the file and line: non-numeric or non-finite values, a contour
// of fewer than 3 points, an empty stack.
ContourStack parse_contours(std::string_view text, const std::string& name);
ContourStack read_contours(const std::string& path);
std::string format_contours(const ContourStack& stack);
void write_contours(const std::string& path, const ContourStack& stack);  // atomic

}  // namespace glossa::mesh
