// SPDX-License-Identifier: GPL-3.0-or-later
// Keys where this speaker's sensors were (tdeform --fit-keys): the paper's key vertices are in
// one-to-one correspondence with the EMA sensors, but a mesh's keys come from default arc
// distances (or another speaker's landmarks), and sensor spacing differs between speakers.
//
// From the mesh's keys and the reference sensor positions: register the sensors onto the keys
// (midsagittal similarity), move each key to the upper-midsagittal vertex nearest its
// registered sensor, register again with the scale held at the first estimate's (so the fit
// cannot shrink or grow the tongue to suit itself), and repeat until the keys stay put.
#pragma once

#include <array>

#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/registration.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

struct FittedKeys {
  KeyVertices keys;
  Registration registration;  // the sensors onto the fitted keys
  int rounds = 0;             // registrations made until the keys stayed put
};

// sensors: T1x T1y T2x T2y T3x T3y (EMA mm); band: the midsagittal half-width (mm) for key
// vertices. Throws glossa::Error when two sensors snap to one vertex.
FittedKeys fit_keys_to_sensors(const Mesh& mesh, const KeyVertices& start, const std::array<double, 6>& sensors, double band);

}  // namespace glossa::mesh
