// SPDX-License-Identifier: GPL-3.0-or-later
// The sums over a closed triangle mesh that the volume constraint needs every frame: the volume,
// its cubic along a direction, and its gradient at the vertices. They are the inner loops of
// tdeform, so they are laid out for vector lanes. Each vertex is a row of five doubles,
// x y z x y: a cross product needs each point's coordinates rotated (y z x and z x y), and
// these are then plain 4-wide loads at offsets 1 and 2 (the fourth lane is ignored), with no
// shuffles. The faces are three index arrays, and the corners around each vertex are stored
// together, so a vertex's gradient is summed in a register and written once. Every sum is
// taken in a fixed order, so every instruction set gives the same bits.
//
// Vertex positions: N rows of five, row-major, and one double more (the last row's load at
// offset 2 reads it; it is ignored). kRowStride is the five.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace glossa::mesh {

constexpr int kRowStride = 5;

struct FaceLists {
  std::vector<int> a, b, c;  // kRowStride x the vertex index of each face's corners, counter-clockwise
  FaceLists() = default;
  explicit FaceLists(const std::vector<std::array<int, 3>>& faces);
};

// (1/6) sum over faces of a . (b x c).
double volume(const FaceLists& f, const double* x);

// V(x - lambda d) = c[0] + c[1] lambda + c[2] lambda^2 + c[3] lambda^3.
void volume_cubic(const FaceLists& f, const double* x, const double* d, double c[4]);

// dV/dx at a chosen set of vertices ("rows"), for each 1/6 of the sum over the faces around it
// of the cross product of the face's next and previous corners.
class CornerRings {
 public:
  // corners[r]: the (next, previous) vertex pairs of row r's faces.
  CornerRings() = default;
  explicit CornerRings(const std::vector<std::vector<std::array<int, 2>>>& corners);
  std::size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
  // Writes the gradient's x, y, z of each row to gx, gy, gz (rows() each, not overlapping x).
  void gradient(const double* x, double* gx, double* gy, double* gz) const;

 private:
  std::vector<int> start_;        // row r's corners: start_[r] .. start_[r + 1] - 1
  std::vector<int> next_, prev_;  // kRowStride x vertex index
};

}  // namespace glossa::mesh
