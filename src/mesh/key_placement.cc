// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/key_placement.h"

#include <cmath>
#include <limits>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_slicer.h>

#include "glossa/util/error.h"

namespace glossa::mesh {
namespace {

// Vertices on the upper midsagittal surface: near z = 0, normal pointing up.
std::vector<Mesh::Vertex_index> upper_midline(const Mesh& m, double band) {
  std::vector<Mesh::Vertex_index> out;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    if (std::abs(p.z()) > band) continue;
    const auto n = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m);
    if (n.y() > 0.3) out.push_back(v);
  }
  if (out.empty()) throw Error("no vertices on the upper midsagittal surface (|z| <= " + std::to_string(band) + " mm, facing up)");
  return out;
}

KeyVertices snap(const Mesh& m, const std::array<Vec3, 3>& targets, double band) {
  const auto cand = upper_midline(m, band);
  KeyVertices k;
  for (int i = 0; i < 3; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (auto v : cand) {
      const auto& p = m.point(v);
      const double d = std::pow(p.x() - targets[i].x, 2) + std::pow(p.y() - targets[i].y, 2) + std::pow(p.z() - targets[i].z, 2);
      if (d < best) {
        best = d;
        k.index[i] = v.idx();
        k.position[i] = {p.x(), p.y(), p.z()};
      }
    }
  }
  if (k.index[0] == k.index[1] || k.index[1] == k.index[2] || k.index[0] == k.index[2])
    throw Error("two key vertices fell on the same mesh vertex: the mesh is too coarse for these positions");
  return k;
}

}  // namespace

KeyVertices keys_from_landmarks(const Mesh& m, const std::array<Vec3, 3>& landmarks, double band) { return snap(m, landmarks, band); }

KeyVertices keys_along_midline(const Mesh& m, const std::array<double, 3>& distances, double band) {
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(m);
  std::vector<std::vector<Point>> polylines;
  slicer(Kernel::Plane_3(0, 0, 1, 0), std::back_inserter(polylines));
  const std::vector<Point>* pl = nullptr;
  for (const auto& p : polylines)
    if (!pl || p.size() > pl->size()) pl = &p;
  if (!pl || pl->size() < 4) throw Error("the mesh has no midsagittal section (z = 0)");
  std::vector<Point> ring(pl->begin(), pl->end() - (pl->front() == pl->back() ? 1 : 0));
  const std::size_t N = ring.size();
  std::size_t tip = 0;
  for (std::size_t i = 1; i < N; ++i)
    if (ring[i].x() > ring[tip].x()) tip = i;
  // Walk both ways from the tip; the upper side is the one that is higher a few mm on.
  auto walk = [&](int dir, double s) {
    double left = s;
    std::size_t i = tip;
    for (std::size_t step = 0; step < N; ++step) {
      const std::size_t j = static_cast<std::size_t>((static_cast<long>(i) + dir + static_cast<long>(N)) % static_cast<long>(N));
      const double len = std::sqrt(CGAL::squared_distance(ring[i], ring[j]));
      if (len >= left) {
        const double f = len > 0 ? left / len : 0;
        return Vec3{ring[i].x() + f * (ring[j].x() - ring[i].x()), ring[i].y() + f * (ring[j].y() - ring[i].y()),
                    ring[i].z() + f * (ring[j].z() - ring[i].z())};
      }
      left -= len;
      i = j;
    }
    throw Error("the midsagittal contour is shorter than " + std::to_string(s) + " mm");
  };
  const int dir = walk(1, 5.0).y > walk(-1, 5.0).y ? 1 : -1;
  std::array<Vec3, 3> t{};
  for (int k = 0; k < 3; ++k) t[k] = walk(dir, distances[k]);
  return snap(m, t, band);
}

}  // namespace glossa::mesh
