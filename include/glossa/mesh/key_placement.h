// SPDX-License-Identifier: GPL-3.0-or-later
// Where the key vertices go on a mesh: vertices of the upper midsagittal surface (|z| <= band,
// facing up). Needs CGAL (surface_mesh.h).
#pragma once

#include <array>

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

// The upper-midsagittal vertex nearest each landmark.
KeyVertices keys_from_landmarks(const Mesh& mesh, const std::array<Vec3, 3>& landmarks, double band);
// Along the upper midsagittal contour (the section z = 0) at these arc distances (mm) from
// the tip (its most anterior point), snapped to the nearest upper-midsagittal vertex.
KeyVertices keys_along_midline(const Mesh& mesh, const std::array<double, 3>& distances, double band);

}  // namespace glossa::mesh
