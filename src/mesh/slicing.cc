// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/slicing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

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

// Where the mesh runs out beyond an end plane (n . x = d, `side` -1 below it, +1 above): the
// parts of the mesh beyond it, as connected groups of vertices. One part (a tip): its centroid.
// Several (a root ending in lobes): a ridge from lobe to lobe through the notch between them —
// each of the two largest lobes' point furthest out, and between them the point where the
// end section's midline (its point nearest the lobes' mean, in the plane) lies.
std::vector<Vec3> run_out(const Mesh& mesh, const Vec3& axis, double d, std::optional<double> parted, int side) {
  // Parts are told apart beyond `parted`, the last plane short of d that cut more than one
  // section (just beyond d they may still be joined by a bridge).
  auto beyond = [&](Mesh::Vertex_index v) {
    const auto& p = mesh.point(v);
    return parted && side * (axis.x * p.x() + axis.y * p.y() + axis.z * p.z() - *parted) > 0;
  };
  bool any_beyond_d = false;
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    any_beyond_d |= side * (axis.x * p.x() + axis.y * p.y() + axis.z * p.z() - d) > 0;
  }
  if (!any_beyond_d) return {};
  std::map<Mesh::Vertex_index, int> part;
  std::vector<std::vector<Mesh::Vertex_index>> parts;
  for (auto v : mesh.vertices()) {
    if (!beyond(v) || part.count(v)) continue;
    parts.emplace_back();
    std::vector<Mesh::Vertex_index> todo{v};
    part[v] = static_cast<int>(parts.size() - 1);
    while (!todo.empty()) {
      const auto u = todo.back();
      todo.pop_back();
      parts.back().push_back(u);
      for (auto w : CGAL::vertices_around_target(mesh.halfedge(u), mesh))
        if (beyond(w) && !part.count(w)) {
          part[w] = static_cast<int>(parts.size() - 1);
          todo.push_back(w);
        }
    }
  }
  auto centroid = [&](const std::vector<Mesh::Vertex_index>& vs) {
    Vec3 c;
    for (auto v : vs) {
      const auto& p = mesh.point(v);
      c = {c.x + p.x() / static_cast<double>(vs.size()), c.y + p.y() / static_cast<double>(vs.size()),
           c.z + p.z() / static_cast<double>(vs.size())};
    }
    return c;
  };
  if (parts.size() <= 1) {  // one part: the centroid of all that lies beyond d
    std::vector<Mesh::Vertex_index> all;
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      if (side * (axis.x * p.x() + axis.y * p.y() + axis.z * p.z() - d) > 0) all.push_back(v);
    }
    return {centroid(all)};
  }
  std::sort(parts.begin(), parts.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
  auto furthest = [&](const std::vector<Mesh::Vertex_index>& vs) {
    Vec3 best;
    double out = -1e300;
    for (auto v : vs) {
      const auto& p = mesh.point(v);
      const double o = side * (axis.x * p.x() + axis.y * p.y() + axis.z * p.z());
      if (o > out) {
        out = o;
        best = {p.x(), p.y(), p.z()};
      }
    }
    return best;
  };
  Vec3 l0 = furthest(parts[0]), l1 = furthest(parts[1]);
  if (l0.z > l1.z) std::swap(l0, l1);  // lateral order, so both ends of a stack agree
  // The notch: on the end plane, the middle of the section where it crosses the lobes' mid-line
  // (its points within a millimetre of the lobes' middle, laterally).
  const double mid_z = (l0.z + l1.z) / 2;
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::vector<std::vector<Point>> pl;
  slicer(Kernel::Plane_3(axis.x, axis.y, axis.z, -d), std::back_inserter(pl));
  Vec3 notch{(l0.x + l1.x) / 2, (l0.y + l1.y) / 2, mid_z};
  int near = 0;
  Vec3 sum;
  for (const auto& line : pl)
    for (const Point& q : line)
      if (std::abs(q.z() - mid_z) <= 1.0) {
        sum = {sum.x + q.x(), sum.y + q.y(), sum.z + q.z()};
        ++near;
      }
  if (near) notch = {sum.x / near, sum.y / near, sum.z / near};
  return {l0, notch, l1};
}

// Where a section should start: its upper crossing of the midsagittal plane z = 0, made a
// point of the polygon if it falls inside an edge — the sampled contour keeps its first point,
// so the lofted mesh has a vertex on the upper midline at every slice for the keys to sit on.
// A section that does not cross z = 0 starts at its topmost point.
std::size_t upper_midline_start(std::vector<Vec3>& poly) {
  const std::size_t n = poly.size();
  std::optional<std::size_t> at;  // where the crossing is (or goes, if inside an edge)
  bool inside_edge = false;
  double best_y = -std::numeric_limits<double>::infinity();
  Vec3 crossing{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % n];
    if (a.z == 0 && a.y > best_y) {
      at = i;
      inside_edge = false;
      best_y = a.y;
    } else if ((a.z < 0 && b.z > 0) || (a.z > 0 && b.z < 0)) {
      const double t = a.z / (a.z - b.z);
      const Vec3 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), 0.0};
      if (c.y > best_y) {
        at = i + 1;  // n for the closing edge: appended
        inside_edge = true;
        best_y = c.y;
        crossing = c;
      }
    }
  }
  if (!at) {
    std::size_t top = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (poly[i].y > poly[top].y) top = i;
    return top;
  }
  if (inside_edge) poly.insert(poly.begin() + static_cast<long>(*at), crossing);
  return *at % poly.size();
}
}  // namespace

ContourStack slice_mesh(const Mesh& mesh, const SliceOptions& o, std::vector<SectionFit>* fits) {
  if (o.slices < 2 || o.points < 3) throw Error("slicing needs at least 2 slices of 3 points");
  std::vector<Vec3> ends_first, ends_last;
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
    // An end plane that had to move in past sections of several parts (lobes) runs out to a
    // ridge across them.
    const bool lobes_first = a > lo + o.margin + step / 2 && loops(a - step) > 1;
    const bool lobes_last = b < hi - o.margin - step / 2 && loops(b + step) > 1;
    ends_first = run_out(mesh, axis, a, lobes_first ? std::optional<double>(a - step) : std::nullopt, -1);
    ends_last = run_out(mesh, axis, b, lobes_last ? std::optional<double>(b + step) : std::nullopt, +1);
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
      if (len > best_len) {
        best_len = len;
        best = &pl;
      }
    }
    if (!best) throw Error("slice " + std::to_string(k + 1) + " misses the mesh (no closed section)");
    std::vector<Vec3> poly;
    for (std::size_t i = 0; i + 1 < best->size(); ++i) poly.push_back({(*best)[i].x(), (*best)[i].y(), (*best)[i].z()});
    if (dot(polygon_normal(poly), n) < 0) std::reverse(poly.begin(), poly.end());
    const std::size_t start = upper_midline_start(poly);
    std::rotate(poly.begin(), poly.begin() + static_cast<long>(start), poly.end());
    out.contours.push_back({"slice " + std::to_string(k + 1), o.even ? resample_closed(poly, o.points) : simplify_closed(poly, o.points)});
    if (fits) {
      SectionFit fit;
      fit.distance = closed_polygon_distance(poly, out.contours.back().points, &fit.where);
      fits->push_back(fit);
    }
  }
  return out;
}

}  // namespace glossa::mesh
