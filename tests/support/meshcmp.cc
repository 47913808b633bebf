// SPDX-License-Identifier: GPL-3.0-or-later
// meshcmp — how far apart are two closed meshes? (test helper, not installed)
//
// Prints the symmetric Hausdorff distance, the symmetric mean surface distance (both from
// dense samples of each surface against the other, CGAL PMP), and the volume ratio B/A.
// With --scale-b, B's coordinates are multiplied first (1000: metres to mm), --axes-b as in
// mesh2contours. The samples lie on a fixed grid on each face: the same meshes give the same
// figures. --where adds where each direction's largest distance is (a point of A or B).
// Exit 1 if a tolerance given is exceeded.
//   meshcmp --hausdorff 1.5 --mean 0.3 --volume 0.02 rebuilt.off original.obj
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "cli/cli.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/text.h"

using namespace glossa;
using namespace glossa::mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv) {
  std::string a_path, b_path, axes = "x,y,z";
  double scale = 1, h_tol = -1, m_tol = -1, v_tol = -1;
  bool where = false;
  CLI::App app{"compare two meshes", "meshcmp"};
  app.add_option("A", a_path)->required();
  app.add_option("B", b_path)->required();
  app.add_option("--scale-b", scale);
  app.add_option("--axes-b", axes);
  app.add_option("--hausdorff", h_tol);
  app.add_option("--mean", m_tol);
  app.add_option("--volume", v_tol, "relative volume difference");
  app.add_flag("--where", where, "print where the largest distances are");
  return cli::run(app, argc, argv, [&] {
    Mesh a = read_mesh(a_path), b = read_mesh(b_path);
    auto f = split_on(axes, ',');
    for (auto v : b.vertices()) {
      const Point& p = b.point(v);
      const double src[3] = {p.x(), p.y(), p.z()};
      double t[3];
      for (int i = 0; i < 3; ++i) {
        std::string s(f[i]);
        double sign = 1;
        if (s[0] == '-' || s[0] == '+') {
          sign = s[0] == '-' ? -1 : 1;
          s.erase(0, 1);
        }
        t[i] = scale * sign * src[s[0] - 'x'];
      }
      b.point(v) = Point(t[0], t[1], t[2]);
    }
    using Prim = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Prim>>;
    auto one_way = [](const Mesh& from, const Mesh& to, double& hmax, double& mean, Point& at) {
      std::vector<Point> samples;
      // Every face on a barycentric grid of spacing <= 0.25 mm (its edges and corners
      // included): deterministic, unlike CGAL 5.5's sampler, whose edge samples ignore the
      // seed and moved the figures by 0.02 mm from run to run.
      for (auto face : from.faces()) {
        auto h = from.halfedge(face);
        const Point p = from.point(from.source(h)), q = from.point(from.target(h)), r = from.point(from.target(from.next(h)));
        const double longest =
            std::sqrt(std::max({CGAL::squared_distance(p, q), CGAL::squared_distance(q, r), CGAL::squared_distance(r, p)}));
        const int k = std::max(1, static_cast<int>(std::ceil(longest / 0.25)));
        for (int i = 0; i <= k; ++i)
          for (int j = 0; i + j <= k; ++j) {
            const double u = static_cast<double>(i) / k, v = static_cast<double>(j) / k;
            samples.push_back(p + (q - p) * u + (r - p) * v);
          }
      }
      Tree tree(faces(to).first, faces(to).second, to);
      tree.accelerate_distance_queries();
      double sum = 0;
      hmax = 0;
      for (const Point& p : samples) {
        const double d = std::sqrt(tree.squared_distance(p));
        sum += d;
        if (d > hmax) {
          hmax = d;
          at = p;
        }
      }
      mean = sum / static_cast<double>(samples.size());
    };
    double h1, m1, h2, m2;
    Point at1, at2;
    one_way(a, b, h1, m1, at1);
    one_way(b, a, h2, m2, at2);
    const double h = std::max(h1, h2), mean = 0.5 * (m1 + m2);
    const double va = PMP::volume(a), vb = PMP::volume(b), dv = std::abs(va - vb) / vb;
    std::printf("hausdorff %.4f mm, mean %.4f mm, volume %.1f vs %.1f mm^3 (%.2f%%)\n", h, mean, va, vb, 100 * dv);
    if (where)
      std::printf("largest A to B %.4f mm at A's (%.2f, %.2f, %.2f); B to A %.4f mm at B's (%.2f, %.2f, %.2f)\n", h1, at1.x(), at1.y(),
                  at1.z(), h2, at2.x(), at2.y(), at2.z());
    const bool ok = (h_tol < 0 || h <= h_tol) && (m_tol < 0 || mean <= m_tol) && (v_tol < 0 || dv <= v_tol);
    return ok ? 0 : 1;
  });
}
