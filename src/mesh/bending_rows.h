// SPDX-License-Identifier: GPL-3.0-or-later
// The smooth mode's second energy term: the bending of the displacement field, as least-squares
// rows beside the paper's (eq. 15). Row i is  c_i (L u)_i  with L the cotangent Laplacian and
// c_i = l / sqrt(a M_i) (M_i: vertex i's lumped area, a: the mean face area), so the rows'
// squared sum is (l^2 / a) * the integral of |Laplacian of u|^2 over the surface. The paper's
// term, one per face, is about (1 / a) * the integral of |grad u|^2; the ratio is l^2 whatever the
// mesh, so the smoothing length l (mm) means the same on coarse and fine meshes. With it, a
// single pulled vertex no longer concentrates the strain in its one-ring: the operator
// l^2 Laplacian^2 - Laplacian has a bounded Green's function in two dimensions, the Laplacian
// alone a logarithmic one.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Sparse>

namespace glossa::mesh {

// How much stiffer in bending a key's patch is than the rest of the tongue in the smooth model,
// as a glued coil stiffens the surface under it. Stiffer patches turn the faces around them
// further: with 100 instead, the real motion exaggerated 1.3x (scripts/fold-study.sh
// --exaggerate 1.3) folded 30 frames on the default tongue, where 2 folds none.
inline constexpr double kPlateStiffness = 2;

// Appends rows first_row .. first_row + N - 1 (one per vertex, for x, y and z alike); vertex i's
// row weighs stiffness[i] times as much (1 but under a key's patch). lumped: the vertices'
// lumped areas (key_handles.h).
void append_bending_rows(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                         const std::vector<double>& lumped, double bending_length, const std::vector<double>& stiffness, int first_row,
                         std::vector<Eigen::Triplet<double>>& rows);

}  // namespace glossa::mesh
