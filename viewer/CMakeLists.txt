# SPDX-License-Identifier: GPL-3.0-or-later
# The browser viewer: its files and three.js (npm, pinned by package-lock.json), into
# share/glossa/viewer; playwright-core (for the tests) stays in the build tree.
set(GLOSSA_VIEWER_DIR ${GLOSSA_SHARE_DIR}/viewer)
set(GLOSSA_NPM_DIR ${PROJECT_BINARY_DIR}/viewer-npm)
set(src ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_command(
  OUTPUT ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_NPM_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${src}/package.json ${src}/package-lock.json ${GLOSSA_NPM_DIR}
  COMMAND ${NPM} ci --prefix ${GLOSSA_NPM_DIR} --no-audit --no-fund --loglevel=error
  DEPENDS ${src}/package.json ${src}/package-lock.json
  COMMENT "Installing three.js and playwright-core from npm")
add_custom_command(
  OUTPUT ${GLOSSA_VIEWER_DIR}/index.html
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_VIEWER_DIR}/lib/addons/controls
  COMMAND ${CMAKE_COMMAND} -E copy ${src}/index.html ${src}/viewer.js ${src}/style.css ${GLOSSA_VIEWER_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js
          ${GLOSSA_NPM_DIR}/node_modules/three/build/three.core.js ${GLOSSA_NPM_DIR}/node_modules/three/LICENSE ${GLOSSA_VIEWER_DIR}/lib
  COMMAND ${CMAKE_COMMAND} -E copy ${GLOSSA_NPM_DIR}/node_modules/three/examples/jsm/controls/OrbitControls.js
          ${GLOSSA_VIEWER_DIR}/lib/addons/controls
  DEPENDS ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js ${src}/index.html ${src}/viewer.js ${src}/style.css
  COMMENT "Building the viewer")
add_custom_target(viewer ALL DEPENDS ${GLOSSA_VIEWER_DIR}/index.html)
set_property(GLOBAL APPEND PROPERTY GLOSSA_INSTALLED_TARGETS viewer)
install(DIRECTORY ${GLOSSA_VIEWER_DIR} DESTINATION ${CMAKE_INSTALL_DATADIR}/glossa)
