// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/loft.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include "glossa/util/error.h"

namespace glossa::mesh {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
double dist2(const Vec3& a, const Vec3& b) {
  Vec3 d = sub(a, b);
  return dot(d, d);
}

// Squared distance from q to the segment a-b.
double seg_d2(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = sub(b, a), aq = sub(q, a);
  const double L = dot(ab, ab);
  const double t = L > 0 ? std::clamp(dot(aq, ab) / L, 0.0, 1.0) : 0.0;
  return dist2(q, {a.x + t * ab.x, a.y + t * ab.y, a.z + t * ab.z});
}

using Point2 = std::pair<double, double>;

// The polygon's points in a 2D frame of the plane whose normal is n.
std::vector<Point2> plane_coords(const std::vector<Vec3>& p, const Vec3& n) {
  Vec3 u = std::abs(n.x) < 0.9 * norm(n) ? cross(n, {1, 0, 0}) : cross(n, {0, 1, 0});
  Vec3 v = cross(n, u);
  std::vector<Point2> q(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) q[i] = {dot(p[i], u), dot(p[i], v)};
  return q;
}

int orient(const Point2& a, const Point2& b, const Point2& c) {
  const double d = (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
  return (d > 0) - (d < 0);
}

bool segments_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

// Does the polygon, projected onto the plane of its normal, cross itself?
bool self_intersects(const std::vector<Vec3>& p, const Vec3& n) {
  const auto q = plane_coords(p, n);
  const std::size_t N = q.size();
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j) {
      if (j == i + 1 || (i == 0 && j == N - 1)) continue;  // neighbouring edges share a point
      if (segments_cross(q[i], q[(i + 1) % N], q[j], q[(j + 1) % N])) return true;
    }
  return false;
}

// Does the chord from point i to point j of the planar polygon q cross one of its edges or run
// through one of its points? Consecutive chords that each stay clear of the outline never
// cross each other, so of two that cross, one at least hits it.
bool chord_hits_outline(const std::vector<Point2>& q, std::size_t i, std::size_t j) {
  const std::size_t N = q.size();
  i %= N;
  j %= N;
  const Point2 &a = q[i], &b = q[j];
  for (std::size_t m = 0; m < N; ++m) {
    const std::size_t e = (m + 1) % N;
    if (m != i && m != j && orient(a, b, q[m]) == 0) {  // a point on the chord's line: inside it?
      const double t = (q[m].first - a.first) * (b.first - a.first) + (q[m].second - a.second) * (b.second - a.second);
      const double L = (b.first - a.first) * (b.first - a.first) + (b.second - a.second) * (b.second - a.second);
      if (t > 0 && t < L) return true;
    }
    if (m == i || e == i || m == j || e == j) continue;  // edges at the chord's ends
    if (segments_cross(a, b, q[m], q[e])) return true;
  }
  return false;
}

// The band of triangles between rings A and B (each closed, A[0] and B[0] paired) whose
// diagonals are shortest in sum: a monotone path from (0, 0) to (|A|, |B|), each step one
// triangle and one diagonal, so rings sampled unevenly (or of different sizes) need not pair
// point for point. Step 1 advances on A, step 2 on B; returns the summed diagonal length.
double band_path(const std::vector<Vec3>& A, const std::vector<Vec3>& B, std::vector<char>& steps) {
  const std::size_t na = A.size(), nb = B.size(), W = nb + 1;
  std::vector<double> cost((na + 1) * W, std::numeric_limits<double>::infinity());
  std::vector<char> came((na + 1) * W, 0);  // 1: from (i-1, j), 2: from (i, j-1)
  cost[0] = 0;
  auto diag = [&](std::size_t i, std::size_t j) { return std::sqrt(dist2(A[i % na], B[j % nb])); };
  for (std::size_t i = 0; i <= na; ++i)
    for (std::size_t j = 0; j <= nb; ++j) {
      if (i == 0 && j == 0) continue;
      double best = std::numeric_limits<double>::infinity();
      char how = 0;
      if (i > 0 && cost[(i - 1) * W + j] + diag(i, j) < best) {
        best = cost[(i - 1) * W + j] + diag(i, j);
        how = 1;
      }
      if (j > 0 && cost[i * W + j - 1] + diag(i, j) < best) {
        best = cost[i * W + j - 1] + diag(i, j);
        how = 2;
      }
      cost[i * W + j] = best;
      came[i * W + j] = how;
    }
  steps.clear();
  for (std::size_t i = na, j = nb; i > 0 || j > 0;) {
    const char how = came[i * W + j];
    steps.push_back(how);
    if (how == 1)
      --i;
    else
      --j;
  }
  std::reverse(steps.begin(), steps.end());
  return cost[na * W + nb];
}

// Faces (A_i, A_i+1, B_j) and (A_i, B_j+1, B_j) along the band's path: outward when B follows A.
void add_band(Mesh& m, const std::vector<Vec3>& A, const std::vector<Mesh::Vertex_index>& a, const std::vector<Vec3>& B,
              const std::vector<Mesh::Vertex_index>& b) {
  const std::size_t na = A.size(), nb = B.size();
  std::vector<char> steps;
  band_path(A, B, steps);
  std::size_t i = 0, j = 0;
  for (char how : steps) {
    if (how == 1) {
      m.add_face(a[i % na], a[(i + 1) % na], b[j % nb]);
      ++i;
    } else {
      m.add_face(a[i % na], b[(j + 1) % nb], b[j % nb]);
      ++j;
    }
  }
}
}  // namespace

