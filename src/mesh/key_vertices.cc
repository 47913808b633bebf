// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/key_vertices.h"

#include <cstdio>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::mesh {

void write_keys(const std::string& path, const KeyVertices& k) {
  std::string out = "# glossa key vertices: name, vertex index, rest position x y z (mm)\n";
  char buf[128];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "T%d %zu %.6f %.6f %.6f\n", i + 1, k.index[i], k.position[i].x, k.position[i].y, k.position[i].z);
    out += buf;
  }
  write_file(path, out);
}

KeyVertices read_keys(const std::string& path, std::size_t vertices) {
  KeyVertices k;
  int seen = 0;
  io::TextLines lines = io::TextLines::read(path, io::kHashComments);
  while (lines.next()) {
    const auto& tok = lines.fields();
    if (tok.size() != 5 || tok[0].size() != 2 || tok[0][0] != 'T' || tok[0][1] < '1' || tok[0][1] > '3')
      lines.fail("expected 'T1|T2|T3 index x y z'");
    const int i = tok[0][1] - '1';
    const long long idx = lines.integer(1, "a vertex index");
    if (idx < 0) lines.fail("expected a vertex index, found '" + std::string(tok[1]) + "'");
    if (vertices > 0 && static_cast<std::size_t>(idx) >= vertices)
      lines.fail("vertex " + std::to_string(idx) + " is out of range (the mesh has " + std::to_string(vertices) + ")");
    k.position[i] = {lines.real(2, "a coordinate"), lines.real(3, "a coordinate"), lines.real(4, "a coordinate")};
    k.index[i] = static_cast<std::size_t>(idx);
    seen |= 1 << i;
  }
  if (seen != 7) throw Error(path, "", "expected the three keys T1, T2 and T3");
  return k;
}

}  // namespace glossa::mesh
