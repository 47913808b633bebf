// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/mesh_check.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

#include "glossa/util/error.h"

namespace glossa::mesh {

MeshReport check_closed_mesh(const Mesh& m, const std::string& name) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (m.number_of_faces() == 0) throw Error(name, "", "the mesh has no faces");
  if (!CGAL::is_triangle_mesh(m)) throw Error(name, "", "the mesh has faces that are not triangles");
  if (!m.is_valid(false)) throw Error(name, "", "the mesh is not a valid manifold surface");
  if (!CGAL::is_closed(m)) {
    std::size_t border = 0;
    for (auto h : m.halfedges()) border += m.is_border(h);
    throw Error(name, "", "the mesh is open (" + std::to_string(border) + " border edges): its volume is undefined");
  }
  for (auto f : m.faces())
    if (PMP::is_degenerate_triangle_face(f, m)) throw Error(name, "face " + std::to_string(f.idx()), "is degenerate (no area)");
  if (PMP::does_self_intersect(m)) throw Error(name, "", "the mesh intersects itself");
  if (!PMP::is_outward_oriented(m)) throw Error(name, "", "the mesh's faces point inwards");
  MeshReport r;
  r.vertices = m.number_of_vertices();
  r.faces = m.number_of_faces();
  r.volume = PMP::volume(m);
  r.area = PMP::area(m);
  if (!(r.volume > 0)) throw Error(name, "", "the mesh encloses no volume");
  return r;
}

}  // namespace glossa::mesh
