// SPDX-License-Identifier: GPL-3.0-or-later
// The default tongue for the Python package's data: what mrcontour2mesh makes of the committed
// contours with its default options (the same library call, the same files), for builds that
// have no programs (pip install).
//
//   default_tongue CONTOURS OUT.off OUT.keys
#include <cstdio>
#include <exception>

#include "glossa/mesh/key_vertices.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/mesh/tongue_mesh.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: default_tongue CONTOURS OUT.off OUT.keys\n");
    return 2;
  }
  try {
    const glossa::mesh::TongueMesh t = glossa::mesh::build_tongue_mesh(glossa::mesh::read_contours(argv[1]), {}, argv[1]);
    glossa::mesh::write_mesh(argv[2], t.mesh);
    glossa::mesh::write_keys(argv[3], t.keys);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "default_tongue: %s\n", e.what());
    return 1;
  }
}
