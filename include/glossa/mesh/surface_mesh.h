// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh type of the mesh library (CGAL's Surface_mesh over an exact-predicates kernel) and
// its files: OFF, OBJ and PLY by extension. CGAL stays inside glossa_mesh.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace glossa::mesh {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// A triangle mesh as plain arrays, in the mesh's vertex order (the order of its file).
struct MeshArrays {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> faces;  // counter-clockwise seen from outside
};
MeshArrays to_arrays(const Mesh& mesh);

// Throws glossa::Error naming the file if it cannot be read as a triangle mesh.
Mesh read_mesh(const std::string& path);
// By extension (.off, .obj, .ply); written to a temporary name, then renamed.
void write_mesh(const std::string& path, const Mesh& mesh);

}  // namespace glossa::mesh
