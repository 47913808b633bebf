// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/deformation.h"

#include <cmath>

#include <Eigen/Dense>

#include "../test_util.h"
#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/key_placement.h"
#include "glossa/mesh/loft.h"

namespace glossa::mesh {
namespace {

using Vec = std::array<double, 3>;

struct Arrays {
  std::vector<Vec> v;
  std::vector<std::array<int, 3>> f;
};

Arrays arrays_of(const Mesh& m) {
  MeshArrays x = to_arrays(m);
  return {x.vertices, x.faces};
}

// The largest coordinate difference between p and q moved by shift.
double farthest(const std::vector<Vec>& p, const std::vector<Vec>& q, const Vec& shift = {0, 0, 0}) {
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[i][c] - q[i][c] - shift[c]));
  return worst;
}

Arrays default_tongue(KeyVertices& keys) {
  Mesh m = loft_contours(read_contours(std::string(GLOSSA_SOURCE_DIR) + "/data/tongue/badin_tongue.contours"), 18, "tongue");
  keys = keys_along_midline(m, {10, 30, 50}, 3.0);
  return arrays_of(m);
}

TEST(Deformation, KeysOnTargetVolumeExactRestGivesRest) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  TongueDeformer d(a.v, a.f, k.index);
  std::vector<Vec> out;
  std::array<Vec, 3> rest_targets{a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  FrameReport r = d.deform(rest_targets, out);
  EXPECT_LT(farthest(out, a.v), 1e-6);
  EXPECT_LT(r.energy, 1e-18);
  // Move the tip up 4 mm and the dorsum back 3 mm.
  std::array<Vec, 3> t = rest_targets;
  t[0][1] += 4;
  t[2][0] -= 3;
  r = d.deform(t, out);
  for (int j = 0; j < 3; ++j)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[k.index[j]][c], t[j][c], 1e-6);
  EXPECT_LE(std::abs(r.volume - d.rest_volume()) / d.rest_volume(), 1e-9);
  EXPECT_NEAR(d.energy_of(out), r.energy, 1e-9 * std::max(1.0, r.energy));
  // Without the constraint the volume moves, and the energy is lower.
  TongueDeformer free(a.v, a.f, k.index, DeformOptions{false});
  std::vector<Vec> out2;
  FrameReport r2 = free.deform(t, out2);
  EXPECT_GT(std::abs(r2.volume - d.rest_volume()) / d.rest_volume(), 1e-4);
  EXPECT_LE(r2.energy, r.energy);
}

// The smooth model: rest gives rest; a translation of all three keys translates the mesh with
// no energy (both terms see only the displacement's variation); moved keys exact, volume exact,
// and the bending costs energy that the paper's model does not pay.
TEST(Deformation, SmoothModelKeysExactVolumeExactTranslationFree) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  DeformOptions o;
  o.bending_length = kSmoothBendingLength;
  TongueDeformer d(a.v, a.f, k.index, o);
  std::vector<Vec> out;
  std::array<Vec, 3> t{a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  FrameReport r = d.deform(t, out);
  EXPECT_LT(farthest(out, a.v), 1e-6);
  EXPECT_LT(r.energy, 1e-18);
  const Vec shift{2, -1, 0.5};
  for (auto& p : t) p = {p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]};
  r = d.deform(t, out);
  EXPECT_LT(farthest(out, a.v, shift), 1e-6);
  EXPECT_LT(r.energy, 1e-12);
  t = {a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  t[0][1] += 4;
  t[2][0] -= 3;
  r = d.deform(t, out);
  for (int j = 0; j < 3; ++j)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out[k.index[j]][c], t[j][c]);
  EXPECT_LE(std::abs(r.volume - d.rest_volume()) / d.rest_volume(), 1e-9);
  EXPECT_NEAR(d.energy_of(out), r.energy, 1e-9 * std::max(1.0, r.energy));
  TongueDeformer paper(a.v, a.f, k.index);
  EXPECT_GT(d.energy_of(out), paper.energy_of(out));  // the bending's share
  std::vector<Vec> out2;
  paper.deform(t, out2);
  EXPECT_GT(d.energy_of(out2), r.energy);  // the paper's shape is no optimum of the smooth energy
}

