// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <CGAL/boost/graph/Euler_operations.h>

#include "../test_util.h"
#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/loft.h"
#include "glossa/mesh/mesh_check.h"

namespace glossa::mesh {
namespace {

// A stack of circles of radius r along x: lofted, a cylinder capped by two cones to the apexes.
ContourStack cylinder(int rings, int points, double r, double length) {
  ContourStack s;
  for (int k = 0; k < rings; ++k) {
    Contour c;
    const double x = length * k / (rings - 1);
    for (int i = 0; i < points; ++i) {
      const double a = 2 * std::numbers::pi * i / points;
      c.points.push_back({x, r * std::cos(a), r * std::sin(a)});
    }
    s.contours.push_back(c);
  }
  s.first_apex = {Vec3{-2, 0, 0}};
  s.last_apex = {Vec3{length + 2, 0, 0}};
  return s;
}

TEST(Loft, CylinderIsClosedOutwardAndHasTheRightVolume) {
  Mesh m = loft_contours(cylinder(11, 64, 5.0, 20.0), 64, "cyl");
  MeshReport r = check_closed_mesh(m, "cyl");
  // polygon area (64-gon) x length + two cones of height 2
  const double area = 0.5 * 64 * 25 * std::sin(2 * std::numbers::pi / 64);
  EXPECT_NEAR(r.volume, area * 20 + 2 * area * 2 / 3, 1e-6 * r.volume);
  EXPECT_EQ(r.vertices, 11u * 64 + 2);
}

// A root that ends in two lobes: the first end runs out to a ridge (lobe, notch, lobe).
TEST(Loft, RidgeCapIsClosedOutwardAndFree) {
  ContourStack s = cylinder(6, 24, 5.0, 10.0);
  s.first_apex = {Vec3{-2, -1, -3.5}, Vec3{-0.5, 0, 0}, Vec3{-2, -1, 3.5}};
  Mesh m = loft_contours(s, 24, "ridge");
  MeshReport r = check_closed_mesh(m, "ridge");  // closed, manifold, outward, no self intersection
  EXPECT_EQ(r.vertices, 6u * 24 + 3 + 1);
  const double area = 0.5 * 24 * 25 * std::sin(2 * std::numbers::pi / 24);
  EXPECT_GT(r.volume, area * 10 + area * 2 / 3);  // the far cone and more than nothing at the ridge
  ContourStack back = parse_contours(format_contours(s), "c");
  ASSERT_EQ(back.first_apex.size(), 3u);
  EXPECT_EQ(back.first_apex[2].z, 3.5);
  std::string many;
  for (int i = 0; i < 65; ++i) many += "apex 0 0 0\n";
  EXPECT_GLOSSA_ERROR(parse_contours(many + "contour\n0 0 0\n0 1 0\n1 0 0\n", "m"), "m: line 65: more than 64 apex points at one end");
}

TEST(Loft, SimplifyKeepsCorners) {
  // A square outline with 10 points per side: the best 4 points are its corners.
  std::vector<Vec3> sq;
  for (int i = 0; i < 40; ++i) {
    const double t = (i % 10) / 10.0;
    const int side = i / 10;
    const double x = side == 0 ? t : side == 1 ? 1 : side == 2 ? 1 - t : 0;
    const double y = side == 0 ? 0 : side == 1 ? t : side == 2 ? 1 : 1 - t;
    sq.push_back({0, x, y});
  }
  auto s = simplify_closed(sq, 4);
  ASSERT_EQ(s.size(), 4u);
  for (const Vec3& p : s) {
    EXPECT_TRUE(std::abs(p.y) < 1e-12 || std::abs(p.y - 1) < 1e-12);
    EXPECT_TRUE(std::abs(p.z) < 1e-12 || std::abs(p.z - 1) < 1e-12);
  }
  auto e = resample_closed(sq, 8);
  EXPECT_EQ(e.size(), 8u);
  EXPECT_NEAR(e[1].y, 0.5, 1e-12);  // half a side along
}

// Does the closed polygon in the x = 0 plane cross itself?
bool crosses_itself(const std::vector<Vec3>& p) {
  auto orient = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double d = (b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y);
    return (d > 0) - (d < 0);
  };
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const Vec3 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) return true;
    }
  return false;
}

// A random simple polygon in the x = 0 plane: random points in a random order, untangled by
// reversing the run between any two crossing edges (each reversal shortens the tour, so it
// ends). Far from star-shaped: it has deep, narrow notches.
std::vector<Vec3> random_simple_polygon(std::mt19937& gen, int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.push_back({0, static_cast<double>(gen() % 100000) / 1000.0, static_cast<double>(gen() % 100000) / 1000.0});
  auto orient = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double d = (b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y);
    return (d > 0) - (d < 0);
  };
  for (bool again = true; again;) {
    again = false;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 2; j < p.size(); ++j) {
        if (i == 0 && j == p.size() - 1) continue;
        const Vec3 &a = p[i], &b = p[i + 1], &c = p[j], &d = p[(j + 1) % p.size()];
        if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) {
          std::reverse(p.begin() + static_cast<long>(i) + 1, p.begin() + static_cast<long>(j) + 1);
          again = true;
        }
      }
  }
  return p;
}

