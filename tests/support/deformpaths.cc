// SPDX-License-Identifier: GPL-3.0-or-later
// deformpaths — the deformer's fast path against its plain path on a trajectory (test helper,
// not installed).
//
//   deformpaths [--stationarity S] [--handle-radius R] [--no-volume] MESH KEYS REGISTRATION TRAJECTORY
// Deforms every frame (T1x T1y ... T3y float32, EMA frame; z: the keys' rest z) both ways in
// double precision and prints the largest vertex difference (mm), the largest relative volume
// error of each path and the plain path's Newton steps a frame.
#include <cmath>
#include <cstdio>

#include "cli/cli.h"
#include "glossa/io/raw_float.h"
#include "glossa/mesh/deformation.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/registration.h"
#include "glossa/mesh/surface_mesh.h"

using namespace glossa;
using namespace glossa::mesh;

int main(int argc, char** argv) {
  std::string mesh, keys, reg, traj;
  DeformOptions fast_opt;
  bool no_volume = false;
  CLI::App app{"the deformer's fast path against its plain path", "deformpaths"};
  app.add_option("--stationarity", fast_opt.stationarity_tolerance);
  app.add_option("--handle-radius", fast_opt.handle_radius);
  app.add_option("--bending-length", fast_opt.bending_length, "the smooth model");
  app.add_flag("--no-volume", no_volume);
  app.add_option("MESH", mesh)->required();
  app.add_option("KEYS", keys)->required();
  app.add_option("REG", reg)->required();
  app.add_option("TRAJ", traj)->required();
  return cli::run(app, argc, argv, [&] {
    auto [rest, faces] = to_arrays(read_mesh(mesh));
    const KeyVertices k = read_keys(keys, rest.size());
    const Registration r = read_registration(reg);
    fast_opt.preserve_volume = !no_volume;
    DeformOptions plain_opt = fast_opt;
    plain_opt.plain = true;
    TongueDeformer fast(rest, faces, k.index, fast_opt), plain(rest, faces, k.index, plain_opt);
    const double V0 = fast.rest_volume();
    io::RawFrameReader tr(traj, 6);
    float f[6];
    double worst = 0, fast_dv = 0, plain_dv = 0;
    long frames = 0, steps = 0;
    std::vector<std::array<double, 3>> a, b;
    while (tr.next(f)) {
      std::array<std::array<double, 3>, 3> t;
      for (int j = 0; j < 3; ++j) {
        const auto xy = r.apply(f[2 * j], f[2 * j + 1]);
        t[j] = {xy[0], xy[1], rest[k.index[j]][2]};
      }
      const FrameReport fr = fast.deform(t, a), pr = plain.deform(t, b);
      for (std::size_t v = 0; v < a.size(); ++v)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[v][c] - b[v][c]));
      fast_dv = std::max(fast_dv, std::abs(fr.volume - V0) / V0);
      plain_dv = std::max(plain_dv, std::abs(pr.volume - V0) / V0);
      steps += pr.newton_steps;
      ++frames;
    }
    std::printf("%ld frames: max |fast - plain| %.3e mm; volume error fast %.2e, plain %.2e; plain %.2f Newton steps a frame\n", frames,
                worst, fast_dv, plain_dv, frames ? static_cast<double>(steps) / static_cast<double>(frames) : 0.0);
    return 0;
  });
}
