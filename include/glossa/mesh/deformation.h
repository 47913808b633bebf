// SPDX-License-Identifier: GPL-3.0-or-later
// The volume-preserving deformable tongue: eq. 5-16 of the paper.
//
// Each rest triangle (p1, p2, p3) gets a fourth vertex p4 = p1 + unit normal (eq. 6); its
// deformation is Q = P^ P^-1 with P = [p2-p1, p3-p1, p4-p1] (eq. 7-9). The deformed mesh
// minimises E = 1/2 sum ||Q_i - I||^2 (eq. 10-11) over the deformed vertices and fourth
// vertices, with the key vertices fixed at their targets (eq. 12) and the volume equal to the
// rest volume (eq. 13-14). Without the volume constraint this is a linear least-squares
// problem  min ||A U - b||^2  (eq. 15) whose matrix is the same for x, y and z and for every
// frame: A'A (keys eliminated) is factored once, and a frame costs one solve with three
// right-hand sides — and as the solution is linear in the key targets, it is precomputed for
// them. The volume constraint (eq. 16) is met by Lagrange-Newton steps: each takes the
// correction direction H^-1 dV/du (from directions already solved where they suffice) and the
// multiplier that makes V equal V0 along it (exactly: V is a cubic along it; or, for a small
// later step, from V's linearisation, kept if the volume is then within 1e-3 of the tolerance).
//
// Shapes: rest vertices N x 3, faces M x 3 (counter-clockwise seen from outside), keys 3.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glossa::mesh {

// The smooth model's defaults (--model smooth), chosen on the Haskins motion over three mesh
// resolutions (docs/tools/tdeform.md, scripts/fold-study.sh).
inline constexpr double kSmoothBendingLength = 10;  // mm
inline constexpr double kSmoothHandleRadius = 4;    // mm of surface

struct DeformOptions {
  bool preserve_volume = true;
  double volume_tolerance = 1e-9;  // |V - V0| / V0
  int max_newton = 20;
  // Newton stops when the Lagrangian's gradient is this small relative to the volume term
  // (lambda dV/du): the vertices are then within about this fraction of the volume correction
  // (typically < 1 mm) of the exact optimum — 1e-5 of it is below float32's resolution at the
  // tongue's coordinates (7.6e-6 mm at 100 mm). Solved directions kept from earlier steps stand
  // in for a solve when they span dV/du to half of it.
  double stationarity_tolerance = 1e-5;
  // Each key carries the patch of surface within this geodesic distance of it (mm, at rest): in
  // the paper's model rigidly translated; in the smooth one as a piece stiffer in bending, free to
  // turn (bending_rows.h). 0: the key vertex alone (the paper's eq. 12).
  double handle_radius = 0;
  // The smooth mode: the energy gains the bending of the displacement, weighed so that this
  // length (mm) is where it takes over from the paper's stretching term; 0: the paper's energy
  // alone. A pulled key then spreads its strain over about this length of tongue, whatever the
  // mesh, and no triangle turns over (docs/tools/tdeform.md).
  double bending_length = 0;
  bool report_energy = true;  // compute E every frame (costs about a solve)
  // The plain path: every frame from scratch and every Newton step solved exactly (slow; the
  // reference the fast path is tested against).
  bool plain = false;
};

// The options of a named model, as tdeform's --model gives them: "paper" (the paper's energy,
// the key vertices alone unless handle_radius is given) or "smooth" (the bending too, over
// bending_length, default kSmoothBendingLength, and patches of kSmoothHandleRadius unless
// handle_radius is given). Throws std::invalid_argument on another name or on a bending length
// for the paper's model.
DeformOptions model_options(const std::string& model, std::optional<double> handle_radius = {}, std::optional<double> bending_length = {});

// What a key carries: its patch's vertices and surface area (mm^2, their lumped areas).
struct HandlePatch {
  int vertices = 0;
  double area = 0;
};

struct FrameReport {
  double energy = 0;
  double volume = 0;
  int newton_steps = 0;
  int cubic_steps = 0;       // of them, those whose lambda came from the volume's cubic (a pass
                             // over the faces); the others from its linearisation
  int solves = 0;            // back-substitutions (the volume correction's; the rest is precomputed)
  double solve_seconds = 0;  // the time they took
};

class TongueDeformer {
 public:
  // Throws glossa::Error on a degenerate rest triangle, a key out of range, or keys that
  // repeat.
  TongueDeformer(std::vector<std::array<double, 3>> rest, std::vector<std::array<int, 3>> faces, std::array<std::size_t, 3> keys,
                 DeformOptions options = {});
  ~TongueDeformer();
  TongueDeformer(TongueDeformer&&) noexcept;

  // Deforms with the key vertices at `targets` (mm); out: N x 3 vertex positions. Frames are
  // meant to come in order: each starts from the previous one's volume gradient, and the
  // directions solved for earlier frames are reused (results agree to the tolerance).
  FrameReport deform(const std::array<std::array<double, 3>, 3>& targets, std::vector<std::array<double, 3>>& out);
  // Forgets the frames before: the next frame is deformed as a new deformer's first one is, so a
  // sequence after restart() gives the same bits whatever came before it.
  void restart();

  double rest_volume() const;
  std::array<HandlePatch, 3> handles() const;
  // E of any vertex positions (the fourth vertices chosen optimally for them).
  double energy_of(const std::vector<std::array<double, 3>>& positions) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// (1/6) sum over faces of p1 . (p2 x p3): eq. 14.
double mesh_volume(const std::vector<std::array<double, 3>>& v, const std::vector<std::array<int, 3>>& f);

}  // namespace glossa::mesh
