// SPDX-License-Identifier: GPL-3.0-or-later
#include "bending_rows.h"

#include <cmath>

#include <Eigen/Geometry>

namespace glossa::mesh {

void append_bending_rows(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                         const std::vector<double>& lumped, double bending_length, const std::vector<double>& stiffness, int first_row,
                         std::vector<Eigen::Triplet<double>>& rows) {
  std::vector<Eigen::Triplet<double>> lap;  // the cotangent Laplacian, positive semidefinite
  double area_sum = 0;
  for (const auto& t : faces) {
    Eigen::Vector3d p[3];
    for (int s = 0; s < 3; ++s) p[s] = Eigen::Vector3d(rest[t[s]].data());
    area_sum += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();  // > 0: checked by the caller
    for (int s = 0; s < 3; ++s) {
      // the corner at s faces the edge (s+1, s+2): its cotangent weighs that edge
      const Eigen::Vector3d e1 = p[(s + 1) % 3] - p[s], e2 = p[(s + 2) % 3] - p[s];
      const double w = 0.5 * e1.dot(e2) / e1.cross(e2).norm();
      const int i = t[(s + 1) % 3], j = t[(s + 2) % 3];
      lap.emplace_back(i, j, -w);
      lap.emplace_back(j, i, -w);
      lap.emplace_back(i, i, w);
      lap.emplace_back(j, j, w);
    }
  }
  const double mean_area = area_sum / static_cast<double>(faces.size());
  for (const auto& e : lap)
    rows.emplace_back(first_row + e.row(), e.col(),
                      e.value() * bending_length * std::sqrt(stiffness[e.row()] / (mean_area * lumped[e.row()])));
}

}  // namespace glossa::mesh
