// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/tongue_mesh.h"

#include "glossa/mesh/key_placement.h"
#include "glossa/mesh/loft.h"
#include "glossa/mesh/remesh.h"
#include "glossa/util/error.h"

namespace glossa::mesh {

TongueMesh build_tongue_mesh(const ContourStack& stack, const TongueMeshOptions& o, const std::string& name) {
  TongueMesh t;
  t.mesh = loft_contours(stack, o.points, name);
  check_closed_mesh(t.mesh, name + " (lofted)");
  try {
    t.keys = o.landmarks ? keys_from_landmarks(t.mesh, *o.landmarks, o.band) : keys_along_midline(t.mesh, o.key_distances, o.band);
  } catch (const Error& e) {
    throw Error(name, "key vertices", e.what());
  }
  if (o.remesh > 0) {
    t.keys = remesh_keeping_keys(t.mesh, o.remesh, t.keys);
    check_closed_mesh(t.mesh, name + " (remeshed)");
  }
  t.report = check_closed_mesh(t.mesh, name);
  return t;
}

}  // namespace glossa::mesh
