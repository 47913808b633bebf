// SPDX-License-Identifier: GPL-3.0-or-later
// glossa's version (the project's, from CMake) and the git revision it was built from.
#pragma once

#include <string>

namespace glossa {

const char* version();   // "0.1.0"
const char* revision();  // the commit built from (`-dirty` with uncommitted changes), or "unknown"
// What `PROGRAM --version` prints: "tdeform (glossa) 0.1.0, revision 1a2b3c4d5e6f".
std::string version_line(const std::string& program);

}  // namespace glossa
