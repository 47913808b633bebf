// SPDX-License-Identifier: GPL-3.0-or-later
// The arrays' side of the mesh files and checks: through CGAL's mesh, which stays in here.
#include "glossa/mesh/mesh_arrays.h"

#include "glossa/mesh/mesh_check.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

MeshArrays read_mesh_arrays(const std::string& path) { return to_arrays(read_mesh(path)); }

void write_mesh_arrays(const std::string& path, const MeshArrays& mesh) { write_mesh(path, from_arrays(mesh, path)); }

MeshReport check_closed_mesh(const MeshArrays& mesh, const std::string& name) { return check_closed_mesh(from_arrays(mesh, name), name); }

}  // namespace glossa::mesh
