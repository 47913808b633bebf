// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/joint_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

using Size = std::size_t;

// Cholesky factor of an n x n symmetric positive-definite matrix (lower, in place); false if
// it is not positive definite.
bool cholesky(std::vector<double>& a, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (int k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    a[j * n + j] = d;
    for (int i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (int k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = s / d;
    }
  }
  return true;
}

// Solves L L^T z = b in place.
void cholesky_solve(const std::vector<double>& l, int n, double* b) {
  for (int i = 0; i < n; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= l[i * n + k] * b[k];
    b[i] = s / l[i * n + i];
  }
  for (int i = n; i-- > 0;) {
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= l[k * n + i] * b[k];
    b[i] = s / l[i * n + i];
  }
}

// How the MMF names a pooled state: its ~s macro, else the first model using it and the
// state's number.
std::vector<std::string> state_names(const ModelSet& set) {
  std::vector<std::string> names(set.states.size());
  for (Size s = 0; s < set.states.size(); ++s) names[s] = set.states[s].macro;
  for (const Model& m : set.models)
    for (Size k = 0; k < m.states.size(); ++k) {
      std::string& n = names[static_cast<Size>(m.states[k])];
      if (n.empty()) n = m.name + "[" + std::to_string(k + 2) + "]";
    }
  return names;
}

void append_row(std::string& out, const char* tag, int index, const double* v, int n) {
  char buf[40];
  out += tag;
  if (index > 0) out += " " + std::to_string(index);
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, " %.8e", v[i]);
    out += buf;
  }
  out += "\n";
}

}  // namespace

JointAccumulators::JointAccumulators(const ModelSet& set, int a, std::string kind)
    : dim(set.vecsize()), acoustic_dim(a), acoustic_kind(std::move(kind)) {
  const Size S = set.states.size(), D = static_cast<Size>(dim), A = static_cast<Size>(a);
  occ.assign(S, 0.0);
  sx.assign(S * D, 0.0);
  sy.assign(S * A, 0.0);
  sxy.assign(S * D * A, 0.0);
  syy.assign(S * A * A, 0.0);
}

void JointAccumulators::add(const float* x, const float* y, int state, double g) {
  const Size s = static_cast<Size>(state), D = static_cast<Size>(dim), A = static_cast<Size>(acoustic_dim);
  occ[s] += g;
  double* px = &sx[s * D];
  double* py = &sy[s * A];
  for (Size d = 0; d < D; ++d) px[d] += g * x[d];
  for (Size a = 0; a < A; ++a) py[a] += g * y[a];
  double* pxy = &sxy[s * D * A];
  for (Size d = 0; d < D; ++d) {
    const double gx = g * x[d];
    for (Size a = 0; a < A; ++a) pxy[d * A + a] += gx * y[a];
  }
  double* pyy = &syy[s * A * A];
  for (Size i = 0; i < A; ++i) {  // the lower triangle; estimate_joint mirrors it
    const double gy = g * y[i];
    for (Size j = 0; j <= i; ++j) pyy[i * A + j] += gy * y[j];
  }
}

std::optional<double> accumulate_joint(const ModelSet& set, const ForwardBackward& fb, const io::ParamFile& feats,
                                       const std::vector<int>& models, const io::ParamFile& acoustic, double beam, JointAccumulators& acc) {
  if (acoustic.dim != acc.acoustic_dim)
    throw Error("acoustic features of " + std::to_string(acoustic.dim) + " values a frame, the statistics have " +
                std::to_string(acc.acoustic_dim));
  const Size frames = std::min(feats.frames(), acoustic.frames());
  Accumulators scratch(set);  // the articulatory statistics are not wanted here
  return fb.accumulate(feats, 0, feats.frames(), models, beam, scratch, [&](Size t, int state, double g) {
    if (t < frames && g > 1e-8) acc.add(feats.frame(t), acoustic.frame(t), state, g);
  });
}

