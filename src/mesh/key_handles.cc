// SPDX-License-Identifier: GPL-3.0-or-later
#define CGAL_EIGEN3_ENABLED  // the heat method's solver
#include "key_handles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <Eigen/Geometry>

#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

std::vector<double> lumped_areas(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces) {
  std::vector<double> area(rest.size(), 0.0);
  for (const auto& t : faces) {
    const Eigen::Vector3d a(rest[t[0]].data()), b(rest[t[1]].data()), c(rest[t[2]].data());
    const double third = (b - a).cross(c - a).norm() / 6;
    for (int s : t) area[s] += third;
  }
  return area;
}

std::array<std::vector<std::size_t>, 3> geodesic_patches(const std::vector<std::array<double, 3>>& rest,
                                                         const std::vector<std::array<int, 3>>& faces, const std::vector<double>& area,
                                                         const std::array<std::size_t, 3>& keys, double radius) {
  std::array<std::vector<std::size_t>, 3> patches;
  if (!(radius > 0)) {
    for (int k = 0; k < 3; ++k) patches[k] = {keys[k]};
    return patches;
  }
  Mesh m;
  for (const auto& p : rest) m.add_vertex(Point(p[0], p[1], p[2]));
  for (const auto& t : faces)
    if (m.add_face(Mesh::Vertex_index(static_cast<Mesh::size_type>(t[0])), Mesh::Vertex_index(static_cast<Mesh::size_type>(t[1])),
                   Mesh::Vertex_index(static_cast<Mesh::size_type>(t[2]))) == Mesh::null_face())
      throw Error("the handle patches need a manifold surface");
  const double disk = M_PI * radius * radius;
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> heat(m);
  auto distance = m.add_property_map<Mesh::Vertex_index, double>("v:glossa_geodesic", 0.0).first;
  std::vector<int> owner(rest.size(), -1);
  std::vector<std::size_t> order(rest.size());
  for (int k = 0; k < 3; ++k) {
    heat.clear_sources();
    heat.add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(keys[k])));
    heat.estimate_geodesic_distances(distance);
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto d = [&](std::size_t v) {  // the key first; a part of the surface the heat never reached last
      const double g = distance[Mesh::Vertex_index(static_cast<Mesh::size_type>(v))];
      return v == keys[k] ? -1.0 : std::isfinite(g) ? g : std::numeric_limits<double>::infinity();
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d(a) < d(b) || (d(a) == d(b) && a < b); });
    double covered = 0;
    for (std::size_t v : order) {
      // the key always; then a vertex only if its share brings the patch closer to the disk
      if (v != keys[k] && !(std::abs(covered + area[v] - disk) < std::abs(covered - disk))) break;
      if (owner[v] >= 0)
        throw Error("the handles of T" + std::to_string(owner[v] + 1) + " and T" + std::to_string(k + 1) + " overlap (handle radius " +
                    std::to_string(radius) + " mm): make it smaller");
      owner[v] = k;
      covered += area[v];
      patches[k].push_back(v);
    }
  }
  return patches;
}

std::vector<Handle> handles_of(const std::vector<std::array<double, 3>>& rest, const std::array<std::size_t, 3>& keys,
                               const std::array<std::vector<std::size_t>, 3>& patches) {
  std::vector<Handle> handles;
  for (int k = 0; k < 3; ++k)
    for (std::size_t v : patches[k]) handles.push_back({v, k, Eigen::Vector3d(rest[v].data()) - Eigen::Vector3d(rest[keys[k]].data())});
  return handles;
}

}  // namespace glossa::mesh
