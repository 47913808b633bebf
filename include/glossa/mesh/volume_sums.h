// The sums over a closed triangle mesh that the volume constraint needs every frame: the volume,
// its cubic along a direction, and its gradient at the vertices. They are the inner loops of
// tdeform, so they are laid out for vector lanes: faces as three index arrays, and the corners
// around the vertices slot by slot. Each sum is taken in kLanes interleaved partial sums added
// in a fixed order, so every instruction set gives the same bits.
//
// Vertex positions are N x 3, row-major (x y z of vertex 0, then of vertex 1, ...).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace glossa::mesh {

struct FaceLists {
  std::vector<int> a, b, c;  // 3 x the vertex index of each face's corners, counter-clockwise
  FaceLists() = default;
  explicit FaceLists(const std::vector<std::array<int, 3>>& faces);
};

// (1/6) sum over faces of a . (b x c).
double volume(const FaceLists& f, const double* x);

// V(x - lambda d) = c[0] + c[1] lambda + c[2] lambda^2 + c[3] lambda^3.
void volume_cubic(const FaceLists& f, const double* x, const double* d, double c[4]);

// dV/dx at a chosen set of vertices ("rows"), for each 1/6 of the sum over the faces around it
// of the cross product of the face's next and previous corners. The rows are ordered by the
// number of faces around them, most first, so that corner slot s is a prefix of the rows.
class CornerSlots {
 public:
  // corners[r]: the (next, previous) vertex pairs of row r's faces; rows must come with
  // non-increasing sizes (throws std::invalid_argument otherwise).
  CornerSlots() = default;
  explicit CornerSlots(const std::vector<std::vector<std::array<int, 2>>>& corners);
  std::size_t rows() const { return rows_; }
  // Writes the gradient's x, y, z of each row to gx, gy, gz (rows() each, not overlapping x).
  void gradient(const double* x, double* gx, double* gy, double* gz) const;

 private:
  std::size_t rows_ = 0;
  std::vector<int> count_;  // slot s: rows 0 .. count_[s] - 1 have an s-th corner
  std::vector<int> start_;  // slot s's first entry in next_ / prev_
  std::vector<int> next_, prev_;  // 3 x vertex index
};

}  // namespace glossa::mesh
