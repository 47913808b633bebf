// SPDX-License-Identifier: GPL-3.0-or-later
// arap_frames — the reference side of bench/tdeform.bench: the same motion through CGAL's
// Surface_mesh_deformation (as-rigid-as-possible, Sorkine & Alexa 2007) with the same mesh and
// the same three handles, one thread (bench helper, not installed).
//
//   arap_frames MESH KEYS REGISTRATION TRAJECTORY [ITERATIONS]
// TRAJECTORY: float32 frames of T1x T1y T2x T2y T3x T3y (EMA mm), as tdeform reads it; the
// handles go where tdeform puts the key vertices (registered x, y; rest z). ROI: every vertex.
// Prints frames, frames per second, the largest key miss and the largest volume change.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_deformation.h>

#include "glossa/io/raw_float.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/registration.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/error.h"

using namespace glossa;
using namespace glossa::mesh;

int main(int argc, char** argv) {
  if (argc < 5 || argc > 6) {
    std::fprintf(stderr, "usage: arap_frames MESH KEYS REGISTRATION TRAJECTORY [ITERATIONS]\n");
    return 2;
  }
  try {
    Mesh m = read_mesh(argv[1]);
    const KeyVertices keys = read_keys(argv[2], m.number_of_vertices());
    const Registration reg = read_registration(argv[3]);
    const unsigned iterations = argc == 6 ? static_cast<unsigned>(std::stoul(argv[5])) : 5;
    const double v0 = CGAL::Polygon_mesh_processing::volume(m);
    CGAL::Surface_mesh_deformation<Mesh> arap(m);
    arap.insert_roi_vertices(m.vertices().begin(), m.vertices().end());
    std::array<Mesh::Vertex_index, 3> handle;
    for (int k = 0; k < 3; ++k) {
      handle[k] = Mesh::Vertex_index(static_cast<Mesh::size_type>(keys.index[k]));
      arap.insert_control_vertex(handle[k]);
    }
    const auto start = std::chrono::steady_clock::now();
    if (!arap.preprocess()) throw Error(argv[1], "", "CGAL's ARAP preprocessing failed");
    io::RawFrameReader frames(argv[4], 6);
    float f[6];
    long long n = 0;
    double key_miss = 0, volume_change = 0;
    while (frames.next(f)) {
      for (int k = 0; k < 3; ++k) {
        const auto xy = reg.apply(f[2 * k], f[2 * k + 1]);
        arap.set_target_position(handle[k], Point(xy[0], xy[1], keys.position[k].z));
      }
      arap.deform(iterations, 0);
      for (int k = 0; k < 3; ++k) {
        const auto xy = reg.apply(f[2 * k], f[2 * k + 1]);
        const Point& p = m.point(handle[k]);
        key_miss = std::max(key_miss, std::hypot(p.x() - xy[0], p.y() - xy[1]));
      }
      volume_change = std::max(volume_change, std::abs(CGAL::Polygon_mesh_processing::volume(m) - v0) / v0);
      ++n;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%lld frames, %.0f frames/s, %u iterations, key miss %.2e mm, volume change %.3f %%\n", n, static_cast<double>(n) / s,
                iterations, key_miss, 100 * volume_change);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arap_frames: %s\n", e.what());
    return 1;
  }
}
