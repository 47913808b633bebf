// Triangle soups from OFF and OBJ text, read by the project rather than CGAL: CGAL 5.5's
// scanners cast file numbers to sizes unchecked (a negative face size is undefined behaviour),
// and a file from elsewhere must get an error naming its line instead. PLY stays with CGAL,
// after a check of its header.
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

// PLY stays with CGAL, but its header parser trusts the header's structure (a property line
// before any element line is undefined behaviour in CGAL 5.5): this checks the header first.
// Throws glossa::Error naming the line.
void check_ply_header(std::string_view bytes, const std::string& name);

}  // namespace glossa::mesh
