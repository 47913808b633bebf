// SPDX-License-Identifier: GPL-3.0-or-later
// mrcontour2mesh — the closed tongue mesh from MR contours (section 4.1 of the paper), with
// CGAL, and its three key vertices.
//
// In:  a contour stack (docs/formats/contours.md): one closed polygon per MR slice, mm, glossa
//      frame.
// Out: a closed, manifold, outward, self-intersection-free triangle mesh (OFF, OBJ or PLY by
//      extension) and a keys file (T1 T2 T3: vertex index and rest position).
//   Each contour is resampled to -n points (18, the paper's), neighbours are joined with the
//   least twist and the shorter diagonals, the ends are capped; CGAL's Polygon Mesh Processing
//   checks the result. --remesh L remeshes isotropically to edge length L (mm), keeping the
//   key vertices. Keys: --landmarks "x y z; x y z; x y z" (nearest upper-midsagittal vertex), or
//   by default along the upper midsagittal contour at --key-distances from the tip.
//
// Example:
//   mrcontour2mesh -n 18 tongue.contours tongue.off tongue.keys
#include <iostream>

#include "cli/cli.h"
#include "glossa/mesh/tongue_mesh.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;
using namespace glossa::mesh;

std::array<double, 3> three_numbers(const std::string& s, const char* what) {
  auto f = split_on(s, ',');
  if (f.size() != 3) throw CLI::ValidationError(what, "expected three comma-separated numbers");
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    auto v = parse_double(f[i]);
    if (!v) throw CLI::ValidationError(what, "expected a number, found '" + std::string(f[i]) + "'");
    out[i] = *v;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out, keys_out, landmarks, distances = "10,30,50";
  int points = 18;
  double remesh = 0, band = 3.0;
  bool echo = false;
  CLI::App app{
      "Closed tongue mesh and key vertices from MR contours (CGAL).\n"
      "Usage: mrcontour2mesh [options] CONTOURS MESH KEYS",
      "mrcontour2mesh"};
  app.add_option("CONTOURS", in, "contour stack")->required()->type_name("FILE");
  app.add_option("MESH", out, "mesh to write (.off, .obj, .ply)")->required()->type_name("FILE");
  app.add_option("KEYS", keys_out, "key vertices to write")->required()->type_name("FILE");
  app.add_option("-n,--points", points, "points per contour")->capture_default_str()->check(CLI::Range(3, 10000));
  app.add_option("--remesh", remesh, "isotropic remeshing to this edge length in mm (0 = none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--key-distances", distances, "T1,T2,T3 along the upper midline from the tip, mm")->capture_default_str();
  app.add_option("--landmarks", landmarks, "T1,T2,T3 positions instead: \"x y z; x y z; x y z\" in mm")->type_name("POINTS");
  app.add_option("--band", band, "half-width of the midsagittal band for key vertices, mm")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  app.add_flag("-A", echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (echo) cli::echo_command_line(argc, argv);
    TongueMeshOptions opt;
    opt.points = points;
    opt.key_distances = three_numbers(distances, "--key-distances");
    opt.band = band;
    opt.remesh = remesh;
    if (!landmarks.empty()) {
      auto pts = split_on(landmarks, ';');
      if (pts.size() != 3) throw CLI::ValidationError("--landmarks", "expected three points separated by ';'");
      std::array<Vec3, 3> marks{};
      for (int i = 0; i < 3; ++i) {
        auto c = split_blanks(pts[i]);
        auto x = c.size() == 3 ? parse_double(c[0]) : std::nullopt, y = c.size() == 3 ? parse_double(c[1]) : std::nullopt,
             z = c.size() == 3 ? parse_double(c[2]) : std::nullopt;
        if (!x || !y || !z) throw CLI::ValidationError("--landmarks", "each point is 'x y z'");
        marks[i] = {*x, *y, *z};
      }
      opt.landmarks = marks;
    }
    const ContourStack stack = read_contours(in);
    const TongueMesh t = build_tongue_mesh(stack, opt, in);
    const MeshReport& r = t.report;
    write_mesh(out, t.mesh);
    write_keys(keys_out, t.keys);
    const KeyVertices& keys = t.keys;
    std::fprintf(stderr, "mrcontour2mesh: %zu contours -> %zu vertices, %zu faces, volume %.1f mm^3, area %.1f mm^2; keys %zu %zu %zu\n",
                 stack.size(), r.vertices, r.faces, r.volume, r.area, keys.index[0], keys.index[1], keys.index[2]);
    return 0;
  });
}
