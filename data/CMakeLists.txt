# SPDX-License-Identifier: GPL-3.0-or-later
# The default tongue: built from the committed contours (tongue/SOURCES.md) by mrcontour2mesh,
# into the build tree's share/glossa (where the tests and the recipe find it) and installed.
add_custom_command(
  OUTPUT ${GLOSSA_SHARE_DIR}/tongue.off ${GLOSSA_SHARE_DIR}/tongue.keys
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_SHARE_DIR}
  COMMAND mrcontour2mesh ${CMAKE_CURRENT_SOURCE_DIR}/tongue/badin_tongue.contours ${GLOSSA_SHARE_DIR}/tongue.off ${GLOSSA_SHARE_DIR}/tongue.keys
  DEPENDS mrcontour2mesh ${CMAKE_CURRENT_SOURCE_DIR}/tongue/badin_tongue.contours
  COMMENT "Building the default tongue mesh")
# Its mouth (the same speaker's palate and jaw, same frame) beside it, for pictures and the viewer.
foreach(part palate jaw)
  configure_file(tongue/${part}.obj ${GLOSSA_SHARE_DIR}/${part}.obj COPYONLY)
endforeach()
add_custom_target(default_tongue ALL DEPENDS ${GLOSSA_SHARE_DIR}/tongue.off)
set_property(GLOBAL APPEND PROPERTY GLOSSA_INSTALLED_TARGETS default_tongue)
install(FILES ${GLOSSA_SHARE_DIR}/tongue.off ${GLOSSA_SHARE_DIR}/tongue.keys tongue/palate.obj tongue/jaw.obj
              tongue/badin_tongue.contours tongue/SOURCES.md tongue/ARTISYNTH_MODELS_LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/glossa)
