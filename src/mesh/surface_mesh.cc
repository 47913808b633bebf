#include "glossa/mesh/surface_mesh.h"

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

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
      if (i < 3) t[static_cast<std::size_t>(i++)] = static_cast<int>(v.idx());
    a.faces.push_back(t);
  }
  return a;
}

Mesh read_mesh(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply") throw Error(path, "", "mesh files are .off, .obj or .ply");
  if (!std::filesystem::exists(path)) throw Error(path, "", "cannot open: no such file");
  Mesh m;
  if (!CGAL::IO::read_polygon_mesh(path, m) || m.number_of_faces() == 0)
    throw Error(path, "", "cannot read a polygon mesh from it");
  for (auto f : m.faces())
    if (m.degree(f) != 3) throw Error(path, "face " + std::to_string(f.idx()), "is not a triangle");
  return m;
}

void write_mesh(const std::string& path, const Mesh& mesh) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply") throw Error(path, "", "mesh files are .off, .obj or .ply");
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
