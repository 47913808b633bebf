// SPDX-License-Identifier: GPL-3.0-or-later
// Slicing a closed mesh into MR-like contours (mesh2contours), with CGAL's Polygon_mesh_slicer.
//
// Parallel: `slices` planes perpendicular to an axis, spread between the mesh's extremes (a
// margin of `margin` mm inside each end). Fan: planes through a line (the axis, through
// `centre`) at angles spread over [fan_from, fan_to] degrees, as oblique MR stacks are taken.
// Each slice keeps its longest closed polyline, sampled at `points` of its own points chosen
// to keep the sampled outline closest to it (simplify_closed; --even: even spacing), turned to run counter-clockwise about the slice's
// normal, starting at its topmost point. The parallel end planes move inwards until they cut one closed section; the points beyond them
// give each end an apex.
#pragma once

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

struct SliceOptions {
  enum class Mode { parallel, fan } mode = Mode::parallel;
  int slices = 40;
  int points = 18;
  Vec3 axis{1, 0, 0};                  // parallel: plane normal; fan: the line the planes turn about
  Vec3 centre{0, 0, 0};                // fan: a point on that line
  double fan_from = -80, fan_to = 80;  // degrees, fan only
  double margin = 0.5;                 // mm, parallel only
  bool even = false;                   // evenly spaced points instead of the closest-fitting ones
};

// How closely a contour follows the section it was sampled from: the Hausdorff distance between
// the two in the slice's plane (closed_polygon_distance), and where it is reached.
struct SectionFit {
  double distance = 0;
  Vec3 where;
};

// Throws glossa::Error if a plane misses the mesh. With `fits`, one SectionFit per contour.
ContourStack slice_mesh(const Mesh& mesh, const SliceOptions& options, std::vector<SectionFit>* fits = nullptr);

}  // namespace glossa::mesh
