// SPDX-License-Identifier: GPL-3.0-or-later
#include "key_handles.h"

#include <string>

#include "glossa/util/error.h"

namespace glossa::mesh {

std::vector<Handle> find_handles(const std::vector<std::array<double, 3>>& rest, const std::vector<std::array<int, 3>>& faces,
                                 const std::array<std::size_t, 3>& keys, double radius) {
  std::vector<std::vector<std::size_t>> nbr(rest.size());
  for (const auto& t : faces)
    for (int s = 0; s < 3; ++s) nbr[t[s]].push_back(t[(s + 1) % 3]);
  std::vector<Handle> handles;
  std::vector<int> owner(rest.size(), -1);
  for (int k = 0; k < 3; ++k) {
    const std::size_t key = keys[k];
    const Eigen::Vector3d centre(rest[key].data());
    std::vector<std::size_t> todo{key};
    owner[key] = k;
    while (!todo.empty()) {
      const std::size_t v = todo.back();
      todo.pop_back();
      handles.push_back({v, k, Eigen::Vector3d(rest[v].data()) - centre});
      for (std::size_t w : nbr[v]) {
        if (!((Eigen::Vector3d(rest[w].data()) - centre).norm() <= radius)) continue;
        if (owner[w] == k) continue;
        if (owner[w] >= 0)
          throw Error("the handles of T" + std::to_string(owner[w] + 1) + " and T" + std::to_string(k + 1) + " overlap (handle radius " +
                      std::to_string(radius) + " mm): make it smaller");
        owner[w] = k;
        todo.push_back(w);
      }
    }
  }
  return handles;
}

}  // namespace glossa::mesh
