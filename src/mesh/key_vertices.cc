// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/key_vertices.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_slicer.h>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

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

void write_keys(const std::string& path, const KeyVertices& k) {
  std::string out = "# glossa key vertices: name, vertex index, rest position x y z (mm)\n";
  char buf[128];
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "T%d %zu %.6f %.6f %.6f\n", i + 1, k.index[i], k.position[i].x, k.position[i].y, k.position[i].z);
    out += buf;
  }
  write_file(path, out);
}

KeyVertices read_keys(const std::string& path, std::size_t vertices) {
  KeyVertices k;
  int seen = 0;
  io::TextLines lines = io::TextLines::read(path, io::kHashComments);
  while (lines.next()) {
    const auto& tok = lines.fields();
    if (tok.size() != 5 || tok[0].size() != 2 || tok[0][0] != 'T' || tok[0][1] < '1' || tok[0][1] > '3')
      lines.fail("expected 'T1|T2|T3 index x y z'");
    const int i = tok[0][1] - '1';
    const long long idx = lines.integer(1, "a vertex index");
    if (idx < 0) lines.fail("expected a vertex index, found '" + std::string(tok[1]) + "'");
    if (vertices > 0 && static_cast<std::size_t>(idx) >= vertices)
      lines.fail("vertex " + std::to_string(idx) + " is out of range (the mesh has " + std::to_string(vertices) + ")");
    k.position[i] = {lines.real(2, "a coordinate"), lines.real(3, "a coordinate"), lines.real(4, "a coordinate")};
    k.index[i] = static_cast<std::size_t>(idx);
    seen |= 1 << i;
  }
  if (seen != 7) throw Error(path, "", "expected the three keys T1, T2 and T3");
  return k;
}

}  // namespace glossa::mesh
