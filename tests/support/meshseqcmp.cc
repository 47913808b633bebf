// SPDX-License-Identifier: GPL-3.0-or-later
// meshseqcmp — do two resolutions of one tongue deform alike? (test helper, not installed)
//
//   meshseqcmp COARSE FINE COARSE_VERTICES FINE_VERTICES
// Each vertex of the coarse rest mesh is located on the fine rest surface (closest point,
// barycentric in its face); in every frame of the two tdeform --raw streams it is compared with
// that point of the deformed fine surface. Prints the frames, the mean and the largest distance
// (mm) over all vertices and frames, and the frame of the largest.
#include <cmath>
#include <cstdio>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include "cli/cli.h"
#include "glossa/io/raw_float.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/error.h"

using namespace glossa;
using namespace glossa::mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv) {
  std::string coarse_path, fine_path, coarse_verts, fine_verts;
  CLI::App app{"compare the deformation of two resolutions of a mesh", "meshseqcmp"};
  app.add_option("COARSE", coarse_path)->required();
  app.add_option("FINE", fine_path)->required();
  app.add_option("COARSE_VERTICES", coarse_verts)->required();
  app.add_option("FINE_VERTICES", fine_verts)->required();
  return cli::run(app, argc, argv, [&]() -> int {
    const Mesh coarse = read_mesh(coarse_path), fine = read_mesh(fine_path);
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
    Tree tree;
    PMP::build_AABB_tree(fine, tree);
    struct Site {
      std::array<int, 3> corner;
      std::array<double, 3> weight;
    };
    std::vector<Site> sites;
    for (auto v : coarse.vertices()) {
      const auto loc = PMP::locate_with_AABB_tree(coarse.point(v), tree, fine);
      // locate's coordinates are of source(h), target(h), target(next(h)), h the face's halfedge
      const auto h = fine.halfedge(loc.first);
      const Mesh::Vertex_index corner[3] = {fine.source(h), fine.target(h), fine.target(fine.next(h))};
      Site s;
      for (int c = 0; c < 3; ++c) {
        s.corner[c] = static_cast<int>(corner[c].idx());
        s.weight[c] = loc.second[c];
      }
      sites.push_back(s);
    }
    const int nc = static_cast<int>(coarse.number_of_vertices()), nf = static_cast<int>(fine.number_of_vertices());
    io::RawFrameReader rc(coarse_verts, 3 * nc), rf(fine_verts, 3 * nf);
    std::vector<float> a(static_cast<std::size_t>(3 * nc)), b(static_cast<std::size_t>(3 * nf));
    double sum = 0, worst = 0;
    long frames = 0, worst_frame = 0;
    while (rc.next(a.data())) {
      if (!rf.next(b.data())) throw Error(fine_verts, "", "fewer frames than " + coarse_verts);
      for (int i = 0; i < nc; ++i) {
        double d2 = 0;
        for (int r = 0; r < 3; ++r) {
          double at = 0;
          for (int c = 0; c < 3; ++c) at += sites[i].weight[c] * b[3 * sites[i].corner[c] + r];
          d2 += (at - a[3 * i + r]) * (at - a[3 * i + r]);
        }
        const double d = std::sqrt(d2);
        sum += d;
        if (d > worst) {
          worst = d;
          worst_frame = frames;
        }
      }
      ++frames;
    }
    std::printf("%ld frames: mean %.3f mm, max %.3f mm (frame %ld)\n", frames, frames ? sum / (frames * nc) : 0.0, worst, worst_frame);
    return 0;
  });
}
