// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/surface_mesh.h"

#include <sys/stat.h>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "glossa/mesh/polygon_soup.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::mesh {

MeshArrays to_arrays(const Mesh& m) {
  MeshArrays a;
  for (auto v : m.vertices()) a.vertices.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  for (auto f : m.faces()) {
    std::array<int, 3> t{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (i < 3) t[i++] = static_cast<int>(v.idx());
    a.faces.push_back(t);
  }
  return a;
}

namespace {

using Faces = std::vector<std::vector<std::size_t>>;

// What CGAL's mesh builders take on trust: faces, finite coordinates, triangles, vertex
// numbers in range and no vertex twice in a face. Then the mesh; orient: a soup that is not an
// oriented manifold is oriented by CGAL (duplicating vertices where it must), as its own reader
// does, else refused.
Mesh mesh_of_soup(std::vector<Point>& points, Faces& faces, const std::string& name, bool orient) {
  if (faces.empty()) throw Error(name, "", "no faces");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
      throw Error(name, "vertex " + std::to_string(i), "has a coordinate that is not a finite number");
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].size() != 3) throw Error(name, "face " + std::to_string(f), "is not a triangle");
    for (std::size_t v : faces[f])
      if (v >= points.size())
        throw Error(name, "face " + std::to_string(f), "names vertex " + std::to_string(v) + " of " + std::to_string(points.size()));
    if (faces[f][0] == faces[f][1] || faces[f][1] == faces[f][2] || faces[f][0] == faces[f][2])
      throw Error(name, "face " + std::to_string(f), "repeats a vertex");
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) {
    if (!orient) throw Error(name, "", "the faces do not make an oriented manifold surface");
    PMP::orient_polygon_soup(points, faces);
    if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) throw Error(name, "", "the faces do not make a manifold surface");
  }
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, faces, m);
  if (m.number_of_faces() == 0 || !m.is_valid(false)) throw Error(name, "", "the faces do not make a manifold surface");
  return m;
}

}  // namespace

// The file is read as a polygon soup (polygon_soup.h) and checked before a mesh is built from
// it; a soup that is already an oriented manifold keeps the file's vertex order.
Mesh read_mesh(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply") throw Error(path, "", "mesh files are .off, .obj or .ply");
  if (!std::filesystem::exists(path)) throw Error(path, "", "cannot open: no such file");
  std::vector<Point> points;
  Faces faces;
  {
    const std::string bytes = read_file(path);
    PolygonSoup soup = ext == "off" ? parse_off(bytes, path) : ext == "obj" ? parse_obj(bytes, path) : parse_ply(bytes, path);
    for (const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
    faces = std::move(soup.faces);
  }
  return mesh_of_soup(points, faces, path, true);
}

Mesh from_arrays(const MeshArrays& a, const std::string& name) {
  std::vector<Point> points;
  for (const auto& p : a.vertices) points.emplace_back(p[0], p[1], p[2]);
  Faces faces;
  for (std::size_t f = 0; f < a.faces.size(); ++f) {
    for (int v : a.faces[f])
      if (v < 0)
        throw Error(name, "face " + std::to_string(f), "names vertex " + std::to_string(v) + " of " + std::to_string(points.size()));
    faces.push_back(
        {static_cast<std::size_t>(a.faces[f][0]), static_cast<std::size_t>(a.faces[f][1]), static_cast<std::size_t>(a.faces[f][2])});
  }
  return mesh_of_soup(points, faces, name, false);
}

void write_mesh(const std::string& path, const Mesh& mesh) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply") throw Error(path, "", "mesh files are .off, .obj or .ply");
  // A device or FIFO (/dev/null) is written in place: a rename over it would replace it.
  if (struct stat st{}; ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    if (!CGAL::IO::write_polygon_mesh(path, mesh, CGAL::parameters::stream_precision(10))) throw Error(path, "", "cannot write the mesh");
    return;
  }
  std::filesystem::path target(path);
  std::string tmp = (target.parent_path() / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "." + ext)).string();
  if (target.parent_path().empty()) tmp = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "." + ext;
  if (!CGAL::IO::write_polygon_mesh(tmp, mesh, CGAL::parameters::stream_precision(10))) {
    std::remove(tmp.c_str());
    throw Error(path, "", "cannot write the mesh");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path, "", "cannot rename the mesh into place");
  }
}

}  // namespace glossa::mesh