TEST(Loft, SimplifyKeepsTheWorstSmallAndThePolygonSimple) {
  std::mt19937 gen(7);
  // Outline points' distance to the chord that stands for them (index order).
  auto worst_of = [](const std::vector<Vec3>& outline, const std::vector<std::size_t>& idx) {
    double worst = 0;
    for (std::size_t c = 0; c < idx.size(); ++c) {
      const std::size_t i = idx[c], j = c + 1 < idx.size() ? idx[c + 1] : outline.size();
      const Vec3 &a = outline[i], &b = outline[j % outline.size()];
      for (std::size_t m = i + 1; m < j; ++m) {
        const Vec3& q = outline[m];
        const double ly = b.y - a.y, lz = b.z - a.z, L = ly * ly + lz * lz;
        const double t = L > 0 ? std::clamp(((q.y - a.y) * ly + (q.z - a.z) * lz) / L, 0.0, 1.0) : 0.0;
        worst = std::max(worst, std::hypot(q.y - a.y - t * ly, q.z - a.z - t * lz));
      }
    }
    return worst;
  };
  int crossing_free = 0;
  for (int shape = 0; shape < 60; ++shape) {
    const auto outline = random_simple_polygon(gen, 40);
    ASSERT_FALSE(crosses_itself(outline));
    for (int n : {5, 8, 12}) {
      const auto s = simplify_closed(outline, n);
      ASSERT_EQ(s.size(), static_cast<std::size_t>(n));
      EXPECT_FALSE(crosses_itself(s)) << "shape " << shape << ", " << n << " points";
      std::vector<std::size_t> idx, even;
      for (const Vec3& q : s)
        idx.push_back(static_cast<std::size_t>(
            std::find_if(outline.begin(), outline.end(), [&](const Vec3& o) { return o.y == q.y && o.z == q.z; }) - outline.begin()));
      ASSERT_EQ(idx[0], 0u);  // the first point is kept
      for (int k = 0; k < n; ++k) even.push_back(static_cast<std::size_t>(k * 40 / n));
      std::vector<Vec3> even_points;
      for (std::size_t i : even) even_points.push_back(outline[i]);
      // Where even spacing gives a simple polygon too, the chosen one's worst is no larger.
      if (!crosses_itself(even_points)) {
        ++crossing_free;
        EXPECT_LE(worst_of(outline, idx), worst_of(outline, even) + 1e-12) << "shape " << shape << ", " << n << " points";
      }
    }
  }
  EXPECT_GT(crossing_free, 20);
}

TEST(Contours, FormatRoundTripsAndErrors) {
  ContourStack s = cylinder(3, 5, 1.0, 2.0);
  ContourStack back = parse_contours(format_contours(s), "c");
  ASSERT_EQ(back.size(), 3u);
  ASSERT_TRUE(back.first_apex.size() == 1 && back.last_apex.size() == 1);
  EXPECT_NEAR(back.contours[1].points[2].y, s.contours[1].points[2].y, 1e-6);
  EXPECT_GLOSSA_ERROR(parse_contours("0 0 0\n", "c"), "c: line 1: points before the first 'contour' line");
  EXPECT_GLOSSA_ERROR(parse_contours("contour\n0 0 0\n0 1\n", "c"), "c: line 3: expected 'x y z'");
  EXPECT_GLOSSA_ERROR(parse_contours("contour\n1 2 3\n1 2 4\n1 3 3\napex 0 0 0\ncontour\n", "c"),
                      "line 6: an apex line after the last contour");
}

TEST(Keys, RoundTripAndRange) {
  test::TempDir dir;
  KeyVertices k;
  k.index = {5, 7, 9};
  k.position = {Vec3{1, 2, 3}, Vec3{4, 5, 6}, Vec3{7, 8, 9}};
  write_keys(dir.file("k"), k);
  KeyVertices r = read_keys(dir.file("k"), 10);
  EXPECT_EQ(r.index, k.index);
  EXPECT_DOUBLE_EQ(r.position[2].z, 9);
  EXPECT_GLOSSA_ERROR(read_keys(dir.file("k"), 8), "vertex 9 is out of range (the mesh has 8)");
}

TEST(MeshCheck, OpenMeshIsRefused) {
  Mesh m = loft_contours(cylinder(4, 12, 2.0, 5.0), 12, "c");
  CGAL::Euler::remove_face(m.halfedge(*m.faces().begin()), m);
  m.collect_garbage();
  EXPECT_GLOSSA_ERROR(check_closed_mesh(m, "open"), "open: the mesh is open (3 border edges): its volume is undefined");
}

}  // namespace
}  // namespace glossa::mesh
