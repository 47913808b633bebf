# SPDX-License-Identifier: GPL-3.0-or-later
# The parts of glossa that need more than the HMM side does. Each is a cache variable
# GLOSSA_<NAME> = AUTO (on when its dependencies are found), ON (they must be found) or OFF
# (not built, and its dependencies not looked for). The configure step prints what is on, and
# for what is off, why.
#
#   glossa_component(MESH "the deformable tongue ...")   declares GLOSSA_MESH
#   if(glossa_want_MESH) ... find things ... glossa_component_found(MESH found "what is missing") endif()
#   GLOSSA_WITH_MESH is then TRUE or FALSE.

set(GLOSSA_COMPONENT_SUMMARY "")

macro(glossa_component name description)
  set(GLOSSA_${name} AUTO CACHE STRING "${description}: AUTO, ON or OFF")
  set_property(CACHE GLOSSA_${name} PROPERTY STRINGS AUTO ON OFF)
  string(TOUPPER "${GLOSSA_${name}}" _mode)
  if(NOT _mode MATCHES "^(AUTO|ON|OFF|TRUE|FALSE|YES|NO|1|0)$")
    message(FATAL_ERROR "GLOSSA_${name}=${GLOSSA_${name}}: expected AUTO, ON or OFF")
  endif()
  set(GLOSSA_${name}_DESCRIPTION "${description}")
  if(_mode MATCHES "^(OFF|FALSE|NO|0)$")
    set(glossa_want_${name} FALSE)
    set(GLOSSA_WITH_${name} FALSE)
    list(APPEND GLOSSA_COMPONENT_SUMMARY "${name}|off (GLOSSA_${name}=OFF)")
  else()
    set(glossa_want_${name} TRUE)
  endif()
endmacro()

# glossa_component_found(NAME FOUND_VARIABLE MISSING_TEXT)
macro(glossa_component_found name found missing)
  string(TOUPPER "${GLOSSA_${name}}" _mode)
  if(${found})
    set(GLOSSA_WITH_${name} TRUE)
    list(APPEND GLOSSA_COMPONENT_SUMMARY "${name}|on")
  elseif(_mode STREQUAL "AUTO")
    set(GLOSSA_WITH_${name} FALSE)
    list(APPEND GLOSSA_COMPONENT_SUMMARY "${name}|off (${missing})")
  else()
    message(FATAL_ERROR "GLOSSA_${name}=ON, but ${missing} (make deps installs it; or -DGLOSSA_${name}=OFF)")
  endif()
endmacro()

function(glossa_print_components)
  message(STATUS "glossa ${PROJECT_VERSION} components:")
  if(GLOSSA_PROGRAMS)
    message(STATUS "  HMM side (io feat hmm tree gen audio) and its programs: on")
  else()
    message(STATUS "  HMM side (io feat hmm tree gen audio): on; the programs: off (GLOSSA_PROGRAMS=OFF)")
  endif()
  foreach(entry IN LISTS GLOSSA_COMPONENT_SUMMARY)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 state)
    string(TOLOWER "${name}" lower)
    message(STATUS "  ${lower} (${GLOSSA_${name}_DESCRIPTION}): ${state}")
  endforeach()
endfunction()