Vec3 polygon_normal(const std::vector<Vec3>& p) {
  Vec3 n;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

std::vector<Vec3> resample_closed(const std::vector<Vec3>& p, int n) {
  const std::size_t N = p.size();
  std::vector<double> cum(N + 1, 0.0);
  for (std::size_t i = 0; i < N; ++i) cum[i + 1] = cum[i] + std::sqrt(dist2(p[i], p[(i + 1) % N]));
  const double total = cum[N];
  std::vector<Vec3> out;
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = total * k / n;
    while (seg + 1 < N && cum[seg + 1] < s) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double f = len > 0 ? (s - cum[seg]) / len : 0.0;
    const Vec3& a = p[seg];
    const Vec3& b = p[(seg + 1) % N];
    out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.z + f * (b.z - a.z)});
  }
  return out;
}

std::vector<Vec3> simplify_closed(const std::vector<Vec3>& p, int n) {
  const std::size_t N = p.size();
  if (static_cast<std::size_t>(n) >= N) return resample_closed(p, n);
  auto at = [&](std::size_t i) -> const Vec3& { return p[i % N]; };
  // The chord from point i to point j (j <= N, N = back to the start) stands for the points
  // between: their summed squared distance to it, and the largest (the outline between two
  // points is straight, so its furthest point from the chord is one of them).
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t W = N + 1;
  std::vector<double> sum2(W * W, 0.0), worst2(W * W, 0.0);
  std::vector<char> ruled_out(W * W, 0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 2; j <= N; ++j) {
      double e = 0, w = 0;
      for (std::size_t m = i + 1; m < j; ++m) {
        const double d = seg_d2(at(m), at(i), at(j));
        e += d;
        w = std::max(w, d);
      }
      sum2[i * W + j] = e;
      worst2[i * W + j] = w;
    }
  const std::size_t K = static_cast<std::size_t>(n);
  // best[c][j]: least summed cost of reaching point j with c chords from point 0, using only
  // chords no worse than `limit`; the n-gon exists when best[K][N] is finite.
  std::vector<double> best((K + 1) * W);
  std::vector<std::size_t> from((K + 1) * W, 0);
  auto fit = [&](double limit) {
    std::fill(best.begin(), best.end(), inf);
    best[0] = 0;
    for (std::size_t c = 1; c <= K; ++c)
      for (std::size_t j = c; j <= N; ++j)
        for (std::size_t i = c - 1; i < j; ++i) {
          if (ruled_out[i * W + j] || worst2[i * W + j] > limit) continue;
          const double v = best[(c - 1) * W + i] + sum2[i * W + j];
          if (v < best[c * W + j]) {
            best[c * W + j] = v;
            from[c * W + j] = i;
          }
        }
    return std::isfinite(best[K * W + N]);
  };
  // The Hausdorff distance to the outline is what a mesh is judged by, so the worst chord comes
  // first: the least limit that still admits an n-gon (bisection over the chords' own worsts),
  // then the closest fit in summed squares under it.
  auto least_worst_fit = [&] {
    std::vector<double> limits;
    for (std::size_t c = 0; c < worst2.size(); ++c)
      if (!ruled_out[c]) limits.push_back(worst2[c]);
    std::sort(limits.begin(), limits.end());
    limits.erase(std::unique(limits.begin(), limits.end()), limits.end());
    std::size_t lo = 0, hi = limits.size() - 1;  // the largest admits every chord still allowed, if any n-gon is left
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (fit(limits[mid]))
        hi = mid;
      else
        lo = mid + 1;
    }
    if (!fit(limits[lo])) throw Error("no simple polygon of " + std::to_string(n) + " of the outline's points (does it cross itself?)");
    std::vector<std::size_t> idx(K + 1, N);
    for (std::size_t c = K, j = N; c > 0; --c) idx[c - 1] = j = from[c * W + j];
    return idx;  // the chosen points, and N to close
  };
  // Chords that cut across a narrow notch can cross each other. Of a crossing pair, those that
  // cross the outline are ruled out and the fit made again, until the polygon is simple. That
  // ends with an n-gon: ear clipping shows one whose chords all stay clear of the outline.
  const auto flat = plane_coords(p, polygon_normal(p));
  for (;;) {
    const auto idx = least_worst_fit();
    bool crossed = false;
    for (std::size_t a = 0; a < K; ++a)
      for (std::size_t b = a + 2; b < K; ++b) {
        if (a == 0 && b == K - 1) continue;  // neighbours round the closing point
        if (!segments_cross(flat[idx[a]], flat[idx[a + 1] % N], flat[idx[b]], flat[idx[b + 1] % N])) continue;
        bool ruled = false;
        for (std::size_t c : {a, b})
          if (idx[c + 1] > idx[c] + 1 && chord_hits_outline(flat, idx[c], idx[c + 1])) {
            ruled_out[idx[c] * W + idx[c + 1]] = 1;
            ruled = true;
          }
        if (!ruled) throw Error("no simple polygon of " + std::to_string(n) + " of the outline's points (does it cross itself?)");
        crossed = true;
      }
    if (!crossed) {
      std::vector<Vec3> out;
      for (std::size_t c = 0; c < K; ++c) out.push_back(at(idx[c]));
      return out;
    }
  }
}

