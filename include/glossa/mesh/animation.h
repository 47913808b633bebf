// SPDX-License-Identifier: GPL-3.0-or-later
// From an articulatory trajectory to tongue frames: what tdeform does between reading and
// writing. Each sensor frame (T1x T1y T2x T2y T3x T3y, mm, EMA frame) is registered into the
// mesh's frame (registration.h), the three key vertices are put there, and the tongue is
// deformed (deformation.h). A key's lateral coordinate z is its rest z; when the sensors carry
// z too (3-D EMA) and a lateral reference is set, it is rest z + scale (z - the reference
// frame's z): the reference frame still maps onto the rest keys, and a sensor that moves
// sideways moves its key as far as the registration scales the midsagittal plane.
// FrameResampler changes the frame rate on the way.
//
//   mesh::TongueAnimator anim(rest, keys, mesh::registration_to_keys(first_frame, rest, keys), {});
//   mesh::MeshSequenceWriter out("frames", rest.vertices.size(), rest.faces, {});
//   for (const SensorFrame& f : trajectory) out.write(anim.deform(f));
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glossa/mesh/deformation.h"
#include "glossa/mesh/frame_mesh.h"
#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/mesh_arrays.h"
#include "glossa/mesh/registration.h"

namespace glossa::mesh {

// T1x T1y T2x T2y T3x T3y, then T1z T2z T3z (mm); the z are 0 unless the sensors carry them.
using SensorFrame = std::array<double, 9>;

// A frame as trajectories give it: 6 values (x y of T1, T2, T3) or 9 (x y z of each).
template <class T>
SensorFrame sensor_frame(const T* v, int dim) {
  SensorFrame f{};
  const int stride = dim == 9 ? 3 : 2;
  for (int k = 0; k < 3; ++k) {
    f[2 * k] = v[stride * k];
    f[2 * k + 1] = v[stride * k + 1];
    if (dim == 9) f[6 + k] = v[stride * k + 2];
  }
  return f;
}
// Its midsagittal part, T1x T1y T2x T2y T3x T3y.
inline std::array<double, 6> sensor_xy(const SensorFrame& f) { return {f[0], f[1], f[2], f[3], f[4], f[5]}; }
using Point3 = std::array<double, 3>;

// The registration that puts the sensors of `reference` on the keys' rest positions.
Registration registration_to_keys(const SensorFrame& reference, const MeshArrays& rest, const KeyVertices& keys);

// Output frame k at time k / out_rate from input frame i at i / in_rate, each interpolated
// linearly between the input frames around it (the first output is the first input; the last
// output is at or before the last input). Constant memory: frames go through as they come.
class FrameResampler {
 public:
  FrameResampler(double in_rate, double out_rate);  // out_rate 0: the input's rate
  // Takes the next input frame; appends to `out` (cleared first) the output frames it completes.
  void push(const SensorFrame& frame, std::vector<SensorFrame>& out);
  long long frames_in() const { return in_; }
  long long frames_out() const { return out_; }

 private:
  double in_rate_, out_rate_;
  SensorFrame prev_{};
  long long in_ = 0, out_ = 0;
};

// What the frames so far took.
struct AnimationStats {
  long long frames = 0;
  double max_volume_error = 0;  // |V - V0| / V0
  double max_key_miss = 0;      // mm, a key vertex from its target
  double energy_sum = 0;        // with DeformOptions::report_energy
  long long newton_steps = 0, cubic_steps = 0, solves = 0;
  double solve_seconds = 0;
};

class TongueAnimator {
 public:
  // Throws glossa::Error as TongueDeformer does (a degenerate rest triangle, bad keys).
  TongueAnimator(const MeshArrays& rest, const KeyVertices& keys, const Registration& registration, const DeformOptions& options = {});

  // The key targets of a sensor frame, in the mesh's frame (mm).
  std::array<Point3, 3> key_targets(const SensorFrame& sensors) const;
  // Deforms for one sensor frame; the vertices (N x 3, mm) stay valid until the next call.
  // Frames are meant to come in order (each starts from the previous one).
  const std::vector<Point3>& deform(const SensorFrame& sensors);

  // A new sequence: the deformer forgets the frames before (TongueDeformer::restart) and the
  // statistics (and the frame numbers in errors) start again from 0.
  void restart();

  const FrameReport& last_report() const { return report_; }
  const AnimationStats& stats() const { return stats_; }
  double rest_volume() const { return deformer_.rest_volume(); }
  TongueDeformer& deformer() { return deformer_; }  // for frames given as key targets
  const Registration& registration() const { return registration_; }
  void set_registration(const Registration& r) { registration_ = r; }
  // The sensors' z in the reference frame: from now on the frames' z move the keys sideways.
  void set_lateral_reference(const std::array<double, 3>& z) { lateral_reference_ = z; }

 private:
  TongueDeformer deformer_;
  Registration registration_;
  std::optional<std::array<double, 3>> lateral_reference_;
  std::array<Point3, 3> rest_keys_;
  std::array<std::size_t, 3> key_index_;
  std::vector<Point3> vertices_;
  FrameReport report_;
  AnimationStats stats_;
};

// Where deformed frames go, one at a time, as they are made.
class FrameWriter {
 public:
  virtual ~FrameWriter() = default;
  // `coarse`: the deformed vertices (N x 3, in the rest mesh's order).
  virtual void write(const std::vector<Point3>& coarse) = 0;
  // After the last frame: makes the output whole (a writer not finished leaves nothing behind
  // but the frames already written as whole files).
  virtual void finish() {}
  virtual long long frames() const = 0;
};

// How frames are shown: subdivided (frame_mesh.h) or not.
struct ShownMesh {
  int subdivide = 0;
  double tension = FrameMesh::kDefaultTension;
};

// DIR/frame_00000.obj, ... (or .ply: binary little-endian, float32, with normals), each file
// written whole; the shown mesh's vertices with per-vertex normals.
class MeshSequenceWriter : public FrameWriter {
 public:
  enum class Format { obj, ply };
  // Creates DIR. Throws glossa::Error if the faces are not a manifold mesh of `vertices`.
  MeshSequenceWriter(std::string dir, std::size_t vertices, const std::vector<std::array<int, 3>>& faces, const ShownMesh& shown,
                     Format format = Format::obj);
  void write(const std::vector<Point3>& coarse) override;
  long long frames() const override { return written_; }
  // The file of frame k.
  std::string path_of(long long k) const;

 private:
  std::string dir_;
  Format format_;
  FrameMesh mesh_;
  std::vector<Point3> vertices_, normals_;
  long long written_ = 0;
};

// N x 3 float32 vertex positions per frame, native order, into one file ('-': stdout) that
// appears whole at finish(); into a pipe or a terminal, each frame as soon as it is written.
class RawSequenceWriter : public FrameWriter {
 public:
  RawSequenceWriter(const std::string& path, std::size_t vertices, const std::vector<std::array<int, 3>>& faces, const ShownMesh& shown);
  ~RawSequenceWriter() override;
  void write(const std::vector<Point3>& coarse) override;
  void finish() override;
  long long frames() const override { return written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long long written_ = 0;
};

// One mesh as a binary little-endian PLY: float32 vertices and normals, int32 faces.
std::string format_ply(const std::vector<Point3>& vertices, const std::vector<Point3>& normals,
                       const std::vector<std::array<int, 3>>& faces);

}  // namespace glossa::mesh
