// SPDX-License-Identifier: GPL-3.0-or-later
// glossa from outside: a smooth trajectory by MLPG (eq. 4) for two static dimensions, then the
// default tongue deformed so that its keys follow it, with the volume held.
//
//   downstream TONGUE.off TONGUE.keys      -> one line: frames, the largest key miss, volume error
#include <cmath>
#include <cstdio>

#include "glossa/gen/mlpg.h"
#include "glossa/mesh/deformation.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/mesh_arrays.h"
#include "glossa/util/version.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: downstream TONGUE.off TONGUE.keys\n");
    return 2;
  }
  try {
    // 50 frames of a 2-D pdf sequence (statics, deltas, delta-deltas) whose means step from 0 to 4 mm.
    const auto windows = glossa::gen::regression_windows(2, 1, 1);  // static, delta, delta-delta
    glossa::gen::PdfSequence pdfs;
    pdfs.frames = 50;
    pdfs.windows = static_cast<int>(windows.size());
    pdfs.static_dim = 2;
    pdfs.mean.assign(pdfs.frames * pdfs.width(), 0.0);
    pdfs.precision.assign(pdfs.frames * pdfs.width(), 1.0);
    for (int t = 0; t < pdfs.frames; ++t)
      for (int m = 0; m < 2; ++m) pdfs.mean_at(t, 0, m) = t < 25 ? 0.0 : 4.0;
    const std::vector<double> c = glossa::gen::mlpg(pdfs, windows);

    auto [rest, faces] = glossa::mesh::read_mesh_arrays(argv[1]);
    const glossa::mesh::KeyVertices keys = glossa::mesh::read_keys(argv[2], rest.size());
    glossa::mesh::TongueDeformer tongue(rest, faces, keys.index);
    double miss = 0, verr = 0;
    std::vector<std::array<double, 3>> out;
    for (int t = 0; t < pdfs.frames; ++t) {
      std::array<std::array<double, 3>, 3> target;
      for (int k = 0; k < 3; ++k) target[k] = rest[keys.index[k]];
      target[0][0] += c[2 * t];      // the tip forward
      target[1][1] += c[2 * t + 1];  // the body up
      const auto r = tongue.deform(target, out);
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) miss = std::max(miss, std::abs(out[keys.index[k]][d] - target[k][d]));
      verr = std::max(verr, std::abs(r.volume / tongue.rest_volume() - 1));
    }
    std::printf("glossa %s: %d frames, largest key miss %.2e mm, volume error %.2e\n", glossa::version(), pdfs.frames, miss, verr);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "downstream: %s\n", e.what());
    return 1;
  }
}
