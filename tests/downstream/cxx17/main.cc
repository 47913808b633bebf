// SPDX-License-Identifier: GPL-3.0-or-later
// The libraries' headers as a C++17 project includes them, and one call into each of the HMM
// side, the audio side and the tongue: a sound file's frames, an MMF's models, the tongue's volume.
//
//   cxx17 SOUND MMF TONGUE.off TONGUE.keys   -> one line
#include <cstdio>

#include "glossa/audio/sound_file.h"
#include "glossa/gen/model_system.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/window.h"
#include "glossa/mesh/animation.h"
#include "glossa/mesh/mesh_arrays.h"

int main(int argc, char** argv) {
  if (argc != 5) return 2;
  try {
    const glossa::audio::Sound s = glossa::audio::read_sound(argv[1]);
    glossa::hmm::ModelSet set;
    glossa::hmm::load_mmf(argv[2], set);
    const glossa::mesh::MeshArrays m = glossa::mesh::read_mesh_arrays(argv[3]);
    const glossa::mesh::KeyVertices k = glossa::mesh::read_keys(argv[4], m.vertices.size());
    const glossa::mesh::TongueDeformer t(m.vertices, m.faces, k.index);
    std::printf("%zu samples, %zu models, %zu windows, %.0f mm^3\n", s.frames(), set.models.size(), glossa::io::default_windows().size(),
                t.rest_volume());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cxx17: %s\n", e.what());
    return 1;
  }
}
