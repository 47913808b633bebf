# SPDX-License-Identifier: GPL-3.0-or-later
# A consumer on C++17 that names no component: the targets raise its standard to glossa's, and
# glossa::glossa links every library (tests/package.bats).
cmake_minimum_required(VERSION 3.25)
project(glossa_cxx17 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(glossa 0.1 REQUIRED)
foreach(c IN ITEMS util io feat hmm tree gen audio mesh synth)
  if(NOT glossa_${c}_FOUND)
    message(FATAL_ERROR "glossa_${c}_FOUND is not set")
  endif()
endforeach()
add_executable(cxx17 main.cc)
target_link_libraries(cxx17 PRIVATE glossa::glossa)
