// SPDX-License-Identifier: GPL-3.0-or-later
// The volume constraint (eq. 13-14, 16): from the unconstrained optimum u* to the nearest
// stationary point of the Lagrangian E(u) + lambda (V(u) - V0).
//
// Stationarity: H u = H u* - lambda G(u), G = dV/du over the free unknowns. Each Newton step
// takes D = H^-1 G at the current guess of G and the lambda that makes V(u* - lambda D) = V0
// (exactly: V is a cubic along D; or, for a small later step, from V's linearisation, kept if
// the volume is then within 1e-3 of the tolerance); it stops when G at the new point is the G
// it used, to the stationarity tolerance.
//
// The solves are what costs. D is linear in G, and G moves little from step to step and frame
// to frame: a frame starts from the last two frames' pairs (G, D) extrapolated (no solve); a
// step needs H^-1 of G's small change only, to the tolerance relative to G, and kept solved
// directions give it where they span the change well enough; one solve adds the part they miss.
#pragma once

#include <array>
#include <vector>

#include "glossa/mesh/deformation.h"
#include "linear_deformation.h"
#include "vertex_rows.h"
#include "volume_sums.h"

namespace glossa::mesh {

// The root of c[0] + c[1] l + c[2] l^2 + c[3] l^3 that Newton's method reaches from the linear
// estimate (the one nearest 0 for the small corrections a frame needs).
double solve_volume_cubic(const double c[4]);

class VolumeNewton {
 public:
  // faces: the mesh's, in vertex indices; the linear part gives their rows.
  VolumeNewton(LinearDeformation& linear, const std::vector<std::array<int, 3>>& faces, double rest_volume, const DeformOptions& options);

  // p: the frame's shape array with the keys placed; its free rows become the constrained
  // optimum's. p_star: the same with u* in the free rows. Fills the report's volume and counts.
  void correct(const Rows& p_star, const Eigen::MatrixXd& ustar, Rows& p, FrameReport& rep);

  // Forgets the frames before: the next frame is solved as the first one is.
  void restart();

  // V of a shape array.
  double volume_of(const Rows& p) const { return volume(lists_, p.data()); }

 private:
  // A gradient G and D = H^-1 G, to within `miss` (a bound on |H D - G|: the norms of the parts
  // of G's changes not followed, added up).
  struct Pair {
    Eigen::MatrixXd G, D;
    double miss = 0;
    double g_norm = 0;  // |G|, kept with G
    double missed() const { return miss / g_norm; }
  };
  // After a step: |g|, the norm of g's change from G, and g . D (V's slope along D there).
  struct StepSums {
    double size, change, along;
  };
  static constexpr int kKept = 24;  // solved directions kept

  LinearDeformation& linear_;
  DeformOptions opt_;
  double V0_;
  FaceLists lists_;             // the faces in rows, for the volume's sums
  FaceLists held_corners_;      // a face once for each corner the keys hold
  CornerRings rings_;           // per free row, the (next, previous) rows of the faces around it
  Pair last_, before_, spare_;  // the last two frames' pairs, and storage for the next
  Eigen::MatrixXd Q_, R_;       // kept directions (orthonormal, flattened n_f x 3) and H^-1 of them
  int nq_ = 0;
  Rows dir_;                // a step's direction D in rows (the key rows stay zero)
  Eigen::MatrixXd change_;  // a step's change of the gradient

  Eigen::MatrixXd timed_solve(const Eigen::MatrixXd& rhs, FrameReport& rep);
  void solve_again(Pair& pair, FrameReport& rep);
  void add_change(Pair& pair, const Eigen::MatrixXd& c, double size, FrameReport& rep);
  static StepSums step_sums(Eigen::MatrixXd& g, const Eigen::MatrixXd& G, const Eigen::MatrixXd& D);
  void free_gradient(const Rows& p, Eigen::MatrixXd& g) const;
  double volume_from_gradient(const Rows& p, const Eigen::MatrixXd& g) const;
};

}  // namespace glossa::mesh
