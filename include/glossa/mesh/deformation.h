// The volume-preserving deformable tongue: eq. 5-16 of the paper.
//
// Each rest triangle (p1, p2, p3) gets a fourth vertex p4 = p1 + unit normal (eq. 6); its
// deformation is Q = P^ P^-1 with P = [p2-p1, p3-p1, p4-p1] (eq. 7-9). The deformed mesh
// minimises E = 1/2 sum ||Q_i - I||^2 (eq. 10-11) over the deformed vertices and fourth
// vertices, with the key vertices fixed at their targets (eq. 12) and the volume equal to the
// rest volume (eq. 13-14). Without the volume constraint this is a linear least-squares
// problem  min ||A U - b||^2  (eq. 15) whose matrix is the same for x, y and z and for every
// frame: A'A (keys eliminated) is factored once, and a frame costs one solve with three
// right-hand sides. The volume constraint (eq. 16) is met by Lagrange-Newton steps: each
// linearises V, takes the multiplier from one more solve, and finds the step along the
// correction that makes V exactly V0 (V is a cubic along it).
//
// Shapes: rest vertices N x 3, faces M x 3 (counter-clockwise seen from outside), keys 3.
#pragma once

#include <array>
#include <memory>
#include <vector>

namespace glossa::mesh {

struct DeformOptions {
  bool preserve_volume = true;
  double volume_tolerance = 1e-9;  // |V - V0| / V0
  int max_newton = 20;
  double multiplier_tolerance = 1e-8;  // Newton stops when the multiplier changes less (relative)
  bool report_energy = true;           // compute E every frame (costs about a solve)
};

struct FrameReport {
  double energy = 0;
  double volume = 0;
  int newton_steps = 0;
};

class TongueDeformer {
 public:
  // Throws glossa::Error on a degenerate rest triangle, a key out of range, or keys that
  // repeat.
  TongueDeformer(std::vector<std::array<double, 3>> rest, std::vector<std::array<int, 3>> faces,
                 std::array<std::size_t, 3> keys, DeformOptions options = {});
  ~TongueDeformer();
  TongueDeformer(TongueDeformer&&) noexcept;

  // Deforms with the key vertices at `targets` (mm); out: N x 3 vertex positions.
  FrameReport deform(const std::array<std::array<double, 3>, 3>& targets, std::vector<std::array<double, 3>>& out);

  double rest_volume() const;
  // E of any vertex positions (the fourth vertices chosen optimally for them).
  double energy_of(const std::vector<std::array<double, 3>>& positions) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// (1/6) sum over faces of p1 . (p2 x p3): eq. 14.
double mesh_volume(const std::vector<std::array<double, 3>>& v, const std::vector<std::array<int, 3>>& f);

}  // namespace glossa::mesh
