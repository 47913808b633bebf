// SPDX-License-Identifier: GPL-3.0-or-later
// The three key vertices (T1 tip, T2 body, T3 dorsum), where the EMA sensors sit, and their
// file; key_placement.h finds them on a mesh.
//
// Keys file (docs/formats/keys.md): '#' comments, then "T1 index x y z" for T1, T2, T3 —
// vertex index in the mesh file and its rest position in mm.
#pragma once

#include <array>
#include <string>

#include "glossa/mesh/contour_stack.h"

namespace glossa::mesh {

struct KeyVertices {
  std::array<std::size_t, 3> index{};
  std::array<Vec3, 3> position{};
};

void write_keys(const std::string& path, const KeyVertices& keys);  // atomic
// Throws glossa::Error on a malformed file or (with vertices > 0) an index out of range.
KeyVertices read_keys(const std::string& path, std::size_t vertices = 0);

}  // namespace glossa::mesh
