#include "glossa/mesh/deformation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "glossa/mesh/ldlt_sweep.h"
#include "glossa/mesh/volume_sums.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

using Vec = std::array<double, 3>;

namespace {

// The root of c[0] + c[1] l + c[2] l^2 + c[3] l^3 that Newton's method reaches from the linear
// estimate (the one nearest 0 for the small corrections a frame needs).
double solve_cubic(const double c[4]) {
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

Eigen::Map<const Eigen::VectorXd> flat(const Eigen::MatrixXd& m) { return {m.data(), m.size()}; }

}  // namespace

double mesh_volume(const std::vector<Vec>& v, const std::vector<std::array<int, 3>>& f) {
  std::vector<double> rows(kRowStride * v.size() + 1, 0.0);  // the volume sums' layout: x y z x y
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int r = 0; r < kRowStride; ++r) rows[kRowStride * i + static_cast<std::size_t>(r)] = v[i][static_cast<std::size_t>(r % 3)];
  return volume(FaceLists(f), rows.data());
}

// One row per vertex in the volume sums' layout (x y z x y), and a spare row at the end (the
// sums read one double past the last vertex).
using Rows = Eigen::Matrix<double, Eigen::Dynamic, kRowStride, Eigen::RowMajor>;
inline void set_row(Rows& q, Eigen::Index r, double x, double y, double z) {
  double* row = q.data() + kRowStride * r;
  row[0] = row[3] = x;
  row[1] = row[4] = y;
  row[2] = z;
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
  std::vector<int> unknown_of;                     // free index -> unknown
  // The shape arrays (N x 3) hold the free vertices first, in free-index order, then the ones
  // the keys hold: a step's free rows are then one block, and a row below n_f is the free index.
  std::vector<int> row_of;                         // vertex -> row of the shape arrays
  Eigen::SparseMatrix<double> Af, Ak;              // columns of A: free, keys
  // The unconstrained solution is linear in the key targets X (3 x 3):
  // u* = H^-1 (Af' b - Af' Ak X) = Z0 - Zk X, so a frame needs no solve for it.
  Eigen::MatrixXd Z0, Zk;                          // n_f x 3 each
  double V0 = 0;

  // The volume correction needs D = H^-1 G for the volume gradient G of each Newton step, and
  // G moves little from step to step and frame to frame. A frame starts from the last two
  // frames' pairs (G, D) extrapolated (exact, as D is linear in G: no solve). A step then needs
  // H^-1 of the small change c of G only, to the tolerance relative to G, not to c: kept
  // directions (Q orthonormal, flattened n_f x 3; R = H^-1 Q) give it where they span c well
  // enough, and one solve adds the part they miss to them.
  struct Pair {
    Eigen::MatrixXd G, D;
    double miss = 0;    // a bound on |H D - G| (norms of the parts not followed, added up)
    double g_norm = 0;  // |G|, kept with G
    double missed() const { return miss / g_norm; }
  };
  Pair last, before, spare;  // the last two frames' pairs, and storage for the next
  static constexpr int kKept = 24;
  Eigen::MatrixXd Q, R;
  int nq = 0;

  // Adds c to pair.G and H^-1 c to pair.D, to within a quarter of the tolerance of pair.G (the
  // norm of the part of c not followed is added to pair.miss; only a norm is kept, so the
  // common case needs Q'c and R beta, not c - Q beta).
  void add_change(Pair& pair, const Eigen::MatrixXd& c, double size, FrameReport& rep) {
    const Eigen::Index n = c.size();
    if (Q.rows() != n) { Q.resize(n, kKept); R.resize(n, kKept); }
    Eigen::Map<const Eigen::VectorXd> cv(c.data(), n);
    const auto Qk = Q.leftCols(nq);
    Eigen::VectorXd beta = Qk.transpose() * cv;
    Eigen::Map<Eigen::VectorXd> d(pair.D.data(), n);
    pair.G += c;
    pair.g_norm = size;
    // Q is orthonormal to rounding: the part of c it misses has |c|^2 - |beta|^2 for its square.
    const double left = std::sqrt(std::max(0.0, cv.squaredNorm() - beta.squaredNorm()));
    if (left <= 0.25 * opt.stationarity_tolerance * size) {
      d += R.leftCols(nq) * beta;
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
    d += R.leftCols(nq) * beta;
    int slot = nq;  // when full, the new direction replaces the one this change needs least
    if (nq < kKept) ++nq;
    else beta.cwiseAbs().minCoeff(&slot);
    Q.col(slot) = rest_of_c / missed;
    const Eigen::MatrixXd q = Eigen::Map<const Eigen::MatrixXd>(Q.col(slot).data(), c.rows(), 3);
    const Eigen::MatrixXd r = timed_solve(q, rep);
    R.col(slot) = Eigen::Map<const Eigen::VectorXd>(r.data(), n);
    d += missed * R.col(slot);
  }

  // D for the pair's G by one solve.
  void solve_again(Pair& pair, FrameReport& rep) {
    pair.D = timed_solve(pair.G, rep);
    pair.miss = 0;
  }

  // After a step: the gradient g at the new shape (replaced by its change from G), and in one
  // pass |g|, the change's norm, and g . D (V's slope along D there). Four partial sums each,
  // added in a fixed order.
  struct StepSums {
    double size, change, along;
  };
  static StepSums step_sums(Eigen::MatrixXd& g, const Eigen::MatrixXd& G, const Eigen::MatrixXd& D) {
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

  // H^-1 of three columns, in one sweep over the factor's nonzeros for all three.
  LdltSweep sweep;
  Eigen::MatrixXd solve3(const Eigen::MatrixXd& rhs) {
    Eigen::MatrixXd x(rhs.rows(), 3);
    sweep.solve(rhs.data(), x.data());
    return x;
  }

  Eigen::MatrixXd timed_solve(const Eigen::MatrixXd& rhs, FrameReport& rep) {
    const auto t0 = std::chrono::steady_clock::now();
    Eigen::MatrixXd x = solve3(rhs);
    rep.solve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++rep.solves;
    return x;
  }

  // Vertex positions (N x 3) from the free unknowns and the key targets: the keys' rows (and
  // their handles') from X, the free rows from uf + s df. The rows are kept from frame to frame
  // (the direction's key rows stay zero), so a step writes the free rows only.
  Rows star_rows, shape_rows, dir_rows;
  Eigen::MatrixXd ustar, change;  // a frame's u* and a step's change of the gradient
  void put_keys(const Eigen::Matrix3d& X, Rows& q) const {
    if (q.rows() != static_cast<Eigen::Index>(N + 1)) q.setZero(static_cast<Eigen::Index>(N + 1), kRowStride);
    for (const Handle& h : handles) {
      const Eigen::Vector3d at = X.row(h.key).transpose() + h.offset;
      set_row(q, row_of[h.vertex], at.x(), at.y(), at.z());
    }
  }
  void put_free(const Eigen::MatrixXd& uf, double s, const Eigen::MatrixXd& df, Rows& q) const {
    for (Eigen::Index i = 0; i < uf.rows(); ++i) set_row(q, i, uf(i, 0) + s * df(i, 0), uf(i, 1) + s * df(i, 1), uf(i, 2) + s * df(i, 2));
  }
  void put_free(const Eigen::MatrixXd& uf, Rows& q) const {
    for (Eigen::Index i = 0; i < uf.rows(); ++i) set_row(q, i, uf(i, 0), uf(i, 1), uf(i, 2));
  }

  // The vertices each key carries: the key itself, and with a handle radius r > 0 the vertices
  // within r of it (mm, at rest) reachable from it along edges within r — a patch of the surface
  // the size of a sensor coil, moving with the key without rotating. A single vertex pulled
  // alone concentrates the strain in its one-ring, and the more so the finer the mesh.
  struct Handle {
    std::size_t vertex;
    int key;
    Eigen::Vector3d offset;  // rest position minus the key's rest position
  };
  std::vector<Handle> handles;

  void find_handles() {
    std::vector<std::vector<std::size_t>> nbr(N);
    for (const auto& t : faces)
      for (int s = 0; s < 3; ++s) nbr[static_cast<std::size_t>(t[static_cast<std::size_t>(s)])].push_back(static_cast<std::size_t>(t[static_cast<std::size_t>((s + 1) % 3)]));
    std::vector<int> owner(N, -1);
    for (int k = 0; k < 3; ++k) {
      const std::size_t key = keys[static_cast<std::size_t>(k)];
      const Eigen::Vector3d centre(rest[key].data());
      std::vector<std::size_t> todo{key};
      owner[key] = k;
      while (!todo.empty()) {
        const std::size_t v = todo.back();
        todo.pop_back();
        handles.push_back({v, k, Eigen::Vector3d(rest[v].data()) - centre});
        for (std::size_t w : nbr[v]) {
          if (!((Eigen::Vector3d(rest[w].data()) - centre).norm() <= opt.handle_radius)) continue;
          if (owner[w] == k) continue;
          if (owner[w] >= 0)
            throw Error("the handles of T" + std::to_string(owner[w] + 1) + " and T" + std::to_string(k + 1) + " overlap (handle radius " +
                        std::to_string(opt.handle_radius) + " mm): make it smaller");
          owner[w] = k;
          todo.push_back(w);
        }
      }
    }
  }

  // The volume gradient over the free unknowns (n_f x 3): for each, 1/6 of the sum over the
  // faces around it of the cross product of the face's next and previous vertices, gathered
  // per vertex so that each row is written once.
  CornerRings rings;
  void index_corners() {
    std::vector<std::vector<std::array<int, 2>>> around(unknown_of.size());
    for (const auto& t : faces)
      for (int j = 0; j < 3; ++j) {
        const int f = row_of[static_cast<std::size_t>(t[static_cast<std::size_t>(j)])];
        if (f < static_cast<int>(unknown_of.size()))
          around[static_cast<std::size_t>(f)].push_back(
              {row_of[static_cast<std::size_t>(t[static_cast<std::size_t>((j + 1) % 3)])], row_of[static_cast<std::size_t>(t[static_cast<std::size_t>((j + 2) % 3)])]});
      }
    rings = CornerRings(around);
  }
  void free_gradient(const Rows& p, Eigen::MatrixXd& g) const {
    g.resize(static_cast<Eigen::Index>(unknown_of.size()), 3);
    rings.gradient(p.data(), g.col(0).data(), g.col(1).data(), g.col(2).data());
  }
  Eigen::MatrixXd free_rows(const Rows& all) const { return all.topRows(static_cast<Eigen::Index>(unknown_of.size())).leftCols<3>(); }

  FaceLists lists;  // the faces, for the volume's sums
  // The volume from the free rows' gradient g at p (Euler: a cubic form V has p . dV/dp = 3V).
  // Each face's corners add up to 3 V_face; the free rows give the free corners, and
  // `held_corners` (a face once for each corner the keys hold) the rest: a few dozen faces
  // instead of a pass over all of them.
  FaceLists held_corners;
  double volume_from_gradient(const Rows& p, const Eigen::MatrixXd& g) const {
    const Eigen::Index nf = g.rows();
    return ((p.topRows(nf).leftCols<3>().array() * g.array()).sum() + volume(held_corners, p.data())) / 3;
  }
  // V(p - lambda d) = c[0] + c[1] lambda + c[2] lambda^2 + c[3] lambda^3.
  void cubic(const Rows& p, const Rows& d, double c[4]) const { volume_cubic(lists, p.data(), d.data(), c); }

  double energy(const Eigen::MatrixXd& uf, const Eigen::Matrix3d& X) const {
    const Eigen::MatrixXd res = Af * uf + Ak * X - B;
    return 0.5 * res.squaredNorm();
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
  m.find_handles();
  std::vector<char> held(m.U, 0);
  for (const Impl::Handle& h : m.handles) held[h.vertex] = 1;
  for (std::size_t u = 0; u < m.U; ++u)
    if (!held[u]) m.unknown_of.push_back(static_cast<int>(u));
  m.row_of.assign(m.N, -1);
  for (std::size_t f = 0; f < m.unknown_of.size(); ++f) m.row_of[static_cast<std::size_t>(m.unknown_of[f])] = static_cast<int>(f);
  int next_row = static_cast<int>(m.unknown_of.size());
  for (std::size_t v = 0; v < m.N; ++v)
    if (m.row_of[v] < 0) m.row_of[v] = next_row++;
  m.index_corners();
  std::vector<std::array<int, 3>> face_rows = m.faces;
  for (auto& t : face_rows)
    for (int& v : t) v = m.row_of[static_cast<std::size_t>(v)];
  m.lists = FaceLists(face_rows);
  std::vector<std::array<int, 3>> held_corner_faces;
  for (const auto& t : face_rows)
    for (int v : t)
      if (v >= static_cast<int>(m.unknown_of.size())) held_corner_faces.push_back(t);
  m.held_corners = FaceLists(held_corner_faces);
  // Column selections of A. A handle vertex sits at its key's target plus its rest offset, so
  // the handle columns fold into three key columns (Ak) and a constant moved into B.
  Eigen::SparseMatrix<double> Sf(static_cast<Eigen::Index>(m.U), static_cast<Eigen::Index>(m.unknown_of.size())), Sk(static_cast<Eigen::Index>(m.U), 3);
  std::vector<Eigen::Triplet<double>> tf, tk;
  Eigen::MatrixXd offsets = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m.U), 3);
  for (std::size_t j = 0; j < m.unknown_of.size(); ++j) tf.emplace_back(m.unknown_of[j], static_cast<int>(j), 1.0);
  for (const Impl::Handle& h : m.handles) {
    tk.emplace_back(static_cast<int>(h.vertex), h.key, 1.0);
    offsets.row(static_cast<Eigen::Index>(h.vertex)) = h.offset.transpose();
  }
  Sf.setFromTriplets(tf.begin(), tf.end());
  Sk.setFromTriplets(tk.begin(), tk.end());
  m.Af = m.A * Sf;
  m.Ak = m.A * Sk;
  m.B -= m.A * offsets;
  Eigen::SparseMatrix<double> H = Eigen::SparseMatrix<double>(m.Af.transpose()) * m.Af;
  // The factor is needed here for u*'s precomputed parts; per frame only the sweep's copy of it.
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
  if (ldlt.info() != Eigen::Success)
    throw Error("the deformation's normal equations cannot be factored (a part of the mesh not connected to the keys?)");
  {
    const auto& L = ldlt.matrixL().nestedExpression();
    m.sweep = LdltSweep(static_cast<std::size_t>(L.rows()), ldlt.permutationP().indices().data(), L.outerIndexPtr(), L.innerNonZeroPtr(),
                        L.innerIndexPtr(), L.valuePtr(), ldlt.vectorD().data());
  }
  m.Z0 = ldlt.solve(Eigen::MatrixXd(m.Af.transpose() * m.B));
  m.Zk = ldlt.solve(Eigen::MatrixXd(Eigen::SparseMatrix<double>(m.Af.transpose()) * m.Ak));
  m.V0 = mesh_volume(m.rest, m.faces);
  if (!(std::abs(m.V0) > 0)) throw Error("the rest mesh encloses no volume");
}

TongueDeformer::~TongueDeformer() = default;
TongueDeformer::TongueDeformer(TongueDeformer&&) noexcept = default;

double TongueDeformer::rest_volume() const { return impl_->V0; }

FrameReport TongueDeformer::deform(const std::array<std::array<double, 3>, 3>& t, std::vector<Vec>& out) {
  Impl& m = *impl_;
  Eigen::Matrix3d X;  // row k: the target of key k
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) {
      X(k, r) = t[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
      if (!std::isfinite(X(k, r))) throw Error("key target T" + std::to_string(k + 1) + " is not finite");
    }
  Eigen::MatrixXd& ustar = m.ustar;
  ustar = m.Z0;
  ustar.noalias() -= m.Zk * X;
  Rows &p_star = m.star_rows, &p = m.shape_rows, &dir = m.dir_rows;
  m.put_keys(X, p_star);
  m.put_free(ustar, p_star);
  FrameReport rep;
  if (m.opt.preserve_volume) {
    m.put_keys(X, p);  // its free rows are written by every step
    // Stationarity of the Lagrangian: H u = H u* - lambda G(u), G = dV/du, with V(u) = V0. Each
    // step takes D = H^-1 G at the current guess of G and the lambda that makes V(u* - lambda D)
    // V0 (exactly: a cubic in lambda; or linearised, below); it stops when G at the new point is
    // the G it used (so the Lagrangian's gradient, lambda (G(u) - H D), is below the tolerance
    // relative to lambda G).
    const Eigen::Index nf = ustar.rows();
    // The frame's pair is built in the storage of the one dropped last frame (no allocation).
    Impl::Pair pair = std::move(m.spare);
    if (m.last.G.rows() == nf && m.before.G.rows() == nf) {
      pair.G = 2 * m.last.G - m.before.G;
      pair.D = 2 * m.last.D - m.before.D;
      pair.miss = 2 * m.last.miss + m.before.miss;
      pair.g_norm = pair.G.norm();
    } else if (m.last.G.rows() == nf) {
      pair = m.last;
    } else {
      m.free_gradient(p_star, pair.G);
      pair.g_norm = pair.G.norm();
      m.solve_again(pair, rep);
    }
    if (dir.rows() != p_star.rows()) dir.setZero(p_star.rows(), kRowStride);
    Eigen::MatrixXd& change = m.change;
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
    for (int step = 0; step < m.opt.max_newton; ++step) {
      if (pair.missed() > 0.5 * m.opt.stationarity_tolerance) m.solve_again(pair, rep);
      const bool linear = linear_ok;
      if (!linear) {
        m.put_free(pair.D, dir);
        double c[4];
        m.cubic(p_star, dir, c);
        c[0] -= m.V0;
        if (!(std::abs(c[1]) > 0)) {
          m.put_free(ustar, p);
          break;
        }
        lam = solve_cubic(c);
        ++rep.cubic_steps;
        residual = c[0] + lam * (c[1] + lam * (c[2] + lam * c[3]));
      } else {
        // G . (u_before - u) = V0 - V_before, with u = u* - lambda D over the free unknowns.
        const double along = flat(pair.G).dot(flat(pair.D));
        if (!(std::abs(along) > 0)) break;
        lam = (lam_before * along_before + residual) / along;
        residual = 0;  // to the linearisation's accuracy
      }
      m.put_free(ustar, -lam, pair.D, p);
      rep.newton_steps = step + 1;
      m.free_gradient(p, change);
      const double volume_here = linear ? m.volume_from_gradient(p, change) : 0.0;
      const Impl::StepSums sums = Impl::step_sums(change, pair.G, pair.D);
      const double size = sums.size, moved = sums.change / size;
      if (moved + pair.missed() <= m.opt.stationarity_tolerance) {
        if (!linear) break;
        rep.volume = volume_here;
        volume_done = std::abs(rep.volume - m.V0) <= 1e-3 * m.opt.volume_tolerance * std::abs(m.V0);
        if (volume_done) break;
        linear_ok = false;  // again along this direction, with the cubic
        continue;
      }
      // The gradient at this shape along this step's direction, for the next step's lambda.
      along_before = sums.along;
      lam_before = lam;
      linear_ok = moved <= kLinear;
      m.add_change(pair, change, size, rep);
    }
    if (!volume_done) rep.volume = volume(m.lists, p.data());
    m.spare = std::move(m.before);
    m.before = std::move(m.last);
    m.last = std::move(pair);
  } else {
    rep.volume = volume(m.lists, p_star.data());
  }
  const Rows& shape = m.opt.preserve_volume ? p : p_star;
  out.resize(m.N);
  for (std::size_t v = 0; v < m.N; ++v)
    for (int r = 0; r < 3; ++r) out[v][static_cast<std::size_t>(r)] = shape(m.row_of[v], r);
  // The free unknowns are needed only for the energy: taken from the shape here, not formed every step.
  if (m.opt.report_energy) rep.energy = m.energy(m.free_rows(shape), X);
  if (m.opt.preserve_volume && !(std::abs(rep.volume - m.V0) <= m.opt.volume_tolerance * std::abs(m.V0)))
    throw Error("the volume constraint did not converge (relative error " + std::to_string(std::abs(rep.volume - m.V0) / std::abs(m.V0)) + ")");
  for (const Vec& q : out)
    for (double x : q)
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
