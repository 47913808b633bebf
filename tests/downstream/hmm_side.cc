// SPDX-License-Identifier: GPL-3.0-or-later
// glossa's HMM side through pkg-config (no CMake): reads an MMF and prints its models and
// states, one line.
//
//   c++ -std=c++20 hmm_side.cc $(pkg-config --cflags --libs glossa) -o hmm_side && hmm_side MMF
#include <cstdio>

#include "glossa/hmm/mmf.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    glossa::hmm::ModelSet set;
    glossa::hmm::load_mmf(argv[1], set);
    std::printf("%zu models, %zu states, %d dimensions\n", set.models.size(), set.states.size(), set.options.vecsize);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hmm_side: %s\n", e.what());
    return 1;
  }
}
