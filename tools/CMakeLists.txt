# SPDX-License-Identifier: GPL-3.0-or-later
# The programs: one .cc each, thin over the libraries.
# glossa_programs(LIBRARY prog...): each program links LIBRARY and the programs' plumbing.
function(glossa_programs library)
  foreach(prog IN LISTS ARGN)
    add_executable(${prog} ${prog}.cc)
    target_link_libraries(${prog} PRIVATE ${library} glossa_cli)
    # all programs at the build tree's top, where the tests and the recipes look for them
    set_target_properties(${prog} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    install(TARGETS ${prog} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    set_property(GLOBAL APPEND PROPERTY GLOSSA_INSTALLED_TARGETS ${prog})
  endforeach()
endfunction()

glossa_programs(glossa_feat ema2feat lab2htk)
glossa_programs(glossa_gen hmminit hmmrest hhed-cluster mono2tri mlpg hmmalign hmmdur hmmjoint htsvoice hmmscore lab2bigram bigram2net gram2net hmmdecode)
glossa_programs(glossa_audio wav2feat)
if(GLOSSA_WITH_MESH)
  glossa_programs(glossa_mesh_cgal_static mrcontour2mesh mesh2contours tdeform)
endif()
if(GLOSSA_WITH_SPEAKER)
  glossa_programs(glossa_synth pinyin2wav emasynth)
endif()
