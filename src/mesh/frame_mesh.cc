// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/frame_mesh.h"

#include <cstdio>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>

#include "glossa/util/error.h"

namespace glossa::mesh {

namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OpenTriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

struct FrameMesh::Impl {
  int levels = 0;
  double tension = 1;
  // Per level, each new vertex and the two ends of the edge it splits (the connectivity alone
  // decides them; OpenMesh numbers the new vertices after the old).
  std::vector<std::vector<std::array<int, 3>>> splits;
  std::size_t coarse_vertices = 0;
  OpenTriMesh coarse;  // the connectivity, with the last frame's positions
  std::size_t fine_vertices = 0;
  std::vector<std::array<int, 3>> faces;  // of the output mesh

  // The output mesh for the coarse positions now in `coarse`.
  OpenTriMesh build() {
    OpenTriMesh m = coarse;
    for (int level = 0; level < levels; ++level) {
      const int before = static_cast<int>(m.n_vertices());
      OpenMesh::Subdivider::Uniform::ModifiedButterflyT<OpenTriMesh> butterfly;
      butterfly.attach(m);
      butterfly(1);
      butterfly.detach();
      if (splits.size() <= static_cast<std::size_t>(level)) splits.push_back(edge_ends(m, before));
      for (const auto& [v, a, b] : splits[level]) {
        const OpenTriMesh::VertexHandle h(v);
        const OpenTriMesh::Point mid = 0.5 * (m.point(OpenTriMesh::VertexHandle(a)) + m.point(OpenTriMesh::VertexHandle(b)));
        m.set_point(h, mid + tension * (m.point(h) - mid));
      }
    }
    return m;
  }

  // The new vertices of a level (numbers from `before` on) and the ends of their edges: their
  // two neighbours from before the level.
  static std::vector<std::array<int, 3>> edge_ends(const OpenTriMesh& m, int before) {
    std::vector<std::array<int, 3>> out;
    for (int v = before; v < static_cast<int>(m.n_vertices()); ++v) {
      std::array<int, 3> s{v, -1, -1};
      int k = 1;
      for (const auto w : m.vv_range(OpenTriMesh::VertexHandle(v)))
        if (w.idx() < before) {
          if (k > 2) throw Error("subdivision: a new vertex next to more than two old ones");
          s[k++] = w.idx();
        }
      if (k != 3) throw Error("subdivision: a new vertex not on an old edge");
      out.push_back(s);
    }
    return out;
  }
};

FrameMesh::FrameMesh(std::size_t vertices, const std::vector<std::array<int, 3>>& faces, int subdivisions, double tension)
    : impl_(std::make_unique<Impl>()) {
  if (subdivisions < 0 || subdivisions > 4) throw Error("subdivision levels are 0 to 4, not " + std::to_string(subdivisions));
  if (!(tension >= 0 && tension <= 1)) throw Error("the subdivision's tension is 0 to 1, not " + std::to_string(tension));
  Impl& m = *impl_;
  m.levels = subdivisions;
  m.tension = tension;
  m.coarse_vertices = vertices;
  std::vector<OpenTriMesh::VertexHandle> vh;
  for (std::size_t v = 0; v < vertices; ++v) vh.push_back(m.coarse.add_vertex(OpenTriMesh::Point(0, 0, 0)));
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto& t = faces[i];
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= vertices) throw Error("face " + std::to_string(i) + " names a vertex out of range");
    if (!m.coarse.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid())
      throw Error("face " + std::to_string(i) + " makes the mesh non-manifold: OpenMesh cannot subdivide it");
  }
  // The output connectivity, once: subdivision depends on it alone.
  const OpenTriMesh out = m.build();
  m.fine_vertices = out.n_vertices();
  for (const auto f : out.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto v : out.fv_range(f)) t[k++] = v.idx();
    m.faces.push_back(t);
  }
}

FrameMesh::~FrameMesh() = default;
FrameMesh::FrameMesh(FrameMesh&&) noexcept = default;

int FrameMesh::subdivisions() const { return impl_->levels; }
std::size_t FrameMesh::vertices() const { return impl_->fine_vertices; }
const std::vector<std::array<int, 3>>& FrameMesh::faces() const { return impl_->faces; }

void FrameMesh::shape(const std::vector<std::array<double, 3>>& coarse, std::vector<std::array<double, 3>>& vertices,
                      std::vector<std::array<double, 3>>* normals) {
  Impl& m = *impl_;
  if (coarse.size() != m.coarse_vertices)
    throw Error("a frame of " + std::to_string(coarse.size()) + " vertices for a mesh of " + std::to_string(m.coarse_vertices));
  for (std::size_t v = 0; v < coarse.size(); ++v)
    m.coarse.set_point(OpenTriMesh::VertexHandle(static_cast<int>(v)), OpenTriMesh::Point(coarse[v][0], coarse[v][1], coarse[v][2]));
  OpenTriMesh out = m.build();
  vertices.resize(out.n_vertices());
  for (const auto v : out.vertices()) {
    const auto& p = out.point(v);
    vertices[v.idx()] = {p[0], p[1], p[2]};
  }
  if (!normals) return;
  out.request_face_normals();
  out.request_vertex_normals();
  out.update_normals();
  normals->resize(out.n_vertices());
  for (const auto v : out.vertices()) {
    const auto& n = out.normal(v);
    (*normals)[v.idx()] = {n[0], n[1], n[2]};
  }
}

std::string format_obj(const std::vector<std::array<double, 3>>& vertices, const std::vector<std::array<double, 3>>& normals,
                       const std::vector<std::array<int, 3>>& faces) {
  std::string text;
  text.reserve(vertices.size() * 80 + faces.size() * 40);
  char buf[128];
  for (const auto& p : vertices) {
    std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", p[0], p[1], p[2]);
    text += buf;
  }
  for (const auto& n : normals) {
    std::snprintf(buf, sizeof buf, "vn %.6f %.6f %.6f\n", n[0], n[1], n[2]);
    text += buf;
  }
  for (const auto& t : faces) {
    std::snprintf(buf, sizeof buf, "f %d//%d %d//%d %d//%d\n", t[0] + 1, t[0] + 1, t[1] + 1, t[1] + 1, t[2] + 1, t[2] + 1);
    text += buf;
  }
  return text;
}

}  // namespace glossa::mesh