JointModel estimate_joint(const JointAccumulators& acc, double ridge, double min_occupancy) {
  JointModel m;
  m.dim = acc.dim;
  m.acoustic_dim = acc.acoustic_dim;
  m.acoustic_kind = acc.acoustic_kind;
  const Size S = acc.occ.size(), D = static_cast<Size>(acc.dim), A = static_cast<Size>(acc.acoustic_dim);
  m.states.resize(S);
  for (Size s = 0; s < S; ++s) {
    const double n = acc.occ[s];
    if (n < std::max(min_occupancy, 2.0)) continue;
    JointState& js = m.states[s];
    js.occupancy = n;
    js.acoustic_mean.resize(A);
    std::vector<double> mx(D);
    for (Size d = 0; d < D; ++d) mx[d] = acc.sx[s * D + d] / n;
    for (Size a = 0; a < A; ++a) js.acoustic_mean[a] = acc.sy[s * A + a] / n;
    js.acoustic_cov.resize(A * A);
    const double* pyy = &acc.syy[s * A * A];
    for (Size i = 0; i < A; ++i)
      for (Size j = 0; j <= i; ++j) {
        const double c = pyy[i * A + j] / n - js.acoustic_mean[i] * js.acoustic_mean[j];
        js.acoustic_cov[i * A + j] = js.acoustic_cov[j * A + i] = c;
      }
    for (Size i = 0; i < A; ++i) js.acoustic_cov[i * A + i] *= 1.0 + ridge;
    js.cross_cov.resize(D * A);
    const double* pxy = &acc.sxy[s * D * A];
    for (Size d = 0; d < D; ++d)
      for (Size a = 0; a < A; ++a) js.cross_cov[d * A + a] = pxy[d * A + a] / n - mx[d] * js.acoustic_mean[a];
  }
  return m;
}

void write_joint(const std::string& path, const ModelSet& set, const JointModel& m) {
  const std::vector<std::string> names = state_names(set);
  std::string out = "<JOINT> <VECSIZE> " + std::to_string(m.dim) + " <ACOUSTICSIZE> " + std::to_string(m.acoustic_dim) +
                    " <ACOUSTICKIND> " + m.acoustic_kind + "\n";
  const int A = m.acoustic_dim;
  char buf[64];
  for (Size s = 0; s < m.states.size(); ++s) {
    const JointState& js = m.states[s];
    if (js.occupancy <= 0) continue;
    std::snprintf(buf, sizeof buf, " %.3f\n", js.occupancy);
    out += "<STATE> \"" + names[s] + "\"" + buf;
    append_row(out, "<MEAN>", 0, js.acoustic_mean.data(), A);
    for (int i = 0; i < A; ++i) append_row(out, "<COV>", i + 1, &js.acoustic_cov[static_cast<Size>(i * A)], A);
    for (int d = 0; d < m.dim; ++d) append_row(out, "<CROSS>", d + 1, &js.cross_cov[static_cast<Size>(d * A)], A);
  }
  write_file(path, out);
}

