// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh type of the mesh library (CGAL's Surface_mesh over an exact-predicates kernel) and
// its files: OFF, OBJ and PLY by extension. This header and those that include it need CGAL
// (the glossa::mesh_cgal target, pkg-config glossa-mesh-cgal); mesh_arrays.h is the same
// mesh without it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "glossa/mesh/mesh_arrays.h"

namespace glossa::mesh {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

MeshArrays to_arrays(const Mesh& mesh);
// The arrays as a mesh, in their vertex order; throws glossa::Error naming `name` if a face
// names a vertex that is not there, repeats one, or the faces do not make a manifold surface.
Mesh from_arrays(const MeshArrays& arrays, const std::string& name);

// Throws glossa::Error naming the file if it cannot be read as a triangle mesh.
Mesh read_mesh(const std::string& path);
// By extension (.off, .obj, .ply); written to a temporary name, then renamed.
void write_mesh(const std::string& path, const Mesh& mesh);

}  // namespace glossa::mesh
