// SPDX-License-Identifier: GPL-3.0-or-later
// A contour stack to the tongue model tdeform deforms: what mrcontour2mesh does. The stack is
// lofted (loft.h) and checked closed, manifold, outward and free of self-intersections (CGAL
// PMP); the three key vertices are picked (key_vertices.h): along the upper midsagittal contour
// at distances from the tip, or nearest to three landmarks; the mesh is optionally remeshed
// isotropically, keys kept.
//
//   mesh::TongueMesh t = mesh::build_tongue_mesh(mesh::read_contours("tongue.contours"), {}, "tongue.contours");
//   mesh::write_mesh("tongue.off", t.mesh);
//   mesh::write_keys("tongue.keys", t.keys);
#pragma once
#include <array>
#include <optional>
#include <string>

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/mesh_check.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

struct TongueMeshOptions {
  int points = 18;                                  // per contour (the paper's)
  std::array<double, 3> key_distances{10, 30, 50};  // T1 T2 T3 from the tip along the upper midline, mm
  std::optional<std::array<Vec3, 3>> landmarks;     // or the keys nearest these points
  double band = 3.0;                                // half-width of the midsagittal band, mm
  double remesh = 0;                                // isotropic edge length, mm (0: none)
};

struct TongueMesh {
  Mesh mesh;
  KeyVertices keys;
  MeshReport report;  // of the final mesh
};

// Throws glossa::Error naming `name` (the stack's file) and what failed.
TongueMesh build_tongue_mesh(const ContourStack& stack, const TongueMeshOptions& options, const std::string& name);

}  // namespace glossa::mesh
