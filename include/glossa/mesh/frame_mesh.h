// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh a deformed frame is shown as: the deformed tongue itself, or that mesh subdivided
// by OpenMesh's modified butterfly scheme (interpolating: every vertex of the deformed mesh,
// the keys too, stays exactly where the deformation put it, and each level puts a new vertex
// on every edge), with per-vertex normals so that it renders smooth. The deformation stays on
// the coarse mesh; only what is written is finer.
//
// The tension t scales each new vertex's move from its edge's midpoint (t = 1: the scheme as
// published; t = 0: the coarse mesh itself, finer): the butterfly's surface bulges out of a
// coarse mesh's long edges, on the default tongue by 2.2 % of its volume at t = 1 (0.09 % on
// a 4x finer remesh), by 0.66 - 0.91 % at t = 0.3 for 1 to 3 levels.
//
// The coarse vertices keep their numbers (0 .. N-1) and the new ones follow; the faces are the
// same for every frame.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace glossa::mesh {

class FrameMesh {
 public:
  // Throws glossa::Error if the faces do not form a manifold mesh of `vertices` vertices.
  FrameMesh(std::size_t vertices, const std::vector<std::array<int, 3>>& faces, int subdivisions, double tension = kDefaultTension);
  static constexpr double kDefaultTension = 0.3;
  ~FrameMesh();
  FrameMesh(FrameMesh&&) noexcept;

  int subdivisions() const;
  std::size_t vertices() const;  // of the output mesh
  const std::vector<std::array<int, 3>>& faces() const;

  // The output mesh of one frame from the coarse vertex positions: its vertices and, unless
  // `normals` is null, unit per-vertex normals (OpenMesh's: the normalised sum of the faces'
  // unit normals around each).
  void shape(const std::vector<std::array<double, 3>>& coarse, std::vector<std::array<double, 3>>& vertices,
             std::vector<std::array<double, 3>>* normals);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An OBJ file: "v x y z" and "vn x y z" lines (mm, 6 decimals) and "f a//a b//b c//c" faces.
std::string format_obj(const std::vector<std::array<double, 3>>& vertices, const std::vector<std::array<double, 3>>& normals,
                       const std::vector<std::array<int, 3>>& faces);

}  // namespace glossa::mesh
