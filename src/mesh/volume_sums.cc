#include "glossa/mesh/volume_sums.h"

#include <stdexcept>

#include "lanes.h"

namespace glossa::mesh {

namespace {

constexpr int kLanes = 8;

struct Corners {
  double ax, ay, az, bx, by, bz, cx, cy, cz;
};
inline Corners load(const double* x, int a, int b, int c) {
  return {x[a], x[a + 1], x[a + 2], x[b], x[b + 1], x[b + 2], x[c], x[c + 1], x[c + 2]};
}

double add_lanes(const double* s) {
  double t = 0;
  for (int j = 0; j < kLanes; ++j) t += s[j];
  return t;
}

}  // namespace

FaceLists::FaceLists(const std::vector<std::array<int, 3>>& faces) {
  a.reserve(faces.size());
  b.reserve(faces.size());
  c.reserve(faces.size());
  for (const auto& t : faces) {
    a.push_back(3 * t[0]);
    b.push_back(3 * t[1]);
    c.push_back(3 * t[2]);
  }
}

GLOSSA_LANES
double volume(const FaceLists& f, const double* x) {
  double s[kLanes] = {};
  const std::size_t m = f.a.size();
  const int *A = f.a.data(), *B = f.b.data(), *C = f.c.data();
  auto face = [&](std::size_t i, int j) {
    const Corners p = load(x, A[i], B[i], C[i]);
    s[j] += p.ax * (p.by * p.cz - p.bz * p.cy) + p.ay * (p.bz * p.cx - p.bx * p.cz) + p.az * (p.bx * p.cy - p.by * p.cx);
  };
  std::size_t i = 0;
  for (; i + kLanes <= m; i += kLanes)
    for (int j = 0; j < kLanes; ++j) face(i + static_cast<std::size_t>(j), j);
  for (int j = 0; i + static_cast<std::size_t>(j) < m; ++j) face(i + static_cast<std::size_t>(j), j);
  return add_lanes(s) / 6;
}

GLOSSA_LANES
void volume_cubic(const FaceLists& f, const double* x, const double* d, double c[4]) {
  double s0[kLanes] = {}, s1[kLanes] = {}, s2[kLanes] = {}, s3[kLanes] = {};
  const std::size_t m = f.a.size();
  const int *A = f.a.data(), *B = f.b.data(), *C = f.c.data();
  // det(a - l da, b - l db, c - l dc) expanded in l, from b x c, db x c + b x dc and db x dc.
  auto face = [&](std::size_t i, int j) {
    const Corners p = load(x, A[i], B[i], C[i]), q = load(d, A[i], B[i], C[i]);
    const double e0 = p.by * p.cz - p.bz * p.cy, e1 = p.bz * p.cx - p.bx * p.cz, e2 = p.bx * p.cy - p.by * p.cx;
    const double f0 = (q.by * p.cz - q.bz * p.cy) + (p.by * q.cz - p.bz * q.cy);
    const double f1 = (q.bz * p.cx - q.bx * p.cz) + (p.bz * q.cx - p.bx * q.cz);
    const double f2 = (q.bx * p.cy - q.by * p.cx) + (p.bx * q.cy - p.by * q.cx);
    const double g0 = q.by * q.cz - q.bz * q.cy, g1 = q.bz * q.cx - q.bx * q.cz, g2 = q.bx * q.cy - q.by * q.cx;
    s0[j] += p.ax * e0 + p.ay * e1 + p.az * e2;
    s1[j] += (q.ax * e0 + q.ay * e1 + q.az * e2) + (p.ax * f0 + p.ay * f1 + p.az * f2);
    s2[j] += (q.ax * f0 + q.ay * f1 + q.az * f2) + (p.ax * g0 + p.ay * g1 + p.az * g2);
    s3[j] += q.ax * g0 + q.ay * g1 + q.az * g2;
  };
  std::size_t i = 0;
  for (; i + kLanes <= m; i += kLanes)
    for (int j = 0; j < kLanes; ++j) face(i + static_cast<std::size_t>(j), j);
  for (int j = 0; i + static_cast<std::size_t>(j) < m; ++j) face(i + static_cast<std::size_t>(j), j);
  c[0] = add_lanes(s0) / 6;
  c[1] = -add_lanes(s1) / 6;
  c[2] = add_lanes(s2) / 6;
  c[3] = -add_lanes(s3) / 6;
}

CornerSlots::CornerSlots(const std::vector<std::vector<std::array<int, 2>>>& corners) : rows_(corners.size()) {
  for (std::size_t r = 1; r < corners.size(); ++r)
    if (corners[r].size() > corners[r - 1].size()) throw std::invalid_argument("CornerSlots: rows must come with the most corners first");
  const std::size_t slots = corners.empty() ? 0 : corners[0].size();
  for (std::size_t s = 0; s < slots; ++s) {
    start_.push_back(static_cast<int>(next_.size()));
    std::size_t n = 0;
    while (n < corners.size() && corners[n].size() > s) {
      next_.push_back(3 * corners[n][s][0]);
      prev_.push_back(3 * corners[n][s][1]);
      ++n;
    }
    count_.push_back(static_cast<int>(n));
  }
}

namespace {

// One corner slot: g[r] += x[next[r]] x x[prev[r]] for its n rows.
GLOSSA_LANES
void add_corner_crosses(const double* __restrict x, const int* __restrict next, const int* __restrict prev, int n, double* __restrict gx,
                        double* __restrict gy, double* __restrict gz) {
  for (int r = 0; r < n; ++r) {
    const int a = next[r], b = prev[r];  // indexed as x[a + k], which GCC gathers
    gx[r] += x[a + 1] * x[b + 2] - x[a + 2] * x[b + 1];
    gy[r] += x[a + 2] * x[b] - x[a] * x[b + 2];
    gz[r] += x[a] * x[b + 1] - x[a + 1] * x[b];
  }
}

}  // namespace

void CornerSlots::gradient(const double* x, double* gx, double* gy, double* gz) const {
  for (std::size_t r = 0; r < rows_; ++r) gx[r] = gy[r] = gz[r] = 0;
  for (std::size_t s = 0; s < count_.size(); ++s)
    add_corner_crosses(x, next_.data() + start_[s], prev_.data() + start_[s], count_[s], gx, gy, gz);
  for (std::size_t r = 0; r < rows_; ++r) {
    gx[r] *= 1.0 / 6;
    gy[r] *= 1.0 / 6;
    gz[r] *= 1.0 / 6;
  }
}

}  // namespace glossa::mesh
