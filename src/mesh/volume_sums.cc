// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume_sums.h"

#include <cstring>

#include "lanes.h"

namespace glossa::mesh {

namespace {

// Four lanes of a vertex row: loaded at offset 0 they are x y z (and x), at 1 y z x (and y), at
// 2 z x y (and the next row's x). Arithmetic on them is lane by lane, so the results do not
// depend on how wide the processor's registers are; the fourth lane is never summed.
typedef double Lanes __attribute__((vector_size(32)));
// Inlined into each clone, so Lanes never cross a call (the -Wpsabi warning is about that ABI).
#define GLOSSA_INLINE inline __attribute__((always_inline))

GLOSSA_INLINE Lanes load(const double* p) {
  Lanes r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
// p x q for rows p and q.
GLOSSA_INLINE Lanes cross(const double* p, const double* q) { return load(p + 1) * load(q + 2) - load(p + 2) * load(q + 1); }
GLOSSA_INLINE double xyz_sum(Lanes s) { return (s[0] + s[1]) + s[2]; }

}  // namespace

FaceLists::FaceLists(const std::vector<std::array<int, 3>>& faces) {
  a.reserve(faces.size());
  b.reserve(faces.size());
  c.reserve(faces.size());
  for (const auto& t : faces) {
    a.push_back(kRowStride * t[0]);
    b.push_back(kRowStride * t[1]);
    c.push_back(kRowStride * t[2]);
  }
}

GLOSSA_LANES
double volume(const FaceLists& f, const double* x) {
  Lanes s = {0, 0, 0, 0};
  const std::size_t m = f.a.size();
  const int *A = f.a.data(), *B = f.b.data(), *C = f.c.data();
  for (std::size_t i = 0; i < m; ++i) s += load(x + A[i]) * cross(x + B[i], x + C[i]);
  return xyz_sum(s) / 6;
}

GLOSSA_LANES
void volume_cubic(const FaceLists& f, const double* x, const double* d, double c[4]) {
  Lanes s0 = {0, 0, 0, 0}, s1 = s0, s2 = s0, s3 = s0;
  const std::size_t m = f.a.size();
  const int *A = f.a.data(), *B = f.b.data(), *C = f.c.data();
  // det(a - l da, b - l db, c - l dc) expanded in l, from b x c, db x c + b x dc and db x dc.
  for (std::size_t i = 0; i < m; ++i) {
    const double *pb = x + B[i], *pc = x + C[i], *qb = d + B[i], *qc = d + C[i];
    const Lanes a = load(x + A[i]), da = load(d + A[i]);
    const Lanes b1 = load(pb + 1), b2 = load(pb + 2), c1 = load(pc + 1), c2 = load(pc + 2);
    const Lanes db1 = load(qb + 1), db2 = load(qb + 2), dc1 = load(qc + 1), dc2 = load(qc + 2);
    const Lanes e = b1 * c2 - b2 * c1;
    const Lanes g = (db1 * c2 - db2 * c1) + (b1 * dc2 - b2 * dc1);
    const Lanes h = db1 * dc2 - db2 * dc1;
    s0 += a * e;
    s1 += da * e + a * g;
    s2 += da * g + a * h;
    s3 += da * h;
  }
  c[0] = xyz_sum(s0) / 6;
  c[1] = -xyz_sum(s1) / 6;
  c[2] = xyz_sum(s2) / 6;
  c[3] = -xyz_sum(s3) / 6;
}

CornerRings::CornerRings(const std::vector<std::vector<std::array<int, 2>>>& corners) {
  start_.push_back(0);
  for (const auto& ring : corners) {
    for (const auto& nc : ring) {
      next_.push_back(kRowStride * nc[0]);
      prev_.push_back(kRowStride * nc[1]);
    }
    start_.push_back(static_cast<int>(next_.size()));
  }
}

namespace {

GLOSSA_LANES
void ring_crosses(const double* __restrict x, const int* __restrict start, const int* __restrict next, const int* __restrict prev,
                  std::size_t rows, double* __restrict gx, double* __restrict gy, double* __restrict gz) {
  for (std::size_t r = 0; r < rows; ++r) {
    Lanes s = {0, 0, 0, 0};
    for (int k = start[r]; k < start[r + 1]; ++k) s += cross(x + next[k], x + prev[k]);
    gx[r] = s[0] * (1.0 / 6);
    gy[r] = s[1] * (1.0 / 6);
    gz[r] = s[2] * (1.0 / 6);
  }
}

}  // namespace

void CornerRings::gradient(const double* x, double* gx, double* gy, double* gz) const {
  ring_crosses(x, start_.data(), next_.data(), prev_.data(), rows(), gx, gy, gz);
}

}  // namespace glossa::mesh
