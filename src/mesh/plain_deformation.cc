// SPDX-License-Identifier: GPL-3.0-or-later
#include "plain_deformation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "volume_newton.h"

namespace glossa::mesh {

namespace {

Eigen::Vector3d at(const Rows& q, int row) { return {q(row, 0), q(row, 1), q(row, 2)}; }

// eq. 14, face by face.
double plain_volume(const Rows& q, const std::vector<std::array<int, 3>>& face_rows) {
  double v = 0;
  for (const auto& t : face_rows) v += at(q, t[0]).dot(at(q, t[1]).cross(at(q, t[2])));
  return v / 6;
}

// dV/du over the free rows: each corner's share is 1/6 of (next x previous).
Eigen::MatrixXd plain_gradient(const Rows& q, const std::vector<std::array<int, 3>>& face_rows, Eigen::Index free) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(free, 3);
  for (const auto& t : face_rows)
    for (int j = 0; j < 3; ++j)
      if (t[j] < free) g.row(t[j]) += at(q, t[(j + 1) % 3]).cross(at(q, t[(j + 2) % 3])).transpose() / 6;
  return g;
}

// V(q - lambda d) as c[0] + c[1] lambda + c[2] lambda^2 + c[3] lambda^3, face by face.
void plain_cubic(const Rows& q, const Rows& d, const std::vector<std::array<int, 3>>& face_rows, double c[4]) {
  c[0] = c[1] = c[2] = c[3] = 0;
  for (const auto& t : face_rows) {
    const Eigen::Vector3d a = at(q, t[0]), b = at(q, t[1]), e = at(q, t[2]);
    const Eigen::Vector3d da = at(d, t[0]), db = at(d, t[1]), de = at(d, t[2]);
    c[0] += a.dot(b.cross(e));
    c[1] -= da.dot(b.cross(e)) + a.dot(db.cross(e)) + a.dot(b.cross(de));
    c[2] += a.dot(db.cross(de)) + da.dot(b.cross(de)) + da.dot(db.cross(e));
    c[3] -= da.dot(db.cross(de));
  }
  for (int k = 0; k < 4; ++k) c[k] /= 6;
}

}  // namespace

Rows plain_deformation(const LinearDeformation& linear, const std::vector<std::array<int, 3>>& faces, const Eigen::Matrix3d& X, double V0,
                       bool preserve_volume, FrameReport& rep) {
  const std::vector<int>& row_of = linear.row_of();
  std::vector<std::array<int, 3>> face_rows = faces;
  for (auto& t : face_rows)
    for (int& v : t) v = row_of[v];
  const Eigen::Index free = linear.free_count();
  Rows q, star, dir;
  linear.place_keys(X, q);
  star = q;
  dir.setZero(q.rows(), q.cols());
  const Eigen::MatrixXd ustar = linear.unconstrained_plain(X);
  put_free(ustar, star);
  Eigen::MatrixXd u = ustar;
  put_free(u, q);
  if (preserve_volume) {
    for (int step = 0; step < 100; ++step) {
      const Eigen::MatrixXd D = linear.solve_plain(plain_gradient(q, face_rows, free));
      ++rep.solves;
      put_free(D, dir);
      double c[4];
      plain_cubic(star, dir, face_rows, c);
      c[0] -= V0;
      const double lam = solve_volume_cubic(c);
      ++rep.cubic_steps;
      const Eigen::MatrixXd next = ustar - lam * D;
      const double moved = (next - u).cwiseAbs().maxCoeff();
      u = next;
      put_free(u, q);
      rep.newton_steps = step + 1;
      if (moved <= 1e-12) break;
    }
  }
  rep.volume = plain_volume(q, face_rows);
  rep.energy = linear.energy(u, X);
  return q;
}

}  // namespace glossa::mesh
