// SPDX-License-Identifier: GPL-3.0-or-later
// The deformation energy with the keys fixed and no volume constraint (eq. 5-12, 15), as one
// factored least-squares problem.
//
// Each rest triangle (p1, p2, p3) gets a fourth vertex p4 = p1 + unit normal (eq. 6); its
// deformation is Q = P^ P^-1 with P = [p2-p1, p3-p1, p4-p1] (eq. 7-9), and the energy is
// E = 1/2 sum ||Q_i - I||^2 (eq. 10-11). A fourth vertex appears in one triangle only, so it
// is eliminated in closed form: E = 1/2 ||A u - B||^2 over the mesh vertices alone (eq. 15),
// the same A for x, y and z. The vertices the keys carry (eq. 12) are fixed: their columns
// move to the right-hand side (Ak), and the free ones' normal equations H = Af'Af are factored
// once. The unconstrained solution is linear in the key targets X (3 x 3, row k: key k):
// u* = H^-1 Af'(B - Ak X) = Z0 - Zk X, precomputed, so a frame needs no solve for it.
//
// The smooth model (bending_length > 0) appends one bending row per vertex (bending_rows.h),
// for x, y and z alike: the same A, the same structure, a wider band in H. There the keys hold
// their vertices alone and each key's patch is stiffened in those rows; in the paper's model
// the patch vertices are held, rigidly translated with their key.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "key_handles.h"
#include "ldlt_sweep.h"
#include "vertex_rows.h"

namespace glossa::mesh {

class LinearDeformation {
 public:
  // Throws glossa::Error on a face out of range, a degenerate rest face, overlapping handles
  // or normal equations that cannot be factored. handle_radius: mm of surface (key_handles.h).
  LinearDeformation(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                    const std::array<std::size_t, 3>& keys, double handle_radius, double bending_length = 0);

  std::size_t vertices() const { return row_of_.size(); }
  Eigen::Index free_count() const { return static_cast<Eigen::Index>(unknown_of_.size()); }
  // vertex -> row of the shape arrays (vertex_rows.h)
  const std::vector<int>& row_of() const { return row_of_; }
  const std::vector<Handle>& handles() const { return handles_; }
  const std::array<std::vector<std::size_t>, 3>& patches() const { return patches_; }
  const std::array<double, 3>& patch_areas() const { return patch_area_; }  // mm^2, their lumped areas

  // u* for the key targets X: the unconstrained optimum over the free vertices (n_f x 3).
  void unconstrained(const Eigen::Matrix3d& X, Eigen::MatrixXd& u) const {
    u = Z0_;
    u.noalias() -= Zk_ * X;
  }
  // The rows the keys hold: each handle vertex at its key's target plus its rest offset. The
  // shape array is sized (and zeroed) first if it is not yet.
  void place_keys(const Eigen::Matrix3d& X, Rows& q) const;

  // H^-1 of three columns (n_f x 3), in one sweep over the factor for all three.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) {
    Eigen::MatrixXd x(rhs.rows(), 3);
    sweep_.solve(rhs.data(), x.data());
    return x;
  }
  // The same through Eigen's own solver, and u* from scratch: the plain path.
  Eigen::MatrixXd solve_plain(const Eigen::MatrixXd& rhs) const { return ldlt_.solve(rhs); }
  Eigen::MatrixXd unconstrained_plain(const Eigen::Matrix3d& X) const;

  // E (eq. 11) of the free unknowns u with the keys at X.
  double energy(const Eigen::MatrixXd& u, const Eigen::Matrix3d& X) const {
    const Eigen::MatrixXd res = Af_ * u + Ak_ * X - B_;
    return 0.5 * res.squaredNorm();
  }
  // E of any vertex positions, each fourth vertex chosen optimally for them.
  double energy_of(const std::vector<std::array<double, 3>>& p) const;

 private:
  std::vector<std::array<int, 3>> faces_;
  std::vector<Eigen::Matrix3d> pinv_;                // P^-1 per face (eq. 9)
  std::array<std::vector<std::size_t>, 3> patches_;  // each key's patch (key_handles.h), the key first
  std::array<double, 3> patch_area_{};
  std::vector<Handle> handles_;
  Eigen::SparseMatrix<double> smooth_rows_;  // the smooth model's rows (bending_rows.h); none in the paper's
  Eigen::MatrixXd smooth_rest_;              // they times the rest positions
  std::vector<int> unknown_of_;              // unknown -> vertex
  std::vector<int> row_of_;                  // vertex -> row: the unknowns first, then the held vertices
  Eigen::SparseMatrix<double> Af_, Ak_;      // A's columns: the free vertices, the three keys
  Eigen::MatrixXd B_;                        // 3M (+ N bending rows) x 3, with the handles' rest offsets moved in
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  LdltSweep sweep_;          // the factor, laid out for three right-hand sides
  Eigen::MatrixXd Z0_, Zk_;  // n_f x 3 each
};

}  // namespace glossa::mesh
