// SPDX-License-Identifier: GPL-3.0-or-later
// mesh2contours — slice a closed mesh into MR-like contours (CGAL's Polygon_mesh_slicer).
//
// In:  a closed triangle mesh (OFF, OBJ, PLY), optionally converted on the way: --scale
//      (e.g. 1000 for metres to mm) and --axes (which source axis, with sign, becomes glossa's
//      x, y, z: "-x,z,y" means x' = -x, y' = z, z' = y).
// Out: a contour stack (docs/formats/contours.md): --slices parallel planes across --axis (or
//      a fan of planes about it with --fan), --points points each.
//
// Example (the default tongue, from the Badin tongue in metres):
//   mesh2contours --scale 1000 --axes=-x,z,y --slices 40 badin_tongue.obj tongue.contours
#include <cmath>

#include "cli/cli.h"
#include "glossa/mesh/slicing.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;
using namespace glossa::mesh;

// "-x,z,y" -> for each target axis, the source axis index and sign.
std::array<std::pair<int, double>, 3> parse_axes(const std::string& s) {
  auto f = split_on(s, ',');
  if (f.size() != 3) throw CLI::ValidationError("--axes", "expected three axes such as -x,z,y");
  std::array<std::pair<int, double>, 3> out{};
  int used = 0;
  for (int i = 0; i < 3; ++i) {
    std::string a(f[i]);
    double sign = 1;
    if (!a.empty() && (a[0] == '-' || a[0] == '+')) {
      sign = a[0] == '-' ? -1 : 1;
      a.erase(0, 1);
    }
    if (a != "x" && a != "y" && a != "z") throw CLI::ValidationError("--axes", "axes are x, y or z with an optional sign");
    const int idx = a[0] - 'x';
    if (used & (1 << idx)) throw CLI::ValidationError("--axes", "each source axis once");
    used |= 1 << idx;
    out[i] = {idx, sign};
  }
  return out;
}

Vec3 parse_vec(const std::string& s, const char* what) {
  auto f = split_on(s, ',');
  auto x = f.size() == 3 ? parse_double(f[0]) : std::nullopt, y = f.size() == 3 ? parse_double(f[1]) : std::nullopt,
       z = f.size() == 3 ? parse_double(f[2]) : std::nullopt;
  if (!x || !y || !z) throw CLI::ValidationError(what, "expected x,y,z");
  return {*x, *y, *z};
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out, axes = "x,y,z", axis = "1,0,0", centre = "0,0,0";
  double scale = 1, fan_from = -80, fan_to = 80, margin = 0.5;
  bool even = false;
  int slices = 40, points = 18;
  bool fan = false, fit = false;
  CLI::App app{"Slice a closed mesh into MR-like contours.\nUsage: mesh2contours [options] MESH CONTOURS", "mesh2contours"};
  app.add_option("MESH", in, "closed triangle mesh")->required()->type_name("FILE");
  app.add_option("CONTOURS", out, "contour stack to write")->required()->type_name("FILE");
  app.add_option("--scale", scale, "multiply coordinates (1000: metres to mm)")->capture_default_str();
  app.add_option("--axes", axes, "source axes for glossa x,y,z, with signs")->capture_default_str();
  app.add_option("--slices", slices, "number of slices")->capture_default_str()->check(CLI::Range(2, 100000));
  app.add_option("-n,--points", points, "points per contour")->capture_default_str()->check(CLI::Range(3, 100000));
  app.add_option("--axis", axis, "parallel: plane normal; fan: the line the planes turn about (x,y,z)")->capture_default_str();
  app.add_flag("--fan", fan, "a fan of planes about --axis through --centre");
  app.add_option("--centre", centre, "fan: a point of the axis (x,y,z, mm)")->capture_default_str();
  app.add_option("--fan-from", fan_from, "fan: first angle, degrees")->capture_default_str();
  app.add_option("--fan-to", fan_to, "fan: last angle, degrees")->capture_default_str();
  app.add_option("--margin", margin, "parallel: first and last planes this far inside the ends, mm")->capture_default_str();
  app.add_flag("--even", even, "evenly spaced points instead of the closest-fitting ones");
  app.add_flag("--fit", fit, "print each contour's distance from its section (mm) to stdout");
  return cli::run(app, argc, argv, [&] {
    const auto ax = parse_axes(axes);
    Mesh m = read_mesh(in);
    for (auto v : m.vertices()) {
      const Point& p = m.point(v);
      const double src[3] = {p.x(), p.y(), p.z()};
      double t[3];
      for (int i = 0; i < 3; ++i) t[i] = scale * ax[i].second * src[ax[i].first];
      m.point(v) = Point(t[0], t[1], t[2]);
    }
    SliceOptions o;
    o.mode = fan ? SliceOptions::Mode::fan : SliceOptions::Mode::parallel;
    o.slices = slices;
    o.points = points;
    o.axis = parse_vec(axis, "--axis");
    o.centre = parse_vec(centre, "--centre");
    o.fan_from = fan_from;
    o.fan_to = fan_to;
    o.margin = margin;
    o.even = even;
    ContourStack stack;
    std::vector<SectionFit> fits;
    try {
      stack = slice_mesh(m, o, fit ? &fits : nullptr);
    } catch (const Error& e) {
      throw Error(in, "", e.what());
    }
    write_contours(out, stack);
    std::fprintf(stderr, "mesh2contours: %zu contours of %d points\n", stack.size(), points);
    if (fit) {
      // One line a contour: the Hausdorff distance between it and its section, in the slice's
      // plane, and where it is reached.
      std::printf("# slice\tdistance_mm\tx\ty\tz\n");
      for (std::size_t k = 0; k < fits.size(); ++k)
        std::printf("%zu\t%.4f\t%.3f\t%.3f\t%.3f\n", k + 1, fits[k].distance, fits[k].where.x, fits[k].where.y, fits[k].where.z);
    }
    return 0;
  });
}