JointModel read_joint(const std::string& path, const ModelSet& set) {
  io::TextLines lines = io::TextLines::read(path, io::kHashComments);
  JointModel m;
  if (!lines.next() || lines.size() != 7 || lines[0] != "<JOINT>" || lines[1] != "<VECSIZE>" || lines[3] != "<ACOUSTICSIZE>" ||
      lines[5] != "<ACOUSTICKIND>")
    throw Error(path, "line 1", "expected '<JOINT> <VECSIZE> D <ACOUSTICSIZE> A <ACOUSTICKIND> KIND'");
  m.dim = static_cast<int>(lines.integer(2, "a vector size"));
  m.acoustic_dim = static_cast<int>(lines.integer(4, "an acoustic vector size"));
  m.acoustic_kind = std::string(lines[6]);
  if (m.dim != set.vecsize())
    lines.fail("the joint model is for vector size " + std::to_string(m.dim) + ", the models have " + std::to_string(set.vecsize()));
  if (m.acoustic_dim < 1 || m.acoustic_dim > 1000) lines.fail("the acoustic vector size must be 1..1000");
  const int A = m.acoustic_dim;
  std::map<std::string, int> by_name;
  {
    const std::vector<std::string> names = state_names(set);
    for (Size s = 0; s < names.size(); ++s) by_name.emplace(names[s], static_cast<int>(s));
  }
  m.states.resize(set.states.size());
  auto row = [&](const char* tag, int index, double* into) {
    if (!lines.next()) throw Error(path, "", std::string("ends where ") + tag + " " + std::to_string(index) + " was expected");
    const Size first = index > 0 ? 2 : 1;
    if (lines[0] != tag || lines.size() != first + static_cast<Size>(A) || (index > 0 && lines.integer(1) != index))
      lines.fail(std::string("expected '") + tag + (index > 0 ? " " + std::to_string(index) : std::string()) + "' and " +
                 std::to_string(A) + " numbers");
    for (int a = 0; a < A; ++a) into[a] = lines.real(first + static_cast<Size>(a));
  };
  while (lines.next()) {
    if (lines.size() != 3 || lines[0] != "<STATE>") lines.fail("expected '<STATE> \"name\" occupancy'");
    std::string name(lines[1]);
    if (name.size() < 2 || name.front() != '"' || name.back() != '"') lines.fail_at(1, "expected a quoted state name");
    name = name.substr(1, name.size() - 2);
    const auto it = by_name.find(name);
    if (it == by_name.end()) lines.fail("no state \"" + name + "\" in the models");
    JointState& js = m.states[static_cast<Size>(it->second)];
    if (js.occupancy > 0) lines.fail("state \"" + name + "\" appears twice");
    js.occupancy = lines.real(2, "an occupancy");
    if (!(js.occupancy > 0)) lines.fail_at(2, "the occupancy must be positive");
    js.acoustic_mean.resize(static_cast<Size>(A));
    js.acoustic_cov.resize(static_cast<Size>(A * A));
    js.cross_cov.resize(static_cast<Size>(m.dim * A));
    row("<MEAN>", 0, js.acoustic_mean.data());
    for (int i = 0; i < A; ++i) row("<COV>", i + 1, &js.acoustic_cov[static_cast<Size>(i * A)]);
    for (int d = 0; d < m.dim; ++d) row("<CROSS>", d + 1, &js.cross_cov[static_cast<Size>(d * A)]);
    std::vector<double> l = js.acoustic_cov;
    if (!cholesky(l, A)) throw Error(path, at_line(lines.number()), "the acoustic covariance of \"" + name + "\" is not positive definite");
  }
  return m;
}

JointConditioner::JointConditioner(const JointModel& m) : dim(m.dim), acoustic_dim(m.acoustic_dim), acoustic_kind(m.acoustic_kind) {
  const int A = m.acoustic_dim, D = m.dim;
  parts.resize(m.states.size());
  for (Size s = 0; s < m.states.size(); ++s) {
    const JointState& js = m.states[s];
    if (js.occupancy <= 0) continue;
    std::vector<double> l = js.acoustic_cov;
    if (!cholesky(l, A)) throw Error("a joint state's acoustic covariance is not positive definite");
    Part& p = parts[s];
    p.mu_y = js.acoustic_mean;
    p.gain.resize(static_cast<Size>(D * A));
    p.reduction.resize(static_cast<Size>(D));
    for (int d = 0; d < D; ++d) {  // row d of G = S_yy^-1 applied to row d of S_xy (S_yy symmetric)
      double* g = &p.gain[static_cast<Size>(d * A)];
      const double* c = &js.cross_cov[static_cast<Size>(d * A)];
      std::copy(c, c + A, g);
      cholesky_solve(l, A, g);
      double r = 0;
      for (int a = 0; a < A; ++a) r += g[a] * c[a];
      p.reduction[static_cast<Size>(d)] = r;
    }
  }
}

void JointConditioner::condition(int state, const State& articulatory, const float* y, double* mean, double* var) const {
  const Gaussian& x = articulatory.gaussian();
  const Part& p = parts.at(static_cast<Size>(state));
  const Size D = static_cast<Size>(dim), A = static_cast<Size>(acoustic_dim);
  for (Size d = 0; d < D; ++d) {
    mean[d] = x.mean[d];
    var[d] = x.var[d];
  }
  if (p.gain.empty()) return;
  for (Size d = 0; d < D; ++d) {
    const double* g = &p.gain[d * A];
    double shift = 0;
    for (Size a = 0; a < A; ++a) shift += g[a] * (y[a] - p.mu_y[a]);
    mean[d] += shift;
    var[d] = std::max(x.var[d] - p.reduction[d], 0.1 * x.var[d]);
  }
}

}  // namespace glossa::hmm
