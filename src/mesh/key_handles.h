// SPDX-License-Identifier: GPL-3.0-or-later
// The vertices each key carries (eq. 12, widened): the key vertex itself, and with a handle
// radius r > 0 the patch of surface within geodesic distance r of it — the vertices nearest the
// key along the surface (CGAL's heat method, on the intrinsic Delaunay triangulation), taken in
// order of distance for as long as their lumped areas (a third of each face around a vertex)
// come closer to the disk's area, pi r^2. So the patch is the same piece of tongue on a coarse
// mesh and a fine one (its area to about half a vertex's share). The paper's model translates
// it rigidly with its key; the smooth one stiffens it in bending (bending_rows.h).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace glossa::mesh {

struct Handle {
  std::size_t vertex;
  int key;                 // 0, 1, 2: T1, T2, T3
  Eigen::Vector3d offset;  // rest position minus the key's rest position
};

// Each key's patch: its vertices, the key first. `area`: the vertices' lumped areas. Throws
// glossa::Error if two keys' patches would share a vertex.
std::array<std::vector<std::size_t>, 3> geodesic_patches(const std::vector<std::array<double, 3>>& rest,
                                                         const std::vector<std::array<int, 3>>& faces, const std::vector<double>& area,
                                                         const std::array<std::size_t, 3>& keys, double radius);

// The patches as rigidly translated handles.
std::vector<Handle> handles_of(const std::vector<std::array<double, 3>>& rest, const std::array<std::size_t, 3>& keys,
                               const std::array<std::vector<std::size_t>, 3>& patches);

// Vertex v's lumped area (a third of each face around it), mm^2.
std::vector<double> lumped_areas(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces);

}  // namespace glossa::mesh
