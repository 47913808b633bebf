// SPDX-License-Identifier: GPL-3.0-or-later
// Triangle soups from OFF, OBJ and PLY files, read by the project rather than CGAL: CGAL 5.5's
// readers trust the file's numbers (a negative OFF face size is undefined behaviour, a PLY list
// length of -1 asks for 2^64 items, a property before any element dereferences null), and a
// file from elsewhere must get an error naming its place instead.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glossa::mesh {

struct PolygonSoup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;  // 0-based indices into points, as in the file
};

// ASCII OFF (optional OFF/COFF/NOFF header, '#' comments, colours after a face's indices ignored).
PolygonSoup parse_off(std::string_view text, const std::string& name);
// OBJ: v and f lines (f a, a/t, a/t/n or a//n; negative indices count back); other lines ignored.
PolygonSoup parse_obj(std::string_view text, const std::string& name);

// PLY, ASCII or binary of either byte order (PLY 1.0): vertex x, y, z and face vertex_indices
// of any PLY number type; other elements and properties are read past. Every count is checked
// against what the file holds before anything is allocated for it.
PolygonSoup parse_ply(std::string_view bytes, const std::string& name);

}  // namespace glossa::mesh
