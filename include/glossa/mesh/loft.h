// SPDX-License-Identifier: GPL-3.0-or-later
// From a contour stack to a closed triangle mesh (section 4.1 of the paper).
//
// Each contour is resampled to the same number of points by arc length (a contour that already
// has that many points is kept as it is); each is turned so
// that its points follow those of the previous contour with the least twist (the cyclic
// shift whose band to it has the shortest diagonals); neighbouring contours are joined by the
// band of triangles whose diagonals are shortest in sum; the ends are closed by fans to their
// apexes (or the contours' centroids). Faces point outwards.
#pragma once

#include "glossa/mesh/contour_stack.h"
#include "glossa/mesh/surface_mesh.h"

namespace glossa::mesh {

// n points equally spaced by arc length around the closed polygon, starting at its first point.
std::vector<Vec3> resample_closed(const std::vector<Vec3>& polygon, int n);
// n of the polygon's own points, starting with its first, chosen so that the n-gon through them
// keeps closest to the polygon: the least largest distance of a dropped point from its chord,
// then among those the least summed squared distance (dynamic programming); corners and crests
// are kept where even spacing would cut them. The n-gon never crosses itself (a simple polygon
// in, as a mesh section is).
std::vector<Vec3> simplify_closed(const std::vector<Vec3>& polygon, int n);

// The Hausdorff distance between two closed polygons (both ways, each sampled along its edges
// at most 0.05 mm apart), and where it is reached (on whichever polygon is further out). For a
// contour against the section it was sampled from.
double closed_polygon_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, Vec3* where = nullptr);

// Throws glossa::Error (naming `name` and the contour) on a self-intersecting contour, one
// whose direction of travel is the opposite of its neighbour's, or fewer than 2 contours.
Mesh loft_contours(const ContourStack& stack, int points, const std::string& name);

// Newell's normal of a closed polygon (length = twice the area of its projection).
Vec3 polygon_normal(const std::vector<Vec3>& p);

}  // namespace glossa::mesh
