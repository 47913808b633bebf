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
set(GLOSSA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set_target_properties(_glossa PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/glossa)
configure_file(glossa/__init__.py ${PROJECT_BINARY_DIR}/python/glossa/__init__.py COPYONLY)
if(SKBUILD)
  install(TARGETS _glossa LIBRARY DESTINATION glossa COMPONENT python)
  install(FILES glossa/__init__.py DESTINATION glossa COMPONENT python)
endif()
