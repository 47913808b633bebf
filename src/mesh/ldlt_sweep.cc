// SPDX-License-Identifier: GPL-3.0-or-later
#include "ldlt_sweep.h"

#include "lanes.h"

namespace glossa::mesh {

LdltSweep::LdltSweep(std::size_t n, const int* perm, const int* outer, const int* count, const int* inner, const double* value,
                     const double* d)
    : n_(n), perm_(perm, perm + n), d_(d, d + n), y_(4 * n, 0.0) {
  start_.reserve(n + 1);
  for (std::size_t j = 0; j < n; ++j) {
    start_.push_back(static_cast<int>(row4_.size()));
    const int end = count ? outer[j] + count[j] : outer[j + 1];
    for (int k = outer[j]; k < end; ++k)
      if (inner[k] > static_cast<int>(j)) {
        row4_.push_back(4 * inner[k]);
        value_.push_back(value[k]);
      }
  }
  start_.push_back(static_cast<int>(row4_.size()));
}

namespace {

// L y = y, then y /= D, then L' y = y, over rows of four (the fourth lane is zero throughout).
GLOSSA_LANES
void sweep(std::size_t n, const int* __restrict start, const int* __restrict row4, const double* __restrict value,
           const double* __restrict d, double* __restrict y) {
  for (std::size_t j = 0; j < n; ++j) {
    const double* yj = y + 4 * j;
    const double v0 = yj[0], v1 = yj[1], v2 = yj[2], v3 = yj[3];
    for (int k = start[j]; k < start[j + 1]; ++k) {
      double* yi = y + row4[k];
      const double l = value[k];
      yi[0] -= l * v0;
      yi[1] -= l * v1;
      yi[2] -= l * v2;
      yi[3] -= l * v3;
    }
  }
  for (std::size_t j = 0; j < n; ++j)
    for (int c = 0; c < 4; ++c) y[4 * j + c] /= d[j];
  for (std::size_t j = n; j-- > 0;) {
    double* yj = y + 4 * j;
    double a0 = yj[0], a1 = yj[1], a2 = yj[2], a3 = yj[3];
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const double* yi = y + row4[k];
      const double l = value[k];
      a0 -= l * yi[0];
      a1 -= l * yi[1];
      a2 -= l * yi[2];
      a3 -= l * yi[3];
    }
    yj[0] = a0;
    yj[1] = a1;
    yj[2] = a2;
    yj[3] = a3;
  }
}

}  // namespace

void LdltSweep::solve(const double* b, double* x) {
  const std::size_t n = n_;
  for (std::size_t i = 0; i < n; ++i) {
    double* yi = y_.data() + 4 * static_cast<std::size_t>(perm_[i]);
    yi[0] = b[i];
    yi[1] = b[n + i];
    yi[2] = b[2 * n + i];
    yi[3] = 0;
  }
  sweep(n, start_.data(), row4_.data(), value_.data(), d_.data(), y_.data());
  for (std::size_t i = 0; i < n; ++i) {
    const double* yi = y_.data() + 4 * static_cast<std::size_t>(perm_[i]);
    x[i] = yi[0];
    x[n + i] = yi[1];
    x[2 * n + i] = yi[2];
  }
}

}  // namespace glossa::mesh
