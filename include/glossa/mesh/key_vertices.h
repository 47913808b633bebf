// SPDX-License-Identifier: GPL-3.0-or-later
// The three key vertices (T1 tip, T2 body, T3 dorsum), where the EMA sensors sit: vertices on
// the upper midsagittal surface (|z| <= band, facing up).
//
// Keys file (docs/formats/keys.md): '#' comments, then "T1 index x y z" for T1, T2, T3 —
// vertex index in the mesh file and its rest position in mm.
#pragma once

#include <array>
#include <string>

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

struct KeyVertices {
  std::array<std::size_t, 3> index{};
  std::array<Vec3, 3> position{};
};

// The upper-midsagittal vertex nearest each landmark.
KeyVertices keys_from_landmarks(const Mesh& mesh, const std::array<Vec3, 3>& landmarks, double band);
// Along the upper midsagittal contour (the section z = 0) at these arc distances (mm) from
// the tip (its most anterior point), snapped to the nearest upper-midsagittal vertex.
KeyVertices keys_along_midline(const Mesh& mesh, const std::array<double, 3>& distances, double band);

void write_keys(const std::string& path, const KeyVertices& keys);  // atomic
// Throws glossa::Error on a malformed file or (with vertices > 0) an index out of range.
KeyVertices read_keys(const std::string& path, std::size_t vertices = 0);

}  // namespace glossa::mesh