// An icosahedron-like closed mesh: a dense penalty solve of the same constrained problem as a
// reference. Ours must reach an energy no higher (to rounding).
TEST(Deformation, EnergyNoHigherThanADensePenaltySolve) {
  ContourStack s;
  for (int k = 0; k < 4; ++k) {
    Contour c;
    for (int i = 0; i < 6; ++i) {
      const double a = 2 * std::acos(-1.0) * i / 6;
      const double r = 3.0 + (k == 1 || k == 2 ? 1.0 : 0.0);
      c.points.push_back({2.0 * k, r * std::cos(a), r * std::sin(a)});
    }
    s.contours.push_back(c);
  }
  s.first_apex = {Vec3{-2, 0, 0}};
  s.last_apex = {Vec3{8, 0, 0}};
  Arrays a = arrays_of(loft_contours(s, 6, "small"));
  const std::array<std::size_t, 3> keys{0, 9, 20};
  for (double bending : {0.0, 2.0}) {  // the paper's model, the smooth one
    SCOPED_TRACE(bending);
    DeformOptions o;
    o.bending_length = bending;
    TongueDeformer d(a.v, a.f, keys, o);
    std::array<Vec, 3> t{a.v[0], a.v[9], a.v[20]};
    t[0][1] += 1.5;
    t[2][2] -= 1.0;
    std::vector<Vec> ours;
    FrameReport r = d.deform(t, ours);

    // Reference: minimise E(p) + mu/2 (V(p) - V0)^2 over the free vertices by Gauss-Newton with
    // a numerical gradient of E (E's fourth vertices eliminated by energy_of).
    const std::size_t N = a.v.size();
    std::vector<Vec> p = a.v;
    for (int j = 0; j < 3; ++j) p[keys[j]] = t[j];
    const double V0 = d.rest_volume(), mu = 1e6;
    auto objective = [&](const std::vector<Vec>& q) {
      const double dv = mesh_volume(q, a.f) - V0;
      return d.energy_of(q) + 0.5 * mu * dv * dv;
    };
    std::vector<int> free;
    for (std::size_t i = 0; i < N; ++i)
      if (i != keys[0] && i != keys[1] && i != keys[2]) free.push_back(static_cast<int>(i));
    const int n = static_cast<int>(free.size()) * 3;
    for (int it = 0; it < 60; ++it) {  // Newton with a finite-difference Hessian
      Eigen::VectorXd g(n);
      Eigen::MatrixXd H(n, n);
      const double h = 1e-4;
      auto at = [&](int i) -> double& { return p[free[i / 3]][i % 3]; };
      const double f0 = objective(p);
      for (int i = 0; i < n; ++i) {
        const double x = at(i);
        at(i) = x + h;
        const double fp = objective(p);
        at(i) = x - h;
        const double fm = objective(p);
        at(i) = x;
        g(i) = (fp - fm) / (2 * h);
        H(i, i) = (fp - 2 * f0 + fm) / (h * h);
        for (int j = 0; j < i; ++j) {
          const double y = at(j);
          at(i) = x + h;
          at(j) = y + h;
          const double fpp = objective(p);
          at(j) = y - h;
          const double fpm = objective(p);
          at(i) = x - h;
          const double fmm = objective(p);
          at(j) = y + h;
          const double fmp = objective(p);
          at(i) = x;
          at(j) = y;
          H(i, j) = H(j, i) = (fpp - fpm - fmp + fmm) / (4 * h * h);
        }
      }
      const Eigen::VectorXd step = H.ldlt().solve(-g);
      for (int i = 0; i < n; ++i) at(i) += step(i);
      if (step.norm() < 1e-10) break;
    }
    const double ref = d.energy_of(p);
    EXPECT_LE(r.energy, ref + 1e-6 * std::max(1.0, ref)) << "ours " << r.energy << ", reference " << ref;
    EXPECT_LE(std::abs(r.volume - V0) / V0, 1e-9);
  }
}

// Frames start from the previous ones (extrapolated gradients, kept directions): a sequence
// must give what each frame gives alone, to well below the output's precision.
TEST(Deformation, FramesInSequenceAgreeWithFramesAlone) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  TongueDeformer seq(a.v, a.f, k.index);
  std::array<Vec, 3> rest{a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  double worst = 0;
  int solves = 0;
  for (int i = 0; i < 60; ++i) {
    std::array<Vec, 3> t = rest;
    t[0][1] += 5 * std::sin(0.1 * i);
    t[1][0] -= 3 * std::sin(0.07 * i);
    t[2][1] -= 2 * std::sin(0.13 * i);
    std::vector<Vec> in_seq, alone;
    solves += seq.deform(t, in_seq).solves;
    TongueDeformer fresh(a.v, a.f, k.index);
    fresh.deform(t, alone);
    for (std::size_t v = 0; v < alone.size(); ++v)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(in_seq[v][c] - alone[v][c]));
  }
  EXPECT_LT(worst, 1e-5) << "mm";
  EXPECT_LT(solves, 60) << "the kept directions should spare most solves";
}

