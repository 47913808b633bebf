// SPDX-License-Identifier: GPL-3.0-or-later
// The deformer's shape arrays: one row per vertex in the volume sums' layout (x y z x y, see
// volume_sums.h) and a spare row at the end (the sums read one double past the last vertex).
// The free vertices come first, in unknown order, then the ones the keys hold: a Newton step's
// free rows are then one block, and a row below the free count is the unknown's index.
#pragma once

#include <Eigen/Core>

#include "volume_sums.h"

namespace glossa::mesh {

using Rows = Eigen::Matrix<double, Eigen::Dynamic, kRowStride, Eigen::RowMajor>;

inline void set_row(Rows& q, Eigen::Index r, double x, double y, double z) {
  double* row = q.data() + kRowStride * r;
  row[0] = row[3] = x;
  row[1] = row[4] = y;
  row[2] = z;
}

// The free rows from the unknowns u (n_f x 3).
inline void put_free(const Eigen::MatrixXd& u, Rows& q) {
  for (Eigen::Index i = 0; i < u.rows(); ++i) set_row(q, i, u(i, 0), u(i, 1), u(i, 2));
}

// The free rows from u + s d.
inline void put_free(const Eigen::MatrixXd& u, double s, const Eigen::MatrixXd& d, Rows& q) {
  for (Eigen::Index i = 0; i < u.rows(); ++i) set_row(q, i, u(i, 0) + s * d(i, 0), u(i, 1) + s * d(i, 1), u(i, 2) + s * d(i, 2));
}

}  // namespace glossa::mesh
