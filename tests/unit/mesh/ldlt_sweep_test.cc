// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh/ldlt_sweep.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace glossa::mesh {
namespace {

// A random sparse symmetric positive definite matrix: a ring of springs with random chords and
// a small diagonal, like the normal equations of a mesh (the fill-reducing ordering permutes it).
Eigen::SparseMatrix<double> random_spd(int n, std::mt19937& rng) {
  std::uniform_int_distribution<int> any(0, n - 1);
  std::uniform_real_distribution<double> w(0.1, 2.0);
  std::vector<Eigen::Triplet<double>> t;
  auto spring = [&](int a, int b) {
    const double k = w(rng);
    t.emplace_back(a, a, k);
    t.emplace_back(b, b, k);
    t.emplace_back(a, b, -k);
    t.emplace_back(b, a, -k);
  };
  for (int i = 0; i < n; ++i) {
    spring(i, (i + 1) % n);
    t.emplace_back(i, i, 0.01);
  }
  for (int c = 0; c < 2 * n; ++c) {
    const int a = any(rng), b = any(rng);
    if (a != b) spring(a, b);
  }
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(t.begin(), t.end());
  return H;
}

void expect_same_as_eigen(bool uncompressed) {
  std::mt19937 rng(7);
  const int n = 400;
  const Eigen::SparseMatrix<double> H = random_spd(n, rng);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  Eigen::SparseMatrix<double> L = ldlt.matrixL().nestedExpression();
  if (uncompressed) {
    L.uncompress();
    ASSERT_NE(L.innerNonZeroPtr(), nullptr);
  }
  ASSERT_FALSE(ldlt.permutationP().indices().isApprox(Eigen::VectorXi::LinSpaced(n, 0, n - 1)));  // a real permutation
  LdltSweep sweep(static_cast<std::size_t>(n), ldlt.permutationP().indices().data(), L.outerIndexPtr(), L.innerNonZeroPtr(),
                  L.innerIndexPtr(), L.valuePtr(), ldlt.vectorD().data());
  ASSERT_EQ(sweep.rows(), static_cast<std::size_t>(n));
  for (int trial = 0; trial < 3; ++trial) {  // the work rows are reused from solve to solve
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
    Eigen::MatrixXd x(n, 3);
    sweep.solve(b.data(), x.data());
    const Eigen::MatrixXd want = ldlt.solve(b);
    EXPECT_LE((x - want).norm(), 1e-12 * want.norm());
    EXPECT_LE((H * x - b).norm(), 1e-10 * b.norm());
    Eigen::MatrixXd in_place = b;
    sweep.solve(in_place.data(), in_place.data());
    EXPECT_EQ(in_place, x);
  }
}

TEST(LdltSweep, SolvesThreeColumnsAsEigenDoes) { expect_same_as_eigen(false); }
TEST(LdltSweep, ReadsAnUncompressedFactor) { expect_same_as_eigen(true); }

}  // namespace
}  // namespace glossa::mesh