// With a handle radius, the surface around each key moves with it, untouched by rotation.
// Later Newton steps take lambda from the volume's linearisation; a jump of the keys (here up
// to 12 mm between frames, every other frame) makes that too coarse, and the step is taken
// again with the cubic. Either way each frame's volume is the rest volume to 1e-12 and the
// shape is the one a fresh solve of that frame alone gives.
TEST(Deformation, JumpingKeysKeepTheVolumeAndTheSolution) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  TongueDeformer seq(a.v, a.f, k.index);
  const double v0 = seq.rest_volume();
  std::array<Vec, 3> rest{a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  double worst = 0, worst_volume = 0;
  int linearised = 0, cubic_again = 0;  // frames with a later step of each kind
  for (int i = 0; i < 40; ++i) {
    std::array<Vec, 3> t = rest;
    const double jump = i % 2 ? 6.0 : -6.0;
    t[0][1] += jump + 0.2 * i;
    t[1][0] -= 0.5 * jump;
    t[2][1] += 0.1 * i - 0.3 * jump;
    std::vector<Vec> in_seq, alone;
    const FrameReport r = seq.deform(t, in_seq);
    worst_volume = std::max(worst_volume, std::abs(r.volume - v0) / v0);
    linearised += r.cubic_steps < r.newton_steps;
    cubic_again += r.cubic_steps > 1;
    EXPECT_NEAR(mesh_volume(in_seq, a.f), r.volume, 1e-12 * v0);
    TongueDeformer fresh(a.v, a.f, k.index);
    fresh.deform(t, alone);
    for (std::size_t v = 0; v < alone.size(); ++v)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(in_seq[v][c] - alone[v][c]));
  }
  EXPECT_LE(worst_volume, 1e-12);
  EXPECT_LT(worst, 1e-5) << "mm";
  EXPECT_GT(linearised, 0);
  EXPECT_GT(cubic_again, 0);
}

TEST(Deformation, HandlePatchesTranslateWithTheirKeys) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  DeformOptions opt;
  opt.handle_radius = 6;
  TongueDeformer d(a.v, a.f, k.index, opt);
  std::array<Vec, 3> t{a.v[k.index[0]], a.v[k.index[1]], a.v[k.index[2]]};
  t[0][1] += 4;
  t[1][0] -= 2;
  std::vector<Vec> out;
  const FrameReport r = d.deform(t, out);
  EXPECT_LE(std::abs(r.volume - d.rest_volume()) / d.rest_volume(), 1e-9);
  int carried = 0;
  for (int j = 0; j < 3; ++j) {
    const Vec& key = a.v[k.index[j]];
    for (std::size_t v = 0; v < a.v.size(); ++v) {
      double dist2 = 0;
      for (int c = 0; c < 3; ++c) dist2 += std::pow(a.v[v][c] - key[c], 2);
      if (dist2 > 36 || std::sqrt(dist2) > 5.9) continue;  // well inside: reachable along edges within 6 mm
      bool moved_with_key = true;
      for (int c = 0; c < 3; ++c) {
        const double shift = t[j][c] - key[c];
        moved_with_key &= std::abs(out[v][c] - a.v[v][c] - shift) < 1e-9;
      }
      carried += moved_with_key;
    }
  }
  EXPECT_GT(carried, 3);
  opt.handle_radius = 15;
  EXPECT_GLOSSA_ERROR(TongueDeformer(a.v, a.f, k.index, opt), "overlap (handle radius 15");
}

TEST(Deformation, BadMeshesAndKeys) {
  KeyVertices k;
  Arrays a = default_tongue(k);
  EXPECT_GLOSSA_ERROR(TongueDeformer(a.v, a.f, {k.index[0], k.index[1], 100000}), "key T3 is vertex 100000, out of range");
  EXPECT_GLOSSA_ERROR(TongueDeformer(a.v, a.f, {k.index[0], k.index[0], k.index[2]}), "two keys are the same vertex");
  Arrays b = a;
  b.v[b.f[5][1]] = b.v[b.f[5][0]];
  EXPECT_GLOSSA_ERROR(TongueDeformer(b.v, b.f, k.index), "is degenerate");
}

}  // namespace
}  // namespace glossa::mesh