double closed_polygon_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Vec3* where) {
  double worst = 0;
  auto one_way = [&](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      const Vec3 &s = from[i], &e = from[(i + 1) % from.size()];
      const int pieces = std::max(1, static_cast<int>(std::ceil(std::sqrt(dist2(s, e)) / 0.05)));
      for (int k = 0; k < pieces; ++k) {
        const double t = static_cast<double>(k) / pieces;
        const Vec3 q{s.x + t * (e.x - s.x), s.y + t * (e.y - s.y), s.z + t * (e.z - s.z)};
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < to.size(); ++j) best = std::min(best, seg_d2(q, to[j], to[(j + 1) % to.size()]));
        if (best > worst * worst) {
          worst = std::sqrt(best);
          if (where) *where = q;
        }
      }
    }
  };
  one_way(a, b);
  one_way(b, a);
  return worst;
}

Mesh loft_contours(const ContourStack& all, int points, const std::string& name) {
  const auto& stack = all.contours;
  if (stack.size() < 2) throw Error(name, "", "a mesh needs at least 2 contours, found " + std::to_string(stack.size()));
  if (points < 3) throw Error(name, "", "contours need at least 3 points");
  const std::size_t n = static_cast<std::size_t>(points);
  std::vector<std::vector<Vec3>> rings;
  Vec3 previous_normal;
  for (std::size_t k = 0; k < stack.size(); ++k) {
    const auto& c = stack[k].points;
    const std::string which = "contour " + std::to_string(k + 1);
    Vec3 nrm = polygon_normal(c);
    if (norm(nrm) < 1e-12) throw Error(name, which, "encloses no area");
    if (self_intersects(c, nrm)) throw Error(name, which, "intersects itself");
    if (k > 0 && dot(nrm, previous_normal) < 0)
      throw Error(name, which, "runs the other way round from contour " + std::to_string(k) + " (inconsistent orientation)");
    previous_normal = nrm;
    std::vector<Vec3> r = c.size() == n ? c : resample_closed(c, points);
    if (!rings.empty()) {  // least twist against the previous ring: the start whose band is shortest
      const auto& prev = rings.back();
      double best = std::numeric_limits<double>::infinity();
      std::size_t shift = 0;
      std::vector<Vec3> turned(n);
      std::vector<char> steps;
      for (std::size_t s = 0; s < n; ++s) {
        for (std::size_t i = 0; i < n; ++i) turned[i] = r[(i + s) % n];
        const double d = band_path(prev, turned, steps);
        if (d < best) {
          best = d;
          shift = s;
        }
      }
      for (std::size_t i = 0; i < n; ++i) turned[i] = r[(i + shift) % n];
      r = std::move(turned);
    }
    rings.push_back(std::move(r));
  }
  Mesh m;
  std::vector<std::vector<Mesh::Vertex_index>> ids;
  for (const auto& ring : rings) {
    ids.emplace_back();
    for (const Vec3& p : ring) ids.back().push_back(m.add_vertex(Point(p.x, p.y, p.z)));
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) add_band(m, rings[k], ids[k], rings[k + 1], ids[k + 1]);
  // The ends: a fan to the apex (the centroid when there is none), or a band to the ridge
  // walked there and back (P0 .. Pk-1 .. P1), so each ridge edge gets a face on either side.
  auto cap = [&](const std::vector<Vec3>& ridge, std::size_t ring, bool first) {
    const auto& r = rings[ring];
    std::vector<Vec3> walk = ridge;
    if (walk.empty()) {
      Vec3 c;
      const double w = 1.0 / static_cast<double>(n);
      for (const Vec3& p : r) c = {c.x + w * p.x, c.y + w * p.y, c.z + w * p.z};
      walk.push_back(c);
    }
    std::vector<Mesh::Vertex_index> walk_ids;
    for (const Vec3& p : walk) walk_ids.push_back(m.add_vertex(Point(p.x, p.y, p.z)));
    if (walk.size() == 1) {
      for (std::size_t i = 0; i < n; ++i) {
        if (first)
          m.add_face(walk_ids[0], ids[ring][(i + 1) % n], ids[ring][i]);
        else
          m.add_face(walk_ids[0], ids[ring][i], ids[ring][(i + 1) % n]);
      }
      return;
    }
    for (std::size_t i = walk.size() - 1; i-- > 1;) {
      walk.push_back(walk[i]);
      walk_ids.push_back(walk_ids[i]);
    }
    // Start the walk at the ridge point nearest the ring's first point.
    std::size_t start = 0;
    for (std::size_t j = 1; j < walk.size(); ++j)
      if (dist2(walk[j], r[0]) < dist2(walk[start], r[0])) start = j;
    std::rotate(walk.begin(), walk.begin() + static_cast<long>(start), walk.end());
    std::rotate(walk_ids.begin(), walk_ids.begin() + static_cast<long>(start), walk_ids.end());
    if (first)
      add_band(m, walk, walk_ids, r, ids[ring]);
    else
      add_band(m, r, ids[ring], walk, walk_ids);
  };
  cap(all.first_apex, 0, true);
  cap(all.last_apex, rings.size() - 1, false);
  if (CGAL::Polygon_mesh_processing::volume(m) < 0) CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
  return m;
}

}  // namespace glossa::mesh
