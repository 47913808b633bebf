// SPDX-License-Identifier: GPL-3.0-or-later
// The same deformation computed the plain way, to check the fast path against: every frame
// from scratch, u* by Eigen's solve of the normal equations, and each Newton step's
// D = H^-1 G(u) by a solve at the current shape, with the lambda that puts the volume on V0
// along it, until no vertex moves by more than 1e-12 mm. No extrapolation from earlier
// frames, no kept directions, no linearised steps, volume and gradient summed face by face.
#pragma once

#include <array>
#include <vector>

#include "glossa/mesh/deformation.h"
#include "linear_deformation.h"

namespace glossa::mesh {

// The shape array for the key targets X, the volume held at V0 if `preserve_volume`.
Rows plain_deformation(const LinearDeformation& linear, const std::vector<std::array<int, 3>>& faces, const Eigen::Matrix3d& X, double V0,
                       bool preserve_volume, FrameReport& rep);

}  // namespace glossa::mesh
