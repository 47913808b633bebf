// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/volume_sums.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/loft.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {
namespace {

// The default tongue, its vertices jiggled (so no symmetry hides a wrong term), in the sums'
// layout: rows x y z x y, and one more double, set to `past_the_end` (read, never used).
constexpr std::size_t kS = kRowStride;
struct Rows5 {
  std::vector<std::array<int, 3>> faces;
  std::vector<double> x;
  std::size_t n() const { return x.size() / kS; }
};
Rows5 tongue(double past_the_end) {
  const MeshArrays a =
      to_arrays(loft_contours(read_contours(std::string(GLOSSA_SOURCE_DIR) + "/data/tongue/badin_tongue.contours"), 18, "tongue"));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jiggle(-0.3, 0.3);
  Rows5 r{a.faces, {}};
  for (const auto& v : a.vertices) {
    const double x = v[0] + jiggle(rng), y = v[1] + jiggle(rng), z = v[2] + jiggle(rng);
    r.x.insert(r.x.end(), {x, y, z, x, y});
  }
  r.x.push_back(past_the_end);
  return r;
}
// A direction (or any change of the rows) in the same layout.
void set_xyz(std::vector<double>& rows, std::size_t v, int c, double value) {
  rows[kS * v + static_cast<std::size_t>(c)] = value;
  if (c < 2) rows[kS * v + 3 + static_cast<std::size_t>(c)] = value;
}
double get(const std::vector<double>& rows, std::size_t v, int c) { return rows[kS * v + static_cast<std::size_t>(c)]; }

// (1/6) sum of a . (b x c), term by term in long double: the reference.
long double direct_volume(const Rows5& m, const std::vector<double>& x) {
  long double s = 0;
  for (const auto& t : m.faces) {
    const double *a = &x[kS * static_cast<std::size_t>(t[0])], *b = &x[kS * static_cast<std::size_t>(t[1])],
                 *c = &x[kS * static_cast<std::size_t>(t[2])];
    s += static_cast<long double>(a[0]) * (static_cast<long double>(b[1]) * c[2] - static_cast<long double>(b[2]) * c[1]) +
         static_cast<long double>(a[1]) * (static_cast<long double>(b[2]) * c[0] - static_cast<long double>(b[0]) * c[2]) +
         static_cast<long double>(a[2]) * (static_cast<long double>(b[0]) * c[1] - static_cast<long double>(b[1]) * c[0]);
  }
  return s / 6;
}

TEST(VolumeSums, VolumeIsTheSumOverFacesAndIgnoresTheFourthLane) {
  const Rows5 m = tongue(0.0), padded = tongue(1e300);
  const FaceLists f(m.faces);
  const double v = volume(f, m.x.data());
  EXPECT_NEAR(v, static_cast<double>(direct_volume(m, m.x)), 1e-12 * std::abs(v));
  EXPECT_GT(v, 1e4);  // mm^3: a tongue, outward faces
  EXPECT_EQ(volume(f, padded.x.data()), v);
}

TEST(VolumeSums, CubicIsTheVolumeAlongTheDirection) {
  const Rows5 m = tongue(0.0);
  const FaceLists f(m.faces);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<double> d(m.x.size(), 0.0);
  for (std::size_t i = 0; i < m.n(); ++i)
    for (int r = 0; r < 3; ++r) set_xyz(d, i, r, u(rng));
  double c[4];
  volume_cubic(f, m.x.data(), d.data(), c);
  for (double lam : {-1.5, -0.25, 0.0, 0.7, 3.0}) {
    std::vector<double> at = m.x;
    for (std::size_t i = 0; i < m.n(); ++i)
      for (int r = 0; r < 3; ++r) set_xyz(at, i, r, get(m.x, i, r) - lam * get(d, i, r));
    const double want = static_cast<double>(direct_volume(m, at));
    EXPECT_NEAR(c[0] + lam * (c[1] + lam * (c[2] + lam * c[3])), want, 1e-11 * std::abs(want)) << "lambda " << lam;
  }
}

TEST(VolumeSums, GradientIsTheVolumesDerivativeAtTheChosenRows) {
  const Rows5 m = tongue(0.0);
  // Rows: every third vertex, in reverse (any subset, any order).
  std::vector<int> vertex_of;
  for (int v = static_cast<int>(m.n()) - 1; v >= 0; v -= 3) vertex_of.push_back(v);
  std::vector<int> row_of(m.n(), -1);
  for (std::size_t r = 0; r < vertex_of.size(); ++r) row_of[vertex_of[r]] = static_cast<int>(r);
  std::vector<std::vector<std::array<int, 2>>> around(vertex_of.size());
  for (const auto& t : m.faces)
    for (int j = 0; j < 3; ++j)
      if (row_of[t[j]] >= 0) around[row_of[t[j]]].push_back({t[(j + 1) % 3], t[(j + 2) % 3]});
  const CornerRings rings(around);
  ASSERT_EQ(rings.rows(), vertex_of.size());
  std::vector<double> g[3];
  for (auto& c : g) c.assign(vertex_of.size(), 0.0);
  rings.gradient(m.x.data(), g[0].data(), g[1].data(), g[2].data());
  // V is linear in each single coordinate (a vertex appears once in each face's triple
  // product), so a difference quotient is exact up to rounding.
  const double h = 0.5;
  for (std::size_t r = 0; r < vertex_of.size(); r += 7)
    for (int c = 0; c < 3; ++c) {
      std::vector<double> up = m.x, down = m.x;
      const std::size_t v = static_cast<std::size_t>(vertex_of[r]);
      set_xyz(up, v, c, get(m.x, v, c) + h);
      set_xyz(down, v, c, get(m.x, v, c) - h);
      const double want = static_cast<double>((direct_volume(m, up) - direct_volume(m, down)) / (2 * h));
      EXPECT_NEAR(g[c][r], want, 1e-9 * (1 + std::abs(want))) << "row " << r << " coordinate " << c;
    }
}

}  // namespace
}  // namespace glossa::mesh
