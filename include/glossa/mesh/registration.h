// SPDX-License-Identifier: GPL-3.0-or-later
// From EMA coordinates to mesh coordinates: a similarity transform in the midsagittal plane,
// p' = s R(theta) p + t, estimated (least squares, Umeyama) so that three reference sensor
// positions land on the key vertices' rest positions, or given explicitly.
//
// File form: one line "scale angle_degrees tx ty" ('#' comments allowed).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace glossa::mesh {

struct Registration {
  double scale = 1, angle = 0, tx = 0, ty = 0;  // angle in radians
  std::array<double, 2> apply(double x, double y) const;
};

// sensors: T1x T1y T2x T2y T3x T3y; keys: the rest (x, y) of T1 T2 T3. With `scale`, only the
// angle and the shift are estimated (the least-squares angle does not depend on the scale).
Registration estimate_registration(const std::array<double, 6>& sensors, const std::array<std::array<double, 2>, 3>& keys,
                                   std::optional<double> scale = std::nullopt);
Registration read_registration(const std::string& path);
void write_registration(const std::string& path, const Registration& r);

}  // namespace glossa::mesh
