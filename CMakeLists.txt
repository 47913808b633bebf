# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(glossa VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "HTS/HTK-compatible toolchain for speech-driven 3D tongue animation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLOSSA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLOSSA_TESTS "Build the unit tests" ON)
option(GLOSSA_FUZZ "Build the libFuzzer targets only (clang; ASan + UBSan)" OFF)

# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(GLOSSA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLOSSA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLOSSA_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)

# --- libraries, split by dependency -------------------------------------------------------
# Each library is built once, position-independent, and linked both ways: glossa_NAME (static,
# what the programs link) and glossa_NAME_shared (libglossa_NAME.so.MAJOR.MINOR). Both are
# installed and exported as glossa::NAME (shared) and glossa::NAME_static (cmake/glossaConfig.cmake.in).
set(GLOSSA_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(GLOSSA_LIBRARIES "")
# glossa_library(NAME SOURCES ... [USES glossa libraries] [PUBLIC targets] [PRIVATE targets])
function(glossa_library name)
  cmake_parse_arguments(L "" "" "SOURCES;USES;PUBLIC;PRIVATE" ${ARGN})
  add_library(glossa_${name}_objects OBJECT ${L_SOURCES})
  set_target_properties(glossa_${name}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(glossa_${name}_objects PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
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
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${t} PUBLIC ${uses} ${L_PUBLIC} PRIVATE ${L_PRIVATE})
    set_target_properties(${t} PROPERTIES OUTPUT_NAME glossa_${name} EXPORT_NAME ${export})
  endforeach()
  # each installed library finds the others beside it
  set_target_properties(glossa_${name}_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${GLOSSA_SOVERSION} INSTALL_RPATH "$ORIGIN")
  set(GLOSSA_LIBRARIES ${GLOSSA_LIBRARIES} glossa_${name} glossa_${name}_shared PARENT_SCOPE)
endfunction()

# util: errors, atomic output files, text parsing, the version (no dependencies)
# The git revision the programs were built from, rewritten at every build when it changes.
set(GLOSSA_REVISION_CC ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cc)
add_custom_target(glossa_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${GLOSSA_REVISION_CC} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${GLOSSA_REVISION_CC}
  COMMENT "" VERBATIM)
glossa_library(util SOURCES
  src/util/error.cc
  src/util/atomic_file.cc
  src/util/text.cc
  src/util/glob.cc
  src/util/version.cc
  ${GLOSSA_REVISION_CC})
add_dependencies(glossa_util_objects glossa_revision)
set_source_files_properties(src/util/version.cc PROPERTIES COMPILE_DEFINITIONS GLOSSA_VERSION="${PROJECT_VERSION}")

# io: HTK/HTS file formats and the EMA track readers (matio for MVIEW .mat files; zlib to
# look at their sizes before matio does)
glossa_library(io SOURCES
  src/io/param_kind.cc
  src/io/htk_param.cc
  src/io/raw_float.cc
  src/io/label.cc
  src/io/mlf.cc
  src/io/script.cc
  src/io/text_lines.cc
  src/io/prompts.cc
  src/io/window.cc
  src/io/textgrid.cc
  src/io/seconds_labels.cc
  src/io/phone_map.cc
  src/io/label_bounds.cc
  src/io/track.cc
  src/io/est_track.cc
  src/io/txy_track.cc
  src/io/table_track.cc
  src/io/mview_track.cc
  src/io/track_format.cc
  src/io/htk_config.cc
  src/io/lexicon.cc USES util PRIVATE PkgConfig::MATIO PkgConfig::ZLIB)

# feat: feature processing (libsamplerate for the anti-aliased resampler)
glossa_library(feat SOURCES
  src/feat/delta.cc
  src/feat/gap_fill.cc
  src/feat/resample.cc
  src/feat/lowpass.cc
  src/feat/normalise.cc
  src/feat/channel_map.cc
  src/feat/ema_features.cc USES io PRIVATE PkgConfig::SAMPLERATE)

find_package(Threads REQUIRED)
# hmm: model sets, MMFs, Baum-Welch training (no Eigen, CGAL or audio libraries)
glossa_library(hmm SOURCES
  src/hmm/model_set.cc
  src/hmm/mmf.cc
  src/hmm/training_data.cc
  src/hmm/segments.cc
  src/hmm/accumulators.cc
  src/hmm/forward_backward.cc
  src/hmm/model_update.cc
  src/hmm/initialise.cc
  src/hmm/reestimate.cc
  src/hmm/stats_file.cc
  src/hmm/state_durations.cc
  src/hmm/viterbi_align.cc
  src/hmm/forced_alignment.cc USES io PUBLIC Threads::Threads)

# tree: decision trees, state clustering and the HHEd edit commands
glossa_library(tree SOURCES
  src/tree/decision_tree.cc
  src/tree/cluster.cc
  src/tree/hhed_script.cc
  src/tree/hhed_editor.cc
  src/tree/context.cc
  src/tree/htk_name_table.cc
  src/tree/hled_editor.cc USES hmm)

# gen: trajectory generation from models (MLPG, durations, global variance)
glossa_library(gen SOURCES
  src/gen/mlpg.cc
  src/gen/global_variance.cc
  src/gen/model_sequence.cc
  src/gen/model_system.cc USES tree)

# mesh: contours, meshes, key vertices (CGAL, which only this library and the mesh programs see)
find_package(CGAL CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
# OpenMesh: the subdivision and normals of the frames written (frame_mesh.h).
find_package(OpenMesh CONFIG REQUIRED)
glossa_library(mesh SOURCES
  src/mesh/contour_stack.cc
  src/mesh/surface_mesh.cc
  src/mesh/polygon_soup.cc
  src/mesh/loft.cc
  src/mesh/mesh_check.cc
  src/mesh/slicing.cc
  src/mesh/key_fitting.cc
  src/mesh/key_vertices.cc
  src/mesh/remesh.cc
  src/mesh/deformation.cc
  src/mesh/key_handles.cc
  src/mesh/linear_deformation.cc
  src/mesh/volume_newton.cc
  src/mesh/plain_deformation.cc
  src/mesh/volume_sums.cc
  src/mesh/ldlt_sweep.cc
  src/mesh/registration.cc
  src/mesh/frame_mesh.cc
  src/mesh/tongue_mesh.cc
  src/mesh/animation.cc USES io PUBLIC CGAL::CGAL Eigen3::Eigen PRIVATE OpenMeshCore OpenMeshTools)
# OpenMesh's headers are not written for this project's warning flags.
set_source_files_properties(src/mesh/frame_mesh.cc PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-pedantic")
# The volume sums and the factor's sweep give the same bits on every instruction set: no fused
# multiply-adds (GCC contracts them in C++ even under -std=c++20). See src/mesh/lanes.h.
set_source_files_properties(src/mesh/volume_sums.cc src/mesh/ldlt_sweep.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")

# audio: sound files (libsndfile) and audio-rate conversion (libsamplerate)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
glossa_library(audio SOURCES
  src/audio/sound_file.cc
  src/audio/mfcc.cc
  src/audio/speech_analysis.cc USES io PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE PkgConfig::FFTW3)

# synth: the virtual speaker — its articulation (emasynth) and its voice (libespeak-ng)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
glossa_library(synth SOURCES
  src/synth/random_stream.cc
  src/synth/articulation.cc
  src/synth/sensor_synthesis.cc
  src/synth/pinyin_speaker.cc USES io audio PRIVATE PkgConfig::ESPEAK)

# The fuzz build stops at the libraries: the targets are all it needs.
if(GLOSSA_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# --- programs: one .cc per program in tools/ ------------------------------------------------
# cli: what the programs share and nobody else needs (CLI11 runs, HTK batches, the training
# switches); not installed.
find_package(CLI11 CONFIG REQUIRED)
add_library(glossa_cli STATIC src/cli/cli.cc src/cli/file_batch.cc src/cli/train_options.cc)
target_include_directories(glossa_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(glossa_cli PUBLIC glossa_hmm CLI11::CLI11)
set(GLOSSA_FEAT_PROGRAMS ema2feat lab2htk)
set(GLOSSA_HMM_PROGRAMS hmminit hmmrest hhed-cluster mono2tri mlpg hmmalign hmmdur)
set(GLOSSA_MESH_PROGRAMS mrcontour2mesh mesh2contours tdeform)
set(GLOSSA_SYNTH_PROGRAMS pinyin2wav emasynth wav2feat)
set(GLOSSA_PROGRAMS ${GLOSSA_FEAT_PROGRAMS} ${GLOSSA_HMM_PROGRAMS} ${GLOSSA_MESH_PROGRAMS} ${GLOSSA_SYNTH_PROGRAMS})
foreach(prog IN LISTS GLOSSA_SYNTH_PROGRAMS)
  add_executable(${prog} tools/${prog}.cc)
  target_link_libraries(${prog} PRIVATE glossa_synth glossa_audio glossa_cli)
endforeach()
foreach(prog IN LISTS GLOSSA_FEAT_PROGRAMS)
  add_executable(${prog} tools/${prog}.cc)
  target_link_libraries(${prog} PRIVATE glossa_feat glossa_cli)
endforeach()
foreach(prog IN LISTS GLOSSA_MESH_PROGRAMS)
  add_executable(${prog} tools/${prog}.cc)
  target_link_libraries(${prog} PRIVATE glossa_mesh glossa_io glossa_cli)
endforeach()
foreach(prog IN LISTS GLOSSA_HMM_PROGRAMS)
  add_executable(${prog} tools/${prog}.cc)
  target_link_libraries(${prog} PRIVATE glossa_gen glossa_cli)
endforeach()
install(TARGETS ${GLOSSA_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Bench helpers, built by make bench only: the reference side where Debian ships no tool.
include(CGAL_Eigen3_support)
add_executable(arap_frames EXCLUDE_FROM_ALL bench/support/arap_frames.cc)
target_link_libraries(arap_frames PRIVATE glossa_mesh glossa_io glossa_cli CGAL::Eigen3_support)

# The default tongue: built from the committed contours (data/tongue/SOURCES.md).
set(GLOSSA_TONGUE_DIR ${CMAKE_BINARY_DIR}/share/glossa)
add_custom_command(
  OUTPUT ${GLOSSA_TONGUE_DIR}/tongue.off ${GLOSSA_TONGUE_DIR}/tongue.keys
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_TONGUE_DIR}
  COMMAND mrcontour2mesh ${CMAKE_SOURCE_DIR}/data/tongue/badin_tongue.contours
          ${GLOSSA_TONGUE_DIR}/tongue.off ${GLOSSA_TONGUE_DIR}/tongue.keys
  DEPENDS mrcontour2mesh ${CMAKE_SOURCE_DIR}/data/tongue/badin_tongue.contours
  COMMENT "Building the default tongue mesh")
add_custom_target(default_tongue ALL DEPENDS ${GLOSSA_TONGUE_DIR}/tongue.off)
install(FILES ${GLOSSA_TONGUE_DIR}/tongue.off ${GLOSSA_TONGUE_DIR}/tongue.keys
              data/tongue/badin_tongue.contours data/tongue/SOURCES.md data/tongue/ARTISYNTH_MODELS_LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/glossa)
# The browser viewer: its files and three.js (npm, pinned by viewer/package-lock.json), into
# share/glossa/viewer; playwright-core (for the tests) stays in the build tree.
find_program(NPM npm REQUIRED)
set(GLOSSA_VIEWER_DIR ${GLOSSA_TONGUE_DIR}/viewer)
set(GLOSSA_NPM_DIR ${CMAKE_BINARY_DIR}/viewer-npm)
add_custom_command(
  OUTPUT ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_NPM_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/viewer/package.json ${CMAKE_SOURCE_DIR}/viewer/package-lock.json ${GLOSSA_NPM_DIR}
  COMMAND ${NPM} ci --prefix ${GLOSSA_NPM_DIR} --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_SOURCE_DIR}/viewer/package.json ${CMAKE_SOURCE_DIR}/viewer/package-lock.json
  COMMENT "Installing three.js and playwright-core from npm")
set(GLOSSA_VIEWER_FILES index.html viewer.js style.css)
add_custom_command(
  OUTPUT ${GLOSSA_VIEWER_DIR}/index.html
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLOSSA_VIEWER_DIR}/lib/addons/controls
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/viewer/index.html ${CMAKE_SOURCE_DIR}/viewer/viewer.js
          ${CMAKE_SOURCE_DIR}/viewer/style.css ${GLOSSA_VIEWER_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js
          ${GLOSSA_NPM_DIR}/node_modules/three/build/three.core.js ${GLOSSA_NPM_DIR}/node_modules/three/LICENSE ${GLOSSA_VIEWER_DIR}/lib
  COMMAND ${CMAKE_COMMAND} -E copy ${GLOSSA_NPM_DIR}/node_modules/three/examples/jsm/controls/OrbitControls.js
          ${GLOSSA_VIEWER_DIR}/lib/addons/controls
  DEPENDS ${GLOSSA_NPM_DIR}/node_modules/three/build/three.module.js ${CMAKE_SOURCE_DIR}/viewer/index.html
          ${CMAKE_SOURCE_DIR}/viewer/viewer.js ${CMAKE_SOURCE_DIR}/viewer/style.css
  COMMENT "Building the viewer")
add_custom_target(viewer ALL DEPENDS ${GLOSSA_VIEWER_DIR}/index.html)
install(DIRECTORY ${GLOSSA_VIEWER_DIR} DESTINATION ${CMAKE_INSTALL_DATADIR}/glossa)
# The C++ package: libraries, headers, CMake config (find_package(glossa COMPONENTS ...)) and
# pkg-config files (glossa: the HMM side; glossa-mesh: the deformable tongue).
install(TARGETS ${GLOSSA_LIBRARIES} EXPORT glossaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/glossa DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(GLOSSA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/glossa)
install(EXPORT glossaTargets NAMESPACE glossa:: DESTINATION ${GLOSSA_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/glossaConfig.cmake.in ${CMAKE_BINARY_DIR}/glossaConfig.cmake INSTALL_DESTINATION ${GLOSSA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/glossaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/glossaConfig.cmake ${CMAKE_BINARY_DIR}/glossaConfigVersion.cmake DESTINATION ${GLOSSA_CMAKE_DIR})
# relocatable: the prefix is found from the .pc file's own place
file(RELATIVE_PATH GLOSSA_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" GLOSSA_PC_TO_PREFIX "${GLOSSA_PC_TO_PREFIX}")
foreach(pc glossa glossa-mesh)
  configure_file(cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- tests -----------------------------------------------------------------------------------
if(GLOSSA_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
