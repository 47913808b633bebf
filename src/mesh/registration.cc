// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/registration.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

std::array<double, 2> Registration::apply(double x, double y) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return {scale * (c * x - s * y) + tx, scale * (s * x + c * y) + ty};
}

Registration estimate_registration(const std::array<double, 6>& p, const std::array<std::array<double, 2>, 3>& q,
                                   std::optional<double> scale) {
  double mpx = 0, mpy = 0, mqx = 0, mqy = 0;
  for (int k = 0; k < 3; ++k) {
    mpx += p[2 * k] / 3;
    mpy += p[2 * k + 1] / 3;
    mqx += q[k][0] / 3;
    mqy += q[k][1] / 3;
  }
  double a = 0, b = 0, var = 0;  // sum of dot and cross products of centred pairs
  for (int k = 0; k < 3; ++k) {
    const double px = p[2 * k] - mpx, py = p[2 * k + 1] - mpy;
    const double qx = q[k][0] - mqx, qy = q[k][1] - mqy;
    a += px * qx + py * qy;
    b += px * qy - py * qx;
    var += px * px + py * py;
  }
  if (!(var > 1e-12)) throw Error("the reference sensor positions coincide: no registration");
  Registration r;
  r.angle = std::atan2(b, a);
  r.scale = scale ? *scale : std::sqrt(a * a + b * b) / var;
  const auto m = r.apply(mpx, mpy);
  r.tx = mqx - m[0];
  r.ty = mqy - m[1];
  return r;
}

Registration read_registration(const std::string& path) {
  io::TextLines lines = io::TextLines::read(path, io::kHashComments);
  while (lines.next()) {
    if (lines.size() != 4) lines.fail("expected 'scale angle_degrees tx ty'");
    double v[4];
    for (int i = 0; i < 4; ++i) v[i] = lines.real(i);
    if (!(v[0] > 0)) lines.fail("scale must be positive");
    return {v[0], v[1] * std::numbers::pi / 180.0, v[2], v[3]};
  }
  throw Error(path, "", "no registration in the file");
}

void write_registration(const std::string& path, const Registration& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "# glossa registration, EMA (x, y) mm -> mesh: scale angle_degrees tx ty\n%.17g %.17g %.17g %.17g\n",
                r.scale, r.angle * 180.0 / std::numbers::pi, r.tx, r.ty);
  write_file(path, buf);
}

}  // namespace glossa::mesh
