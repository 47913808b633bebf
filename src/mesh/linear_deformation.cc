// SPDX-License-Identifier: GPL-3.0-or-later
#include "linear_deformation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "bending_rows.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

LinearDeformation::LinearDeformation(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                                     const std::array<std::size_t, 3>& keys, double handle_radius, double bending_length)
    : faces_(faces) {
  const std::size_t N = rest.size(), M = faces.size();
  // A (3M x N) and B (3M x 3): row 3i + j of triangle i, for each coordinate r alike.
  B_ = Eigen::MatrixXd::Zero(3 * M, 3);
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t i = 0; i < M; ++i) {
    const auto& t = faces[i];
    for (int s : t)
      if (s < 0 || static_cast<std::size_t>(s) >= N) throw Error("face " + std::to_string(i) + " names a vertex out of range");
    const Eigen::Vector3d p1(rest[t[0]].data()), p2(rest[t[1]].data()), p3(rest[t[2]].data());
    const Eigen::Vector3d n = (p2 - p1).cross(p3 - p1);
    const double area2 = n.norm();
    const double scale = std::max({(p2 - p1).norm(), (p3 - p1).norm(), (p3 - p2).norm()});
    if (!(area2 > 1e-12 * scale * scale) || !std::isfinite(area2))
      throw Error("rest face " + std::to_string(i) + " is degenerate (no area): the deformation of a triangle needs its normal");
    Eigen::Matrix3d P;  // eq. 7
    P.col(0) = p2 - p1;
    P.col(1) = p3 - p1;
    P.col(2) = n / area2;  // p4 - p1, eq. 6
    const Eigen::Matrix3d Pi = P.inverse();
    pinv_.push_back(Pi);
    // Row j of triangle i: Q[j] = Pi(0,j)(b - a) + Pi(1,j)(c - a) + Pi(2,j)(d - a), d the fourth
    // vertex. d appears in no other triangle, so the best d for any a, b, c removes the
    // component of the residual along w = Pi(2, .): the block becomes (I - w w'/w'w) [rows].
    const Eigen::Vector3d w(Pi(2, 0), Pi(2, 1), Pi(2, 2));
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - w * w.transpose() / w.squaredNorm();
    Eigen::Matrix3d L;  // columns: a, b, c
    for (int j = 0; j < 3; ++j) {
      L(j, 1) = Pi(0, j);
      L(j, 2) = Pi(1, j);
      L(j, 0) = -(Pi(0, j) + Pi(1, j) + Pi(2, j)) + Pi(2, j);  // d - a contributes -a; d itself is eliminated
    }
    // With d = a + delta the residual is L x + w delta - e_r; eliminating delta projects both.
    const Eigen::Matrix3d PL = proj * L;
    for (int j = 0; j < 3; ++j) {
      const int row = static_cast<int>(3 * i) + j;
      for (int q = 0; q < 3; ++q)
        if (PL(j, q) != 0) trip.emplace_back(row, t[q], PL(j, q));
      for (int r = 0; r < 3; ++r) B_(row, r) = proj(j, r);
    }
  }
  // The smooth model's bending rows, which vanish at rest (B: the rows times the rest positions).
  const bool smooth = bending_length > 0;
  const std::vector<double> lumped = lumped_areas(rest, faces);
  patches_ = geodesic_patches(rest, faces, lumped, keys, handle_radius);
  for (int k = 0; k < 3; ++k)
    for (std::size_t v : patches_[k]) patch_area_[k] += lumped[v];
  if (smooth) {
    std::vector<double> stiffness(N, 1.0);
    if (handle_radius > 0)  // a patch, not the key vertex alone
      for (const auto& patch : patches_)
        for (std::size_t v : patch) stiffness[v] = kPlateStiffness;
    append_bending_rows(rest, faces, lumped, bending_length, stiffness, static_cast<int>(3 * M), trip);
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(3 * M + (smooth ? N : 0)), static_cast<Eigen::Index>(N));
  A.setFromTriplets(trip.begin(), trip.end());
  if (smooth) {
    Eigen::MatrixXd R(N, 3);
    for (std::size_t v = 0; v < N; ++v) R.row(v) = Eigen::Vector3d(rest[v].data()).transpose();
    smooth_rows_ = A.bottomRows(static_cast<Eigen::Index>(N));
    smooth_rest_ = smooth_rows_ * R;
    B_.conservativeResize(A.rows(), 3);
    B_.bottomRows(static_cast<Eigen::Index>(N)) = smooth_rest_;
  }

  // The paper's model carries each patch rigidly translated; the smooth one holds the key alone,
  // its patch stiffer in the bending rows.
  const std::array<std::vector<std::size_t>, 3> keys_alone{{{keys[0]}, {keys[1]}, {keys[2]}}};
  handles_ = handles_of(rest, keys, smooth ? keys_alone : patches_);
  std::vector<char> held(N, 0);
  for (const Handle& h : handles_) held[h.vertex] = 1;
  for (std::size_t u = 0; u < N; ++u)
    if (!held[u]) unknown_of_.push_back(static_cast<int>(u));
  row_of_.assign(N, -1);
  for (std::size_t f = 0; f < unknown_of_.size(); ++f) row_of_[unknown_of_[f]] = static_cast<int>(f);
  int next_row = static_cast<int>(unknown_of_.size());
  for (std::size_t v = 0; v < N; ++v)
    if (row_of_[v] < 0) row_of_[v] = next_row++;

  // Column selections of A. A handle vertex sits at its key's target plus its rest offset, so
  // the handle columns fold into three key columns (Ak) and a constant moved into B.
  Eigen::SparseMatrix<double> Sf(N, free_count()), Sk(N, 3);
  std::vector<Eigen::Triplet<double>> tf, tk;
  Eigen::MatrixXd offsets = Eigen::MatrixXd::Zero(N, 3);
  for (std::size_t j = 0; j < unknown_of_.size(); ++j) tf.emplace_back(unknown_of_[j], static_cast<int>(j), 1.0);
  for (const Handle& h : handles_) {
    tk.emplace_back(static_cast<int>(h.vertex), h.key, 1.0);
    offsets.row(h.vertex) = h.offset.transpose();
  }
  Sf.setFromTriplets(tf.begin(), tf.end());
  Sk.setFromTriplets(tk.begin(), tk.end());
  Af_ = A * Sf;
  Ak_ = A * Sk;
  B_ -= A * offsets;
  const Eigen::SparseMatrix<double> H = Eigen::SparseMatrix<double>(Af_.transpose()) * Af_;
  ldlt_.compute(H);
  if (ldlt_.info() != Eigen::Success)
    throw Error("the deformation's normal equations cannot be factored (a part of the mesh not connected to the keys?)");
  const auto& Lf = ldlt_.matrixL().nestedExpression();
  sweep_ = LdltSweep(Lf.rows(), ldlt_.permutationP().indices().data(), Lf.outerIndexPtr(), Lf.innerNonZeroPtr(), Lf.innerIndexPtr(),
                     Lf.valuePtr(), ldlt_.vectorD().data());
  Z0_ = ldlt_.solve(Eigen::MatrixXd(Af_.transpose() * B_));
  Zk_ = ldlt_.solve(Eigen::MatrixXd(Eigen::SparseMatrix<double>(Af_.transpose()) * Ak_));
}

