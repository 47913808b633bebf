// SPDX-License-Identifier: GPL-3.0-or-later
#include "volume_newton.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace glossa::mesh {

double solve_volume_cubic(const double c[4]) {
  double lam = -c[0] / c[1];
  for (int it = 0; it < 60; ++it) {
    const double f = c[0] + lam * (c[1] + lam * (c[2] + lam * c[3]));
    const double df = c[1] + lam * (2 * c[2] + lam * 3 * c[3]);
    if (!(std::abs(df) > 0)) break;
    const double next = lam - f / df;
    const bool done = std::abs(next - lam) <= 1e-15 * std::max(1.0, std::abs(lam));
    lam = next;
    if (done) break;
  }
  return lam;
}

namespace {

Eigen::Map<const Eigen::VectorXd> flat(const Eigen::MatrixXd& m) { return {m.data(), m.size()}; }

}  // namespace

VolumeNewton::VolumeNewton(LinearDeformation& linear, const std::vector<std::array<int, 3>>& faces, double rest_volume,
                           const DeformOptions& options)
    : linear_(linear), opt_(options), V0_(rest_volume) {
  const std::vector<int>& row_of = linear.row_of();
  const int free = static_cast<int>(linear.free_count());
  std::vector<std::array<int, 3>> face_rows = faces;
  for (auto& t : face_rows)
    for (int& v : t) v = row_of[v];
  lists_ = FaceLists(face_rows);
  std::vector<std::array<int, 3>> held;
  for (const auto& t : face_rows)
    for (int v : t)
      if (v >= free) held.push_back(t);
  held_corners_ = FaceLists(held);
  // G's row of a free vertex is 1/6 of the sum over the faces around it of the cross product
  // of the face's next and previous vertices (eq. 14 differentiated), gathered per vertex so
  // that each row is written once.
  std::vector<std::vector<std::array<int, 2>>> around(free);
  for (const auto& t : face_rows)
    for (int j = 0; j < 3; ++j)
      if (t[j] < free) around[t[j]].push_back({t[(j + 1) % 3], t[(j + 2) % 3]});
  rings_ = CornerRings(around);
}

Eigen::MatrixXd VolumeNewton::timed_solve(const Eigen::MatrixXd& rhs, FrameReport& rep) {
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::MatrixXd x = linear_.solve(rhs);
  rep.solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++rep.solves;
  return x;
}

// D for the pair's G by one solve.
void VolumeNewton::solve_again(Pair& pair, FrameReport& rep) {
  pair.D = timed_solve(pair.G, rep);
  pair.miss = 0;
}

// Adds c to pair.G and H^-1 c to pair.D, to within a quarter of the tolerance of pair.G (the
// norm of the part of c not followed is added to pair.miss; only a norm is kept, so the
// common case needs Q'c and R beta, not c - Q beta).
void VolumeNewton::add_change(Pair& pair, const Eigen::MatrixXd& c, double size, FrameReport& rep) {
  const Eigen::Index n = c.size();
  if (Q_.rows() != n) {
    Q_.resize(n, kKept);
    R_.resize(n, kKept);
  }
  Eigen::Map<const Eigen::VectorXd> cv(c.data(), n);
  const auto Qk = Q_.leftCols(nq_);
  Eigen::VectorXd beta = Qk.transpose() * cv;
  Eigen::Map<Eigen::VectorXd> d(pair.D.data(), n);
  pair.G += c;
  pair.g_norm = size;
  // Q is orthonormal to rounding: the part of c it misses has |c|^2 - |beta|^2 for its square.
  const double left = std::sqrt(std::max(0.0, cv.squaredNorm() - beta.squaredNorm()));
  if (left <= 0.25 * opt_.stationarity_tolerance * size) {
    d += R_.leftCols(nq_) * beta;
    pair.miss += left;
    return;
  }
  // A new direction must be orthogonal to the kept ones to rounding: project twice
  // (Gram-Schmidt, twice is enough).
  Eigen::VectorXd rest_of_c = cv - Qk * beta;
  const Eigen::VectorXd again = Qk.transpose() * rest_of_c;
  rest_of_c -= Qk * again;
  beta += again;
  const double missed = rest_of_c.norm();
  d += R_.leftCols(nq_) * beta;
  int slot = nq_;  // when full, the new direction replaces the one this change needs least
  if (nq_ < kKept)
    ++nq_;
  else
    beta.cwiseAbs().minCoeff(&slot);
  Q_.col(slot) = rest_of_c / missed;
  const Eigen::MatrixXd q = Eigen::Map<const Eigen::MatrixXd>(Q_.col(slot).data(), c.rows(), 3);
  const Eigen::MatrixXd r = timed_solve(q, rep);
  R_.col(slot) = Eigen::Map<const Eigen::VectorXd>(r.data(), n);
  d += missed * R_.col(slot);
}

