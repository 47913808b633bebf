// SPDX-License-Identifier: GPL-3.0-or-later
// meshseq — checks a tdeform vertex stream frame by frame (test helper, not installed).
//
//   meshseq [--check] MESH KEYS REGISTRATION TRAJECTORY VERTICES
// Prints the largest volume change (%), key-vertex miss (mm), the count of faces whose normal
// turned against its rest normal and the frames that have any, and the largest angle any face's
// normal turned (90 degrees: on edge). With --check, exit 1 unless every vertex is finite, the
// volume holds to 1e-6 (float32 output), keys are within 1e-3 mm of their registered targets
// and no face is inverted.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/cli.h"
#include "glossa/io/raw_float.h"
#include "glossa/mesh/deformation.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/registration.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/error.h"

using namespace glossa;
using namespace glossa::mesh;

int main(int argc, char** argv) {
  std::string mesh, keys, reg, traj, verts;
  bool check = false;
  CLI::App app{"check a tdeform vertex stream", "meshseq"};
  app.add_flag("--check", check);
  app.add_option("MESH", mesh)->required();
  app.add_option("KEYS", keys)->required();
  app.add_option("REG", reg)->required();
  app.add_option("TRAJ", traj)->required();
  app.add_option("VERTS", verts)->required();
  return cli::run(app, argc, argv, [&] {
    Mesh m = read_mesh(mesh);
    auto [rest, faces] = to_arrays(m);
    const KeyVertices k = read_keys(keys, rest.size());
    const Registration r = read_registration(reg);
    const double V0 = mesh_volume(rest, faces);
    const int N = static_cast<int>(rest.size());
    io::RawFrameReader tr(traj, 6), vr(verts, 3 * N);
    std::vector<float> t(6), v(static_cast<std::size_t>(3 * N));
    auto normal = [&](const std::vector<std::array<double, 3>>& p, const std::array<int, 3>& f) {
      const auto &a = p[f[0]], &b = p[f[1]], &c = p[f[2]];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      return std::array<double, 3>{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    };
    double dv = 0, miss = 0;
    long inverted = 0, folded = 0, frames = 0;
    double worst_cos = 1;
    bool finite = true;
    std::vector<std::array<double, 3>> p(static_cast<std::size_t>(N));
    while (tr.next(t.data())) {
      if (!vr.next(v.data())) throw glossa::Error(verts, "", "fewer frames than the trajectory");
      for (int i = 0; i < N; ++i) {
        p[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
        for (double x : p[i]) finite &= std::isfinite(x);
      }
      dv = std::max(dv, std::abs(mesh_volume(p, faces) - V0) / V0);
      for (int j = 0; j < 3; ++j) {
        const auto xy = r.apply(t[2 * j], t[2 * j + 1]);
        const auto& q = p[k.index[j]];
        miss = std::max(miss, std::hypot(q[0] - xy[0], q[1] - xy[1], q[2] - rest[k.index[j]][2]));
      }
      long here = 0;
      for (const auto& f : faces) {
        const auto a = normal(rest, f), b = normal(p, f);
        const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        here += dot <= 0;
        worst_cos =
            std::min(worst_cos, dot / std::sqrt((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (b[0] * b[0] + b[1] * b[1] + b[2] * b[2])));
      }
      inverted += here;
      folded += here > 0;
      ++frames;
    }
    std::printf("%ld frames: max volume change %.6f%%, max key miss %.2e mm, %ld inverted faces in %ld frames, largest turn %.1f deg, %s\n",
                frames, 100 * dv, miss, inverted, folded, std::acos(std::clamp(worst_cos, -1.0, 1.0)) * 180 / M_PI,
                finite ? "all finite" : "NOT FINITE");
    if (!check) return 0;
    return finite && dv <= 1e-6 && miss <= 1e-3 && inverted == 0 ? 0 : 1;
  });
}
