#include "glossa/mesh/slicing.h"

#include <cmath>
#include <numbers>

#include <CGAL/Polygon_mesh_slicer.h>

#include "glossa/mesh/loft.h"
#include "glossa/util/error.h"

namespace glossa::mesh {
namespace {

Vec3 unit(Vec3 a) {
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / n, a.y / n, a.z / n};
}
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

}  // namespace

ContourStack slice_mesh(const Mesh& mesh, const SliceOptions& o) {
  if (o.slices < 2 || o.points < 3) throw Error("slicing needs at least 2 slices of 3 points");
  std::optional<Vec3> ends_first, ends_last;
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::vector<std::pair<Vec3, double>> planes;  // normal, offset (n . x = d)
  const Vec3 axis = unit(o.axis);
  if (o.mode == SliceOptions::Mode::parallel) {
    double lo = 1e300, hi = -1e300;
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      const double d = axis.x * p.x() + axis.y * p.y() + axis.z * p.z();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    // Move each end plane inwards until it cuts one closed section (a tongue root may end in
    // two lobes), then spread the planes between.
    auto loops = [&](double d) {
      std::vector<std::vector<Point>> pl;
      slicer(Kernel::Plane_3(axis.x, axis.y, axis.z, -d), std::back_inserter(pl));
      int closed = 0;
      for (const auto& p : pl) closed += p.size() >= 4 && p.front() == p.back();
      return closed;
    };
    double a = lo + o.margin, b = hi - o.margin;
    const double step = std::max(0.05, 0.002 * (hi - lo));
    while (a < b && loops(a) != 1) a += step;
    while (b > a && loops(b) != 1) b -= step;
    if (!(b > a)) throw Error("no stretch of the mesh has single closed sections across the axis");
    for (int i = 0; i < o.slices; ++i) planes.push_back({axis, a + (b - a) * i / (o.slices - 1)});
    // The apexes: the mean of the vertices beyond each end plane (the run-out of the tip or root).
    Vec3 s0, s1;
    int n0 = 0, n1 = 0;
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      const double d = axis.x * p.x() + axis.y * p.y() + axis.z * p.z();
      if (d < a) { s0 = {s0.x + p.x(), s0.y + p.y(), s0.z + p.z()}; ++n0; }
      if (d > b) { s1 = {s1.x + p.x(), s1.y + p.y(), s1.z + p.z()}; ++n1; }
    }
    ends_first = n0 ? std::optional<Vec3>(Vec3{s0.x / n0, s0.y / n0, s0.z / n0}) : std::nullopt;
    ends_last = n1 ? std::optional<Vec3>(Vec3{s1.x / n1, s1.y / n1, s1.z / n1}) : std::nullopt;
  } else {
    // Planes containing the axis line: normals turn in the plane perpendicular to the axis.
    Vec3 u = unit(std::abs(axis.x) < 0.9 ? cross(axis, {1, 0, 0}) : cross(axis, {0, 1, 0}));
    Vec3 w = cross(axis, u);
    for (int i = 0; i < o.slices; ++i) {
      const double th = (o.fan_from + (o.fan_to - o.fan_from) * i / (o.slices - 1)) * std::numbers::pi / 180.0;
      Vec3 n{u.x * std::cos(th) + w.x * std::sin(th), u.y * std::cos(th) + w.y * std::sin(th), u.z * std::cos(th) + w.z * std::sin(th)};
      planes.push_back({n, dot(n, o.centre)});
    }
  }
  ContourStack out;
  out.first_apex = ends_first;
  out.last_apex = ends_last;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const auto& [n, d] = planes[k];
    std::vector<std::vector<Point>> polylines;
    slicer(Kernel::Plane_3(n.x, n.y, n.z, -d), std::back_inserter(polylines));
    const std::vector<Point>* best = nullptr;
    double best_len = 0;
    for (const auto& pl : polylines) {
      if (pl.size() < 4 || pl.front() != pl.back()) continue;  // closed polylines only
      double len = 0;
      for (std::size_t i = 1; i < pl.size(); ++i) len += std::sqrt(CGAL::squared_distance(pl[i - 1], pl[i]));
      if (len > best_len) { best_len = len; best = &pl; }
    }
    if (!best) throw Error("slice " + std::to_string(k + 1) + " misses the mesh (no closed section)");
    std::vector<Vec3> poly;
    for (std::size_t i = 0; i + 1 < best->size(); ++i) poly.push_back({(*best)[i].x(), (*best)[i].y(), (*best)[i].z()});
    if (dot(polygon_normal(poly), n) < 0) std::reverse(poly.begin(), poly.end());
    std::size_t top = 0;
    for (std::size_t i = 1; i < poly.size(); ++i)
      if (poly[i].y > poly[top].y) top = i;
    std::rotate(poly.begin(), poly.begin() + static_cast<long>(top), poly.end());
    out.contours.push_back({"slice " + std::to_string(k + 1), o.even ? resample_closed(poly, o.points) : simplify_closed(poly, o.points)});
  }
  return out;
}

}  // namespace glossa::mesh
