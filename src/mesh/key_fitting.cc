// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/key_fitting.h"
#include "glossa/mesh/key_placement.h"

namespace glossa::mesh {
namespace {

std::array<std::array<double, 2>, 3> rest_xy(const KeyVertices& k) {
  return {{{k.position[0].x, k.position[0].y}, {k.position[1].x, k.position[1].y}, {k.position[2].x, k.position[2].y}}};
}

}  // namespace

FittedKeys fit_keys_to_sensors(const Mesh& mesh, const KeyVertices& start, const std::array<double, 6>& sensors, double band) {
  FittedKeys f{start, estimate_registration(sensors, rest_xy(start)), 1};
  const double scale = f.registration.scale;
  // Each round moves keys only to lower the summed squared misfit (nearest vertex, then the
  // best rigid fit to those), so it ends; the cap guards against a tie that flips back and forth.
  for (; f.rounds < 50; ++f.rounds) {
    std::array<Vec3, 3> targets{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto xy = f.registration.apply(sensors[2 * k], sensors[2 * k + 1]);
      targets[k] = {xy[0], xy[1], 0.0};
    }
    const KeyVertices moved = keys_from_landmarks(mesh, targets, band);
    if (moved.index == f.keys.index) break;
    f.keys = moved;
    f.registration = estimate_registration(sensors, rest_xy(f.keys), scale);
  }
  return f;
}

}  // namespace glossa::mesh
