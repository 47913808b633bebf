# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: one per reader (or per small family of readers, picked by the first byte).
#
# With GLOSSA_FUZZ=ON (clang; make fuzz) each target is a libFuzzer binary, built with ASan and
# UBSan. In every other build the targets with inputs in regressions/<target>/ become
# <target>_replay programs that ctest runs over those inputs, so a fixed finding stays fixed.
# targets.txt lists them; <format>_track targets share track_fuzz.cc.
file(STRINGS targets.txt GLOSSA_FUZZ_TARGETS)

add_library(glossa_fuzz_input STATIC fuzz_input.cc)
target_link_libraries(glossa_fuzz_input PUBLIC glossa_util)

function(glossa_fuzz_target name source)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(GLOSSA_FUZZ)
    add_executable(${name}_fuzz ${source})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set(exe ${name}_fuzz)
  elseif(IS_DIRECTORY ${dir})
    add_executable(${name}_replay ${source} replay_main.cc)
    set(exe ${name}_replay)
    add_test(NAME fuzz_regressions.${name} COMMAND ${name}_replay ${dir})
  else()
    return()
  endif()
  target_link_libraries(${exe} PRIVATE glossa_fuzz_input glossa_feat glossa_gen glossa_mesh_cgal_static glossa_audio glossa_synth)
  target_compile_definitions(${exe} PRIVATE ${ARGN})
endfunction()

foreach(t IN LISTS GLOSSA_FUZZ_TARGETS)
  if(t MATCHES "^(.*)_track$")
    glossa_fuzz_target(${t} track_fuzz.cc GLOSSA_FUZZ_TRACK="${CMAKE_MATCH_1}")
  else()
    glossa_fuzz_target(${t} ${t}_fuzz.cc)
  endif()
endforeach()