// g becomes its change from G; in the same pass |g|, the change's norm and g . D, each in four
// partial sums added in a fixed order.
VolumeNewton::StepSums VolumeNewton::step_sums(Eigen::MatrixXd& g, const Eigen::MatrixXd& G, const Eigen::MatrixXd& D) {
  const Eigen::Index n = g.size();
  double* x = g.data();
  const double *y = G.data(), *d = D.data();
  double s[4] = {}, c[4] = {}, a[4] = {};
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4)
    for (int j = 0; j < 4; ++j) {
      const double gi = x[i + j], ci = gi - y[i + j];
      s[j] += gi * gi;
      c[j] += ci * ci;
      a[j] += gi * d[i + j];
      x[i + j] = ci;
    }
  for (int j = 0; i < n; ++i, ++j) {
    const double gi = x[i], ci = gi - y[i];
    s[j] += gi * gi;
    c[j] += ci * ci;
    a[j] += gi * d[i];
    x[i] = ci;
  }
  auto sum = [](const double* t) { return (t[0] + t[1]) + (t[2] + t[3]); };
  return {std::sqrt(sum(s)), std::sqrt(sum(c)), sum(a)};
}

void VolumeNewton::free_gradient(const Rows& p, Eigen::MatrixXd& g) const {
  g.resize(linear_.free_count(), 3);
  rings_.gradient(p.data(), g.col(0).data(), g.col(1).data(), g.col(2).data());
}

// The volume from the free rows' gradient g at p (Euler: a cubic form V has p . dV/dp = 3V).
// Each face's corners add up to 3 V_face; the free rows give the free corners, and the held
// corners' faces the rest: a few dozen faces instead of a pass over all of them.
double VolumeNewton::volume_from_gradient(const Rows& p, const Eigen::MatrixXd& g) const {
  const Eigen::Index nf = g.rows();
  return ((p.topRows(nf).leftCols<3>().array() * g.array()).sum() + volume(held_corners_, p.data())) / 3;
}

void VolumeNewton::restart() {
  last_.G.resize(0, 0);
  before_.G.resize(0, 0);
  nq_ = 0;
}

void VolumeNewton::correct(const Rows& p_star, const Eigen::MatrixXd& ustar, Rows& p, FrameReport& rep) {
  const Eigen::Index nf = ustar.rows();
  // The frame's pair is built in the storage of the one dropped last frame (no allocation).
  Pair pair = std::move(spare_);
  if (last_.G.rows() == nf && before_.G.rows() == nf) {
    pair.G = 2 * last_.G - before_.G;
    pair.D = 2 * last_.D - before_.D;
    pair.miss = 2 * last_.miss + before_.miss;
    pair.g_norm = pair.G.norm();
  } else if (last_.G.rows() == nf) {
    pair = last_;
  } else {
    free_gradient(p_star, pair.G);
    pair.g_norm = pair.G.norm();
    solve_again(pair, rep);
  }
  if (dir_.rows() != p_star.rows()) dir_.setZero(p_star.rows(), kRowStride);
  // The first step takes lambda from the cubic. A later step after a small one (the gradient
  // moved by less than kLinear) shifts the shape by a small fraction of the volume correction,
  // so V along it is linear to far below the tolerance (the rest is of the order of that
  // fraction squared: ~1e-13 relative here), and its lambda comes from V's linearisation at
  // the last shape, whose gradient the convergence test has just computed: no pass over the
  // faces. Such a step is accepted only if the volume, computed exactly (from the gradient at
  // its shape, which the convergence test needs anyway), is within 1e-3 of the tolerance;
  // otherwise it is taken again along the same direction with the cubic.
  constexpr double kLinear = 1e-3;
  double lam = 0, lam_before = 0, residual = 0, along_before = 0;  // residual: V - V0 at the last shape
  bool linear_ok = false, volume_done = false;
  for (int step = 0; step < opt_.max_newton; ++step) {
    if (pair.missed() > 0.5 * opt_.stationarity_tolerance) solve_again(pair, rep);
    const bool linear = linear_ok;
    if (!linear) {
      put_free(pair.D, dir_);
      double c[4];  // V(p* - lambda D) - V0 as a cubic in lambda
      volume_cubic(lists_, p_star.data(), dir_.data(), c);
      c[0] -= V0_;
      if (!(std::abs(c[1]) > 0)) {
        put_free(ustar, p);
        break;
      }
      lam = solve_volume_cubic(c);
      ++rep.cubic_steps;
      residual = c[0] + lam * (c[1] + lam * (c[2] + lam * c[3]));
    } else {
      // G . (u_before - u) = V0 - V_before, with u = u* - lambda D over the free unknowns.
      const double along = flat(pair.G).dot(flat(pair.D));
      if (!(std::abs(along) > 0)) break;
      lam = (lam_before * along_before + residual) / along;
      residual = 0;  // to the linearisation's accuracy
    }
    put_free(ustar, -lam, pair.D, p);
    rep.newton_steps = step + 1;
    free_gradient(p, change_);
    const double volume_here = linear ? volume_from_gradient(p, change_) : 0.0;
    const StepSums sums = step_sums(change_, pair.G, pair.D);
    const double size = sums.size, moved = sums.change / size;
    if (moved + pair.missed() <= opt_.stationarity_tolerance) {
      if (!linear) break;
      rep.volume = volume_here;
      volume_done = std::abs(rep.volume - V0_) <= 1e-3 * opt_.volume_tolerance * std::abs(V0_);
      if (volume_done) break;
      linear_ok = false;  // again along this direction, with the cubic
      continue;
    }
    // The gradient at this shape along this step's direction, for the next step's lambda.
    along_before = sums.along;
    lam_before = lam;
    linear_ok = moved <= kLinear;
    add_change(pair, change_, size, rep);
  }
  if (!volume_done) rep.volume = volume_of(p);
  spare_ = std::move(before_);
  before_ = std::move(last_);
  last_ = std::move(pair);
}

}  // namespace glossa::mesh
