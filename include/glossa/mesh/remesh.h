// SPDX-License-Identifier: GPL-3.0-or-later
// Isotropic remeshing (CGAL's Polygon Mesh Processing) to a target edge length, keeping the
// key vertices exactly where they are.
#pragma once

#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

// Returns the keys with their indices in the remeshed (compacted) mesh.
KeyVertices remesh_keeping_keys(Mesh& mesh, double edge_length, const KeyVertices& keys, int iterations = 3);

}  // namespace glossa::mesh
