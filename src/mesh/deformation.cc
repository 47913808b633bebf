// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/deformation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "glossa/util/error.h"
#include "linear_deformation.h"
#include "plain_deformation.h"
#include "volume_newton.h"
#include "volume_sums.h"

namespace glossa::mesh {

using Vec = std::array<double, 3>;

double mesh_volume(const std::vector<Vec>& v, const std::vector<std::array<int, 3>>& f) {
  std::vector<double> rows(kRowStride * v.size() + 1, 0.0);  // the volume sums' layout: x y z x y
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int r = 0; r < kRowStride; ++r) rows[kRowStride * i + r] = v[i][r % 3];
  return volume(FaceLists(f), rows.data());
}

namespace {

double checked_rest_volume(const std::vector<Vec>& rest, const std::vector<std::array<int, 3>>& faces) {
  const double v = mesh_volume(rest, faces);
  if (!(std::abs(v) > 0)) throw Error("the rest mesh encloses no volume");
  return v;
}

}  // namespace

// The per-frame driver: the key targets, u* from the linear part, the volume correction, the
// vertices out.
struct TongueDeformer::Impl {
  std::vector<std::array<int, 3>> faces;
  DeformOptions opt;
  LinearDeformation linear;  // checks the faces before the volume is taken
  double V0;
  VolumeNewton newton;
  Eigen::MatrixXd ustar;       // a frame's u*
  Rows star_rows, shape_rows;  // u* with the keys placed; the frame's shape

  Impl(const std::vector<Vec>& rest, std::vector<std::array<int, 3>> f, const std::array<std::size_t, 3>& keys, const DeformOptions& o)
      : faces(std::move(f)),
        opt(o),
        linear(rest, faces, keys, o.handle_radius, o.bending_length),
        V0(checked_rest_volume(rest, faces)),
        newton(linear, faces, V0, o) {}
};

TongueDeformer::TongueDeformer(std::vector<Vec> rest, std::vector<std::array<int, 3>> faces, std::array<std::size_t, 3> keys,
                               DeformOptions options) {
  for (int k = 0; k < 3; ++k) {
    if (keys[k] >= rest.size())
      throw Error("key T" + std::to_string(k + 1) + " is vertex " + std::to_string(keys[k]) + ", out of range for a mesh of " +
                  std::to_string(rest.size()) + " vertices");
    for (int j = 0; j < k; ++j)
      if (keys[j] == keys[k]) throw Error("two keys are the same vertex");
  }
  impl_ = std::make_unique<Impl>(rest, std::move(faces), keys, options);
}

TongueDeformer::~TongueDeformer() = default;
TongueDeformer::TongueDeformer(TongueDeformer&&) noexcept = default;

DeformOptions model_options(const std::string& model, std::optional<double> handle_radius, std::optional<double> bending_length) {
  DeformOptions o;
  if (model == "smooth") {
    o.bending_length = bending_length.value_or(kSmoothBendingLength);
    o.handle_radius = handle_radius.value_or(kSmoothHandleRadius);
  } else if (model == "paper") {
    if (bending_length) throw std::invalid_argument("a bending length needs the smooth model (the paper's energy has no bending)");
    o.handle_radius = handle_radius.value_or(0.0);
  } else {
    throw std::invalid_argument("model must be 'paper' or 'smooth', not '" + model + "'");
  }
  return o;
}

double TongueDeformer::rest_volume() const { return impl_->V0; }

std::array<HandlePatch, 3> TongueDeformer::handles() const {
  std::array<HandlePatch, 3> out;
  for (int k = 0; k < 3; ++k) out[k] = {static_cast<int>(impl_->linear.patches()[k].size()), impl_->linear.patch_areas()[k]};
  return out;
}

FrameReport TongueDeformer::deform(const std::array<std::array<double, 3>, 3>& t, std::vector<Vec>& out) {
  Impl& m = *impl_;
  Eigen::Matrix3d X;  // row k: the target of key k (eq. 12)
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) {
      X(k, r) = t[k][r];
      if (!std::isfinite(X(k, r))) throw Error("key target T" + std::to_string(k + 1) + " is not finite");
    }
  FrameReport rep;
  const Rows* shape = &m.star_rows;
  if (m.opt.plain) {
    m.shape_rows = plain_deformation(m.linear, m.faces, X, m.V0, m.opt.preserve_volume, rep);
    shape = &m.shape_rows;
  } else {
    m.linear.unconstrained(X, m.ustar);  // eq. 15
    m.linear.place_keys(X, m.star_rows);
    put_free(m.ustar, m.star_rows);
    if (m.opt.preserve_volume) {             // eq. 16
      m.linear.place_keys(X, m.shape_rows);  // its free rows are written by every step
      m.newton.correct(m.star_rows, m.ustar, m.shape_rows, rep);
      shape = &m.shape_rows;
    } else {
      rep.volume = m.newton.volume_of(m.star_rows);
    }
    // The free unknowns are needed only for the energy: taken from the shape here, not formed every step.
    if (m.opt.report_energy) rep.energy = m.linear.energy(shape->topRows(m.linear.free_count()).leftCols<3>(), X);
  }
  const std::vector<int>& row_of = m.linear.row_of();
  out.resize(row_of.size());
  for (std::size_t v = 0; v < row_of.size(); ++v)
    for (int r = 0; r < 3; ++r) out[v][r] = (*shape)(row_of[v], r);
  if (m.opt.preserve_volume && !(std::abs(rep.volume - m.V0) <= m.opt.volume_tolerance * std::abs(m.V0)))
    throw Error("the volume constraint did not converge (relative error " + std::to_string(std::abs(rep.volume - m.V0) / std::abs(m.V0)) +
                ")");
  for (const Vec& q : out)
    for (double x : q)
      if (!std::isfinite(x)) throw Error("the deformation produced a non-finite vertex");
  return rep;
}

void TongueDeformer::restart() { impl_->newton.restart(); }

double TongueDeformer::energy_of(const std::vector<Vec>& p) const { return impl_->linear.energy_of(p); }

}  // namespace glossa::mesh
