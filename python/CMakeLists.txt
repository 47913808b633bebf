# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module: glossa/ (the package) with _glossa (pybind11) over the static libraries,
# into the build tree's python/ (where the tests import it) or, under scikit-build-core
# (pip install .), into the wheel.
set(sources src/module.cc src/io_bindings.cc src/feat_bindings.cc src/hmm_bindings.cc src/gen_bindings.cc src/audio_bindings.cc)
set(libraries glossa_feat glossa_gen glossa_audio)
if(GLOSSA_WITH_MESH)
  list(APPEND sources src/mesh_bindings.cc)
  list(APPEND libraries glossa_mesh_cgal_static)
endif()
# NO_EXTRAS: no link-time optimisation (the libraries have none either) and no stripping.
pybind11_add_module(_glossa NO_EXTRAS ${sources})
target_link_libraries(_glossa PRIVATE ${libraries})
if(GLOSSA_WITH_MESH)
  target_compile_definitions(_glossa PRIVATE GLOSSA_PYTHON_MESH)
endif()
# pybind11's headers are not written for this project's warning flags.
target_compile_options(_glossa PRIVATE -Wno-shadow -Wno-conversion)
# The default tongue and its mouth as package data (glossa.default_tongue()): made by the
# library call mrcontour2mesh makes, so a build without the programs has it too.
if(GLOSSA_WITH_MESH)
  set(data_dir ${PROJECT_BINARY_DIR}/python/glossa/data)
  add_executable(default_tongue_files tools/default_tongue.cc)
  target_link_libraries(default_tongue_files PRIVATE glossa_mesh_cgal_static)
  set(tongue ${PROJECT_SOURCE_DIR}/data/tongue)
  add_custom_command(
    OUTPUT ${data_dir}/tongue.off ${data_dir}/tongue.keys ${data_dir}/palate.obj ${data_dir}/jaw.obj
    COMMAND ${CMAKE_COMMAND} -E make_directory ${data_dir}
    COMMAND default_tongue_files ${tongue}/badin_tongue.contours ${data_dir}/tongue.off ${data_dir}/tongue.keys
    COMMAND ${CMAKE_COMMAND} -E copy ${tongue}/palate.obj ${tongue}/jaw.obj ${tongue}/SOURCES.md ${tongue}/ARTISYNTH_MODELS_LICENSE ${data_dir}
    DEPENDS default_tongue_files ${tongue}/badin_tongue.contours ${tongue}/palate.obj ${tongue}/jaw.obj
    COMMENT "The Python package's default tongue")
  add_custom_target(python_tongue_data DEPENDS ${data_dir}/tongue.off)
  add_dependencies(_glossa python_tongue_data)
  if(SKBUILD)
    install(FILES ${data_dir}/tongue.off ${data_dir}/tongue.keys ${data_dir}/palate.obj ${data_dir}/jaw.obj ${tongue}/SOURCES.md
                  ${tongue}/ARTISYNTH_MODELS_LICENSE DESTINATION glossa/data COMPONENT python)
  endif()
endif()
set(GLOSSA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set_target_properties(_glossa PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/glossa)
foreach(f IN ITEMS __init__.py _signatures.py py.typed)
  configure_file(glossa/${f} ${PROJECT_BINARY_DIR}/python/glossa/${f} COPYONLY)
endforeach()
# The stub type checkers read (glossa/_glossa.pyi), from the signatures of the module just built
# (a sanitized module is imported with the ASan runtime loaded first, as its tests are).
set(stub_env "")
if(GLOSSA_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(stub_env ${CMAKE_COMMAND} -E env "LD_PRELOAD=${libasan} ${libstdcxx}" ASAN_OPTIONS=detect_leaks=0)
endif()
add_custom_command(TARGET _glossa POST_BUILD
  COMMAND ${stub_env} ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${PROJECT_BINARY_DIR}/python
  COMMENT "The Python module's stub" VERBATIM)
if(SKBUILD)
  install(TARGETS _glossa LIBRARY DESTINATION glossa COMPONENT python)
  install(FILES glossa/__init__.py glossa/_signatures.py glossa/py.typed DESTINATION glossa COMPONENT python)
  install(FILES ${PROJECT_BINARY_DIR}/python/glossa/_glossa.pyi DESTINATION glossa COMPONENT python)
endif()
