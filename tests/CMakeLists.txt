# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror include/glossa/: tests/<domain>/<header>_test.cc
file(GLOB_RECURSE GLOSSA_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cc)
add_executable(glossa_unit_tests ${GLOSSA_UNIT_TESTS})
target_link_libraries(glossa_unit_tests PRIVATE glossa_feat glossa_gen glossa_mesh_cgal_static Eigen3::Eigen glossa_audio GTest::gtest_main)
# the unit tests of private parts (the factor's sweep, the volume sums) include them from src/
target_include_directories(glossa_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(glossa_unit_tests PRIVATE
  GLOSSA_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  GLOSSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(glossa_unit_tests DISCOVERY_TIMEOUT 60)

# Test-only helpers (not installed): numeric comparison of float streams.
add_executable(aeq support/aeq.cc)
target_link_libraries(aeq PRIVATE glossa_util glossa_cli)
foreach(helper meshcmp meshseq meshseqcmp deformpaths)
  add_executable(${helper} support/${helper}.cc)
  target_link_libraries(${helper} PRIVATE glossa_mesh_cgal_static glossa_io glossa_cli)
endforeach()
add_executable(trackstats support/trackstats.cc)
target_link_libraries(trackstats PRIVATE glossa_util glossa_cli PkgConfig::FFTW3)
foreach(helper hmmsample mmfcmp)
  add_executable(${helper} support/${helper}.cc)
  target_link_libraries(${helper} PRIVATE glossa_hmm glossa_cli)
endforeach()
# hts_engine_generate: Debian's hts_engine API run on an exported voice (htsvoice.bats); its
# absence fails that test, it does not skip it.
find_path(HTS_ENGINE_INCLUDE HTS_engine.h)
find_library(HTS_ENGINE_LIBRARY HTSEngine)
if(HTS_ENGINE_INCLUDE AND HTS_ENGINE_LIBRARY)
  add_executable(hts_engine_generate support/hts_engine_generate.c)
  target_include_directories(hts_engine_generate PRIVATE ${HTS_ENGINE_INCLUDE})
  target_link_libraries(hts_engine_generate PRIVATE ${HTS_ENGINE_LIBRARY} m)
else()
  message(WARNING "hts_engine API not found (libhtsengine-dev): tests/htsvoice.bats will fail")
endif()

# An LD_PRELOAD shim that slows chosen writes, so interruption.bats can kill a program mid-write;
# never sanitized (it is preloaded into sanitized programs too).
add_library(slow_writes SHARED support/slow_writes.c)
target_compile_options(slow_writes PRIVATE -fno-sanitize=all)
target_link_options(slow_writes PRIVATE -fno-sanitize=all)
target_link_libraries(slow_writes PRIVATE ${CMAKE_DL_LIBS})

# Program tests: one bats file per program, run with the freshly built programs on PATH.
find_program(BATS bats REQUIRED)
file(GLOB GLOSSA_BATS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bats)
foreach(b IN LISTS GLOSSA_BATS)
  get_filename_component(name ${b} NAME_WE)
  add_test(NAME bats.${name} COMMAND ${BATS} ${b})
  set_tests_properties(bats.${name} PROPERTIES
    ENVIRONMENT "PATH=${CMAKE_BINARY_DIR}:${CMAKE_BINARY_DIR}/tests:/usr/libexec/sptk/bin:$ENV{PATH};GLOSSA_SOURCE=${CMAKE_SOURCE_DIR};GLOSSA_BUILD=${CMAKE_BINARY_DIR};GLOSSA_TONGUE=${CMAKE_BINARY_DIR}/share/glossa")
endforeach()
# The tests whose subject is glossa's place in the system, not its programs' memory: the build
# and the installed package, the job schedulers, the browser, the VocalTractLab venv (make asan
# leaves them out).
foreach(name components package slurm sge viewer vtl_speaker)
  set_tests_properties(bats.${name} PROPERTIES LABELS system)
endforeach()
# Software WebGL in the viewer's browser test keeps time only when nothing else runs beside it.
set_tests_properties(bats.viewer PROPERTIES RUN_SERIAL TRUE)

# The Python module's tests (pytest), against the module this build made and the programs
# beside it.
if(GLOSSA_WITH_PYTHON)
  add_test(NAME pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
  set(pytest_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PATH=${CMAKE_BINARY_DIR}:${CMAKE_BINARY_DIR}/tests:/usr/libexec/sptk/bin:$ENV{PATH};GLOSSA_SOURCE=${CMAKE_SOURCE_DIR};GLOSSA_BUILD=${CMAKE_BINARY_DIR}")
  if(GLOSSA_SANITIZE)
    # A sanitized module in an unsanitized python: the ASan runtime must be loaded first, with
    # libstdc++ beside it (else ASan finds no __cxa_throw to intercept, and the module's first
    # exception aborts); the interpreter's own allocations at exit are not the module's leaks.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND pytest_env "LD_PRELOAD=${libasan} ${libstdcxx}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  set_tests_properties(pytest PROPERTIES ENVIRONMENT "${pytest_env}")
endif()
