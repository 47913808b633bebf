// SPDX-License-Identifier: GPL-3.0-or-later
// A triangle mesh as plain arrays, and its files (OFF, OBJ, PLY by extension): the mesh as the
// deformable tongue takes it, without CGAL in the way (surface_mesh.h is CGAL's mesh type).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace glossa::mesh {

// In the mesh's vertex order (the order of its file).
struct MeshArrays {
  std::vector<std::array<double, 3>> vertices;  // mm
  std::vector<std::array<int, 3>> faces;        // counter-clockwise seen from outside
};

// Throws glossa::Error naming the file if it cannot be read as a triangle mesh.
MeshArrays read_mesh_arrays(const std::string& path);
// Written to a temporary name, then renamed; throws glossa::Error as from_arrays does.
void write_mesh_arrays(const std::string& path, const MeshArrays& mesh);

struct MeshReport {
  std::size_t vertices = 0, faces = 0;
  double volume = 0, area = 0;  // mm^3, mm^2
};

// The checks every closed tongue mesh must pass (mesh_check.h); throws glossa::Error naming
// `name` and what failed.
MeshReport check_closed_mesh(const MeshArrays& mesh, const std::string& name);

}  // namespace glossa::mesh
