// SPDX-License-Identifier: GPL-3.0-or-later
// H^-1 of three right-hand sides at once through a sparse factor H = P' L D L' P (L unit lower
// triangular, as Eigen's SimplicialLDLT makes it), in one sweep over L's nonzeros for all three:
// the rows are interleaved (x y z and a pad per row), so each nonzero meets its three values
// side by side, in one vector register where the processor has 256-bit lanes. tdeform's volume
// correction needs this every other frame; Eigen's solve sweeps once per column.
//
// The result is the same to the bit on every instruction set (no reduction is reordered).
#pragma once

#include <cstddef>
#include <vector>

namespace glossa::mesh {

class LdltSweep {
 public:
  LdltSweep() = default;
  // n rows; perm[i]: the factor's row for row i (P); L column by column (compressed: column j's
  // entries are outer[j] .. outer[j] + count[j] - 1, or .. outer[j + 1] - 1 when count is null;
  // only the entries below the diagonal are used); d: D's diagonal.
  LdltSweep(std::size_t n, const int* perm, const int* outer, const int* count, const int* inner, const double* value, const double* d);
  std::size_t rows() const { return n_; }
  // x = H^-1 b for three columns, each n long, column-major (b and x may be the same).
  void solve(const double* b, double* x);

 private:
  std::size_t n_ = 0;
  std::vector<int> perm_;
  std::vector<int> start_;  // column j's entries: start_[j] .. start_[j + 1] - 1
  std::vector<int> row4_;   // 4 x the row of each entry below the diagonal
  std::vector<double> value_;
  std::vector<double> d_;
  std::vector<double> y_;  // 4 n: the interleaved work rows
};

}  // namespace glossa::mesh
