// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/version.h"

namespace glossa {

const char* version() { return GLOSSA_VERSION; }

std::string version_line(const std::string& program) { return program + " (glossa) " + version() + ", revision " + revision(); }

}  // namespace glossa
