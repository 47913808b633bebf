// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <numbers>

#include "../test_util.h"
#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/key_fitting.h"
#include "glossa/mesh/key_placement.h"
#include "glossa/mesh/loft.h"
#include "glossa/mesh/registration.h"
#include "glossa/mesh/slicing.h"

namespace glossa::mesh {
namespace {

// A cylinder along x (radius 5, rings every 2 mm from x = 0 to 20), one ring point on the top
// midline (y = 5, z = 0) per ring: the candidates keys can move to.
Mesh cylinder_mesh() {
  ContourStack s;
  for (int k = 0; k <= 10; ++k) {
    Contour c;
    for (int i = 0; i < 64; ++i) {
      const double a = 2 * std::numbers::pi * i / 64;
      c.points.push_back({2.0 * k, 5 * std::cos(a), 5 * std::sin(a)});
    }
    s.contours.push_back(c);
  }
  s.first_apex = {Vec3{-2, 0, 0}};
  s.last_apex = {Vec3{22, 0, 0}};
  return loft_contours(s, 64, "cylinder");
}

TEST(Registration, FixedScaleKeepsTheLeastSquaresAngle) {
  const std::array<double, 6> p{0, 0, 10, 1, 20, -1};
  const std::array<std::array<double, 2>, 3> q{{{5, 5}, {-3, 12}, {-11, 20}}};
  const Registration free = estimate_registration(p, q);
  const Registration held = estimate_registration(p, q, 0.5);
  EXPECT_DOUBLE_EQ(held.scale, 0.5);
  EXPECT_NEAR(held.angle, free.angle, 1e-12);
  // the sensors' centroid lands on the keys' centroid either way
  const auto c = held.apply(10, 0);
  EXPECT_NEAR(c[0], (5 - 3 - 11) / 3.0, 1e-12);
  EXPECT_NEAR(c[1], (5 + 12 + 20) / 3.0, 1e-12);
}

TEST(KeyFitting, KeysMoveToThisSpeakersSensorSpacing) {
  const Mesh m = cylinder_mesh();
  // Keys on the top midline at x = 4, 10, 16; this speaker's sensors are spaced 4 and 10 mm.
  const KeyVertices start = keys_from_landmarks(m, {Vec3{4, 5, 0}, Vec3{10, 5, 0}, Vec3{16, 5, 0}}, 3.0);
  const std::array<double, 6> sensors{0, 0, 4, 0, 14, 0};
  const FittedKeys f = fit_keys_to_sensors(m, start, sensors, 3.0);
  // first registration: scale 84/104 about the centroids (6 -> 10): sensors at 5.15, 8.38,
  // 16.46 -> the ring tops at 6, 8, 16, where a refit with that scale leaves them
  EXPECT_NEAR(f.registration.scale, 84.0 / 104.0, 1e-12);
  const double want[3] = {6, 8, 16};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(f.keys.position[k].x, want[k], 1e-9) << "T" << k + 1;
    EXPECT_NEAR(f.keys.position[k].y, 5, 1e-9);
    EXPECT_NEAR(f.keys.position[k].z, 0, 1e-9);
    const auto xy = f.registration.apply(sensors[2 * k], sensors[2 * k + 1]);
    EXPECT_LT(std::hypot(xy[0] - f.keys.position[k].x, xy[1] - f.keys.position[k].y), 1.0);  // within half a ring
  }
  EXPECT_NE(f.keys.index[1], start.index[1]);
  EXPECT_EQ(f.rounds, 2);
}

TEST(KeyFitting, SensorsOnOneVertexAreRefused) {
  const Mesh m = cylinder_mesh();
  const KeyVertices start = keys_from_landmarks(m, {Vec3{4, 5, 0}, Vec3{10, 5, 0}, Vec3{16, 5, 0}}, 3.0);
  // T1 and T2 at one place: both registered onto x = 7, one vertex
  EXPECT_THROW(fit_keys_to_sensors(m, start, {5, 0, 5, 0, 20, 0}, 3.0), Error);
}

TEST(Slicing, EveryContourStartsOnTheUpperMidline) {
  // Ring points half a step off z = 0: the upper crossing lies inside an edge and is added.
  ContourStack s;
  for (int k = 0; k <= 10; ++k) {
    Contour c;
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * std::numbers::pi * (i + 0.5) / 16;
      c.points.push_back({2.0 * k, 5 * std::cos(a) + 1, 3 * std::sin(a)});
    }
    s.contours.push_back(c);
  }
  s.first_apex = {Vec3{-2, 1, 0}};
  s.last_apex = {Vec3{22, 1, 0}};
  SliceOptions o;
  o.slices = 6;
  o.points = 12;
  const ContourStack out = slice_mesh(loft_contours(s, 16, "oval"), o);
  ASSERT_EQ(out.contours.size(), 6u);
  for (std::size_t k = 0; k < out.contours.size(); ++k) {
    const Contour& c = out.contours[k];
    ASSERT_EQ(c.points.size(), 12u);
    EXPECT_NEAR(c.points[0].z, 0, 1e-12);
    EXPECT_GT(c.points[0].y, 1.0);  // above the axis: the upper crossing
    // between the cones the upper crossing of the 16-gon's edge (the lower one is at y = -3.9)
    if (k > 0 && k + 1 < out.contours.size()) {
      EXPECT_NEAR(c.points[0].y, 1 + 5 * std::cos(std::numbers::pi / 16), 1e-9);
    }
  }
}

}  // namespace
}  // namespace glossa::mesh