void LinearDeformation::place_keys(const Eigen::Matrix3d& X, Rows& q) const {
  const auto rows = static_cast<Eigen::Index>(vertices() + 1);
  if (q.rows() != rows) q.setZero(rows, kRowStride);
  for (const Handle& h : handles_) {
    const Eigen::Vector3d at = X.row(h.key).transpose() + h.offset;
    set_row(q, row_of_[h.vertex], at.x(), at.y(), at.z());
  }
}

Eigen::MatrixXd LinearDeformation::unconstrained_plain(const Eigen::Matrix3d& X) const {
  return ldlt_.solve(Eigen::MatrixXd(Af_.transpose() * (B_ - Ak_ * X)));
}

double LinearDeformation::energy_of(const std::vector<std::array<double, 3>>& p) const {
  double e = 0;
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const auto& t = faces_[i];
    const Eigen::Matrix3d& Pi = pinv_[i];
    for (int r = 0; r < 3; ++r) {
      // Q_r = [pb - pa, pc - pa, d - pa] Pi; the best d makes sum_j (alpha_j + w_j d - delta_rj)^2 least.
      const double pa = p[t[0]][r], pb = p[t[1]][r], pc = p[t[2]][r];
      double alpha[3], w[3], num = 0, den = 0;
      for (int j = 0; j < 3; ++j) {
        alpha[j] = Pi(0, j) * (pb - pa) + Pi(1, j) * (pc - pa) - Pi(2, j) * pa - (r == j ? 1.0 : 0.0);
        w[j] = Pi(2, j);
        num += w[j] * alpha[j];
        den += w[j] * w[j];
      }
      const double d = den > 0 ? -num / den : 0;
      for (int j = 0; j < 3; ++j) e += 0.5 * (alpha[j] + w[j] * d) * (alpha[j] + w[j] * d);
    }
  }
  if (smooth_rows_.rows() > 0) {
    Eigen::MatrixXd P(p.size(), 3);
    for (std::size_t v = 0; v < p.size(); ++v) P.row(v) = Eigen::Vector3d(p[v].data()).transpose();
    e += 0.5 * (smooth_rows_ * P - smooth_rest_).squaredNorm();
  }
  return e;
}

}  // namespace glossa::mesh
