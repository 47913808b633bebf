// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/remesh.h"

#include <CGAL/Polygon_mesh_processing/remesh.h>

#include "glossa/util/error.h"

namespace glossa::mesh {

KeyVertices remesh_keeping_keys(Mesh& m, double edge, const KeyVertices& keys, int iterations) {
  if (!(edge > 0)) throw Error("remeshing needs a positive edge length");
  auto [fixed, created] = m.add_property_map<Mesh::Vertex_index, bool>("v:glossa_fixed", false);
  auto [tag, created2] = m.add_property_map<Mesh::Vertex_index, int>("v:glossa_key", -1);
  for (int i = 0; i < 3; ++i) {
    Mesh::Vertex_index v(static_cast<Mesh::size_type>(keys.index[i]));
    fixed[v] = true;
    tag[v] = i;
  }
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
      faces(m), edge, m, CGAL::parameters::number_of_iterations(static_cast<unsigned>(iterations)).vertex_is_constrained_map(fixed));
  m.collect_garbage();
  KeyVertices out = keys;
  int found = 0;
  // CGAL 5.5's tangential relaxation ignores the constrained-vertex map (it builds its own from
  // the edges' status), so a key may have slid by a fraction of an edge: put it back.
  for (auto v : m.vertices())
    if (tag[v] >= 0) {
      out.index[tag[v]] = v.idx();
      const auto& p = keys.position[tag[v]];
      m.point(v) = Point(p.x, p.y, p.z);
      ++found;
    }
  m.remove_property_map(fixed);
  m.remove_property_map(tag);
  if (found != 3) throw Error("remeshing lost a key vertex");
  return out;
}

}  // namespace glossa::mesh
