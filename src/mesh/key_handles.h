// SPDX-License-Identifier: GPL-3.0-or-later
// The vertices each key carries (eq. 12, widened): the key vertex itself, and with a handle
// radius r > 0 the vertices within r of it (mm, at rest) reachable from it along edges within
// r — a patch of the surface the size of a sensor coil, moving with the key without rotating.
// A single vertex pulled alone concentrates the strain in its one-ring, the more so the finer
// the mesh.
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

// Throws glossa::Error if two keys' patches would share a vertex.
std::vector<Handle> find_handles(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                                 const std::array<std::size_t, 3>& keys, double radius);

}  // namespace glossa::mesh
