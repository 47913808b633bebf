# SPDX-License-Identifier: GPL-3.0-or-later
# A program that uses glossa as an installed package, as any other project would
# (tests/package.bats builds it against a make install into a temporary prefix).
cmake_minimum_required(VERSION 3.25)
project(glossa_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(glossa 0.1 REQUIRED COMPONENTS io hmm gen mesh)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE glossa::gen glossa::mesh)
