# SPDX-License-Identifier: GPL-3.0-or-later
# glossa_library(): how every glossa library is built.
#
# Each library is built once, position-independent, and linked both ways: glossa_NAME (static,
# what the programs link) and glossa_NAME_shared (libglossa_NAME.so.MAJOR.MINOR). Both are
# installed and exported as glossa::NAME (shared) and glossa::NAME_static (cmake/glossaConfig.cmake.in);
# the global property GLOSSA_LIBRARIES lists them all.
set(GLOSSA_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# glossa_library(NAME SOURCES ... [USES glossa libraries] [PUBLIC targets] [PRIVATE targets])
function(glossa_library name)
  cmake_parse_arguments(L "" "" "SOURCES;USES;PUBLIC;PRIVATE" ${ARGN})
  add_library(glossa_${name}_objects OBJECT ${L_SOURCES})
  set_target_properties(glossa_${name}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # the public headers are C++20: a consumer on an older standard is raised to it
  target_compile_features(glossa_${name}_objects PUBLIC cxx_std_20)
  target_include_directories(glossa_${name}_objects PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set(static_uses "")
  set(shared_uses "")
  foreach(u IN LISTS L_USES)
    list(APPEND static_uses glossa_${u})
    list(APPEND shared_uses glossa_${u}_shared)
  endforeach()
  target_link_libraries(glossa_${name}_objects PUBLIC ${static_uses} ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  add_library(glossa_${name} STATIC $<TARGET_OBJECTS:glossa_${name}_objects>)
  add_library(glossa_${name}_shared SHARED $<TARGET_OBJECTS:glossa_${name}_objects>)
  foreach(kind IN ITEMS static shared)
    set(t glossa_${name})
    set(uses ${static_uses})
    set(export ${name}_static)
    if(kind STREQUAL "shared")
      set(t glossa_${name}_shared)
      set(uses ${shared_uses})
      set(export ${name})
    endif()
    target_include_directories(${t} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${t} PUBLIC ${uses} ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    target_compile_features(${t} PUBLIC cxx_std_20)
    set_target_properties(${t} PROPERTIES OUTPUT_NAME glossa_${name} EXPORT_NAME ${export})
  endforeach()
  # each installed library finds the others beside it
  set_target_properties(glossa_${name}_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${GLOSSA_SOVERSION} INSTALL_RPATH "$ORIGIN")
  set_property(GLOBAL APPEND PROPERTY GLOSSA_LIBRARIES glossa_${name} glossa_${name}_shared)
endfunction()
