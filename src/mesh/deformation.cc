#include "glossa/mesh/deformation.h"

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "glossa/util/error.h"

namespace glossa::mesh {

using Vec = std::array<double, 3>;

double mesh_volume(const std::vector<Vec>& v, const std::vector<std::array<int, 3>>& f) {
  double s = 0;
  for (const auto& t : f) {
    const Vec &a = v[static_cast<std::size_t>(t[0])], &b = v[static_cast<std::size_t>(t[1])], &c = v[static_cast<std::size_t>(t[2])];
    s += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return s / 6.0;
}

struct TongueDeformer::Impl {
  std::vector<Vec> rest;
  std::vector<std::array<int, 3>> faces;
  std::array<std::size_t, 3> keys{};
  DeformOptions opt;
  std::size_t N = 0, M = 0, U = 0;                 // vertices, faces, unknowns (= N: the fourth
                                                   // vertices are eliminated in closed form)
  std::vector<Eigen::Matrix3d> pinv;               // P^-1 per face
  Eigen::SparseMatrix<double> A;                   // 3M x U, fourth vertices projected out
  Eigen::MatrixXd B;                               // 3M x 3, right-hand sides b_r projected
  std::vector<int> free_of;                        // unknown -> free index, -1 for keys
  std::vector<int> unknown_of;                     // free index -> unknown
  Eigen::SparseMatrix<double> Af, Ak;              // columns of A: free, keys
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::MatrixXd c;                               // Af' b_r, n_f x 3
  Eigen::MatrixXd Hfk;                             // Af' Ak, n_f x 3
  double V0 = 0;


  void positions(const Eigen::MatrixXd& uf, const std::array<std::array<double, 3>, 3>& t, std::vector<Vec>& out) const {
    out.resize(N);
    for (std::size_t v = 0; v < N; ++v) {
      const int f = free_of[v];
      for (int r = 0; r < 3; ++r) out[v][static_cast<std::size_t>(r)] = f >= 0 ? uf(f, r) : 0.0;
    }
    for (int k = 0; k < 3; ++k) out[keys[static_cast<std::size_t>(k)]] = t[static_cast<std::size_t>(k)];
  }

  // dV/d(free unknowns), n_f x 3 (zero for fourth vertices).
  Eigen::MatrixXd volume_gradient(const std::vector<Vec>& p) const {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(unknown_of.size()), 3);
    for (const auto& tri : faces)
      for (int s = 0; s < 3; ++s) {
        const int a = tri[static_cast<std::size_t>(s)], b = tri[static_cast<std::size_t>((s + 1) % 3)], cc = tri[static_cast<std::size_t>((s + 2) % 3)];
        const int f = free_of[static_cast<std::size_t>(a)];
        if (f < 0) continue;
        const Vec &pb = p[static_cast<std::size_t>(b)], &pc = p[static_cast<std::size_t>(cc)];
        g(f, 0) += (pb[1] * pc[2] - pb[2] * pc[1]) / 6.0;
        g(f, 1) += (pb[2] * pc[0] - pb[0] * pc[2]) / 6.0;
        g(f, 2) += (pb[0] * pc[1] - pb[1] * pc[0]) / 6.0;
      }
    return g;
  }

  double energy(const Eigen::MatrixXd& uf, const std::array<std::array<double, 3>, 3>& t) const {
    double e = 0;
    for (int r = 0; r < 3; ++r) {
      Eigen::VectorXd xk(3);
      for (int k = 0; k < 3; ++k) xk(k) = t[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
      const Eigen::VectorXd res = Af * uf.col(r) + Ak * xk - B.col(r);
      e += 0.5 * res.squaredNorm();
    }
    return e;
  }
};

TongueDeformer::TongueDeformer(std::vector<Vec> rest, std::vector<std::array<int, 3>> faces, std::array<std::size_t, 3> keys,
                               DeformOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rest = std::move(rest);
  m.faces = std::move(faces);
  m.keys = keys;
  m.opt = options;
  m.N = m.rest.size();
  m.M = m.faces.size();
  m.U = m.N;
  m.B = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(3 * m.M), 3);
  for (int k = 0; k < 3; ++k) {
    if (keys[static_cast<std::size_t>(k)] >= m.N)
      throw Error("key T" + std::to_string(k + 1) + " is vertex " + std::to_string(keys[static_cast<std::size_t>(k)]) +
                  ", out of range for a mesh of " + std::to_string(m.N) + " vertices");
    for (int j = 0; j < k; ++j)
      if (keys[static_cast<std::size_t>(j)] == keys[static_cast<std::size_t>(k)]) throw Error("two keys are the same vertex");
  }
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t i = 0; i < m.M; ++i) {
    const auto& t = m.faces[i];
    for (int s : t)
      if (s < 0 || static_cast<std::size_t>(s) >= m.N) throw Error("face " + std::to_string(i) + " names a vertex out of range");
    Eigen::Vector3d p1(m.rest[static_cast<std::size_t>(t[0])].data()), p2(m.rest[static_cast<std::size_t>(t[1])].data()),
        p3(m.rest[static_cast<std::size_t>(t[2])].data());
    Eigen::Vector3d n = (p2 - p1).cross(p3 - p1);
    const double area2 = n.norm();
    const double scale = std::max({(p2 - p1).norm(), (p3 - p1).norm(), (p3 - p2).norm()});
    if (!(area2 > 1e-12 * scale * scale) || !std::isfinite(area2))
      throw Error("rest face " + std::to_string(i) + " is degenerate (no area): the deformation of a triangle needs its normal");
    Eigen::Matrix3d P;
    P.col(0) = p2 - p1;
    P.col(1) = p3 - p1;
    P.col(2) = n / area2;  // p4 - p1, eq. 6
    const Eigen::Matrix3d Pi = P.inverse();
    m.pinv.push_back(Pi);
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
    const int cols[3] = {t[0], t[1], t[2]};
    for (int j = 0; j < 3; ++j) {
      const int row = static_cast<int>(3 * i) + j;
      for (int q = 0; q < 3; ++q)
        if (PL(j, q) != 0) trip.emplace_back(row, cols[q], PL(j, q));
      for (int r = 0; r < 3; ++r) m.B(row, r) = proj(j, r);
    }
  }
  m.A.resize(static_cast<Eigen::Index>(3 * m.M), static_cast<Eigen::Index>(m.U));
  m.A.setFromTriplets(trip.begin(), trip.end());
  m.free_of.assign(m.U, -1);
  for (std::size_t u = 0; u < m.U; ++u) {
    if (u == keys[0] || u == keys[1] || u == keys[2]) continue;
    m.free_of[u] = static_cast<int>(m.unknown_of.size());
    m.unknown_of.push_back(static_cast<int>(u));
  }
  // Column selections of A.
  Eigen::SparseMatrix<double> Sf(static_cast<Eigen::Index>(m.U), static_cast<Eigen::Index>(m.unknown_of.size())), Sk(static_cast<Eigen::Index>(m.U), 3);
  std::vector<Eigen::Triplet<double>> tf, tk;
  for (std::size_t j = 0; j < m.unknown_of.size(); ++j) tf.emplace_back(m.unknown_of[j], static_cast<int>(j), 1.0);
  for (int k = 0; k < 3; ++k) tk.emplace_back(static_cast<int>(keys[static_cast<std::size_t>(k)]), k, 1.0);
  Sf.setFromTriplets(tf.begin(), tf.end());
  Sk.setFromTriplets(tk.begin(), tk.end());
  m.Af = m.A * Sf;
  m.Ak = m.A * Sk;
  Eigen::SparseMatrix<double> H = Eigen::SparseMatrix<double>(m.Af.transpose()) * m.Af;
  m.ldlt.compute(H);
  if (m.ldlt.info() != Eigen::Success)
    throw Error("the deformation's normal equations cannot be factored (a part of the mesh not connected to the keys?)");
  m.c = m.Af.transpose() * m.B;
  m.Hfk = Eigen::MatrixXd(Eigen::SparseMatrix<double>(m.Af.transpose()) * m.Ak);
  m.V0 = mesh_volume(m.rest, m.faces);
  if (!(std::abs(m.V0) > 0)) throw Error("the rest mesh encloses no volume");
}

