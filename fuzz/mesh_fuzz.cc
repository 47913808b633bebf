// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh files as tdeform, mesh2contours and the test tools read them (read_mesh: the project's
// OFF, OBJ and PLY readers, then CGAL's soup orientation and mesh building), by selector:
// OFF (0), OBJ (1), PLY (2). An accepted mesh is a valid triangle mesh with finite coordinates.
#include <cmath>

#include "fuzz_input.h"
#include "glossa/mesh/surface_mesh.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const suffixes[] = {".off", ".obj", ".ply"};
  const auto in = fuzz::select(data, size, 3);
  const std::string path = fuzz::as_file(in.data, in.size, suffixes[in.which]);
  mesh::Mesh m;
  if (!fuzz::accepts([&] { m = mesh::read_mesh(path); })) return 0;
  fuzz::require(m.is_valid(false), "valid halfedge structure");
  const auto arrays = mesh::to_arrays(m);
  for (const auto& v : arrays.vertices) fuzz::require(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]), "finite vertices");
  for (const auto& f : arrays.faces)
    for (int i : f) fuzz::require(i >= 0 && static_cast<std::size_t>(i) < arrays.vertices.size(), "face indices");
  return 0;
}
