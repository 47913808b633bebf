// SPDX-License-Identifier: GPL-3.0-or-later
// The checks every closed tongue mesh must pass, through CGAL's Polygon Mesh Processing:
// triangles only, valid and manifold, closed, no degenerate faces, no self intersection,
// outward orientation, positive volume.
#pragma once

#include <string>

#include "glossa/mesh/mesh_arrays.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

// Throws glossa::Error naming `name` and what failed.
MeshReport check_closed_mesh(const Mesh& mesh, const std::string& name);

}  // namespace glossa::mesh