TongueDeformer::~TongueDeformer() = default;
TongueDeformer::TongueDeformer(TongueDeformer&&) noexcept = default;

double TongueDeformer::rest_volume() const { return impl_->V0; }

FrameReport TongueDeformer::deform(const std::array<std::array<double, 3>, 3>& t, std::vector<Vec>& out) {
  Impl& m = *impl_;
  Eigen::Matrix3d X;  // keys x coordinates
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) {
      X(k, r) = t[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
      if (!std::isfinite(X(k, r))) throw Error("key target T" + std::to_string(k + 1) + " is not finite");
    }
  const Eigen::MatrixXd rhs = m.c - m.Hfk * X;
  const Eigen::MatrixXd ustar = m.ldlt.solve(rhs);
  Eigen::MatrixXd u = ustar;
  FrameReport rep;
  m.positions(u, t, out);
  if (m.opt.preserve_volume) {
    const double v_star = mesh_volume(out, m.faces);
    double last_lam = 0;
    for (int step = 0; step < m.opt.max_newton; ++step) {
      const Eigen::MatrixXd G = m.volume_gradient(out);
      const Eigen::MatrixXd D = m.ldlt.solve(G);
      // V(u* - lambda D) is a cubic in lambda: fit it from four samples, solve V = V0.
      const double gd = (G.array() * D.array()).sum();
      if (!(std::abs(gd) > 0)) break;
      double lam = (v_star - m.V0) / gd;
      const double s = std::max(std::abs(lam), 1e-12);
      double lv[4], vv[4];
      for (int q = 0; q < 4; ++q) {
        lv[q] = s * (q - 1);
        std::vector<Vec> p;
        m.positions(ustar - lv[q] * D, t, p);
        vv[q] = mesh_volume(p, m.faces) - m.V0;
      }
      auto cubic = [&](double x, double& d) {  // Lagrange interpolation and its derivative
        double val = 0;
        d = 0;
        for (int i = 0; i < 4; ++i) {
          double li = 1, dli = 0;
          for (int j = 0; j < 4; ++j) {
            if (j == i) continue;
            double prod = 1;
            for (int k = 0; k < 4; ++k)
              if (k != i && k != j) prod *= (x - lv[k]) / (lv[i] - lv[k]);
            dli += prod / (lv[i] - lv[j]);
            li *= (x - lv[j]) / (lv[i] - lv[j]);
          }
          val += vv[i] * li;
          d += vv[i] * dli;
        }
        return val;
      };
      for (int it = 0; it < 50; ++it) {
        double dv;
        const double f = cubic(lam, dv);
        if (!(std::abs(dv) > 0)) break;
        const double next = lam - f / dv;
        if (std::abs(next - lam) <= 1e-15 * std::max(1.0, std::abs(lam))) { lam = next; break; }
        lam = next;
      }
      u = ustar - lam * D;
      m.positions(u, t, out);
      rep.newton_steps = step + 1;
      const double vol = mesh_volume(out, m.faces);
      // Converged when the volume holds and the multiplier has settled.
      const bool settled = std::abs(lam - last_lam) <= m.opt.multiplier_tolerance * std::max(std::abs(lam), 1e-300);
      last_lam = lam;
      if (std::abs(vol - m.V0) <= m.opt.volume_tolerance * std::abs(m.V0) && settled) break;
    }
  }
  rep.volume = mesh_volume(out, m.faces);
  if (m.opt.report_energy) rep.energy = m.energy(u, t);
  if (m.opt.preserve_volume && !(std::abs(rep.volume - m.V0) <= m.opt.volume_tolerance * std::abs(m.V0)))
    throw Error("the volume constraint did not converge (relative error " + std::to_string(std::abs(rep.volume - m.V0) / std::abs(m.V0)) + ")");
  for (const Vec& p : out)
    for (double x : p)
      if (!std::isfinite(x)) throw Error("the deformation produced a non-finite vertex");
  return rep;
}

double TongueDeformer::energy_of(const std::vector<Vec>& p) const {
  const Impl& m = *impl_;
  double e = 0;
  for (std::size_t i = 0; i < m.M; ++i) {
    const auto& t = m.faces[i];
    const Eigen::Matrix3d& Pi = m.pinv[i];
    for (int r = 0; r < 3; ++r) {
      // Q_r = [pb - pa, pc - pa, d - pa] Pi; the best d makes sum_j (alpha_j + w_j d - delta_rj)^2 least.
      const double pa = p[static_cast<std::size_t>(t[0])][static_cast<std::size_t>(r)], pb = p[static_cast<std::size_t>(t[1])][static_cast<std::size_t>(r)],
                   pc = p[static_cast<std::size_t>(t[2])][static_cast<std::size_t>(r)];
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
  return e;
}

}  // namespace glossa::mesh
