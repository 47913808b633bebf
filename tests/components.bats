#!/usr/bin/env bats
# The HMM side alone: with the mesh, speaker, viewer and Python components off, glossa builds,
# includes no header of CGAL, Eigen, OpenMesh, espeak-ng or pybind11 (ninja's record of every
# header each object read), runs no npm, links none of their libraries, and installs a package
# that says which components it lacks.

load test_helper

setup_file() {
  export B="$BATS_FILE_TMPDIR/hmm-side"
  # -O0: this build is about what is used, not how fast it runs
  cmake -S "$GLOSSA_SOURCE" -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O0 -DGLOSSA_TESTS=OFF \
    -DGLOSSA_MESH=OFF -DGLOSSA_SPEAKER=OFF -DGLOSSA_VIEWER=OFF -DGLOSSA_PYTHON=OFF > "$BATS_FILE_TMPDIR/configure.log" 2>&1
  cmake --build "$B" -j "$(nproc)" > "$BATS_FILE_TMPDIR/build.log" 2>&1
}

@test "configure says what is off and why" {
  run cat "$BATS_FILE_TMPDIR/configure.log"
  assert_output --partial "HMM side (io feat hmm tree gen audio) and its programs: on"
  assert_output --partial "): off (GLOSSA_MESH=OFF)"
  assert_output --partial "): off (GLOSSA_SPEAKER=OFF)"
  assert_output --partial "): off (GLOSSA_VIEWER=OFF)"
  assert_output --partial "): off (GLOSSA_PYTHON=OFF)"
  # a component asked for whose dependency is missing is an error that names it
  # (a machine without OpenMesh, as CMake's CMAKE_DISABLE_FIND_PACKAGE makes it)
  run cmake -S "$GLOSSA_SOURCE" -B "$T/b" -DGLOSSA_TESTS=OFF -DGLOSSA_SPEAKER=OFF -DGLOSSA_PYTHON=OFF -DGLOSSA_VIEWER=OFF -DGLOSSA_MESH=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenMesh=TRUE
  assert_failure
  assert_output --partial "GLOSSA_MESH=ON, but not found: OpenMesh (libopenmesh-dev)"
  # and AUTO turns it off, saying why
  run cmake -S "$GLOSSA_SOURCE" -B "$T/b2" -DGLOSSA_TESTS=OFF -DGLOSSA_SPEAKER=OFF -DGLOSSA_PYTHON=OFF -DGLOSSA_VIEWER=OFF \
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenMesh=TRUE
  assert_success
  assert_output --partial "): off (not found: OpenMesh (libopenmesh-dev))"
}

@test "libraries the HMM side needs that are missing are named, one line each with its Debian package" {
  mkdir -p "$T/no-pc"
  PKG_CONFIG_LIBDIR="$T/no-pc" PKG_CONFIG_PATH="" run cmake -S "$GLOSSA_SOURCE" -B "$T/b3" -DGLOSSA_TESTS=OFF -DGLOSSA_MESH=OFF \
    -DGLOSSA_SPEAKER=OFF -DGLOSSA_PYTHON=OFF -DGLOSSA_VIEWER=OFF -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=TRUE
  assert_failure
  for m in "samplerate (Debian: libsamplerate0-dev)" "matio (Debian: libmatio-dev)" "sndfile (Debian: libsndfile1-dev)" \
           "fftw3 (Debian: libfftw3-dev)" "CLI11 (Debian: libcli11-dev)"; do
    assert_line "glossa: missing $m"
  done
  refute_output --partial "Call Stack"
}

@test "the HMM side's programs are built and run; nothing of the mesh side is" {
  for p in ema2feat lab2htk hmminit hmmrest hhed-cluster mono2tri mlpg hmmalign hmmdur wav2feat; do
    [ -x "$B/$p" ] || fail "no $p"
    "$B/$p" --version > /dev/null
  done
  for p in tdeform mrcontour2mesh mesh2contours pinyin2wav emasynth; do
    [ ! -e "$B/$p" ] || fail "$p was built"
  done
  [ ! -e "$B/share/glossa/tongue.off" ]
  [ ! -d "$B/share/glossa/viewer" ]
  # the same numbers as the full build's programs
  perl -e 'srand(2); print pack("f*", map { ($_ % 6 < 3) ? sin($_ / 7) : 0.1 + rand() } 0 .. 599)' > "$T/pdfs"
  "$B/mlpg" -l 1 -d -0.5 0 0.5 -d 1 -2 1 "$T/pdfs" > "$T/hmm-side.f32"
  mlpg -l 1 -d -0.5 0 0.5 -d 1 -2 1 "$T/pdfs" > "$T/full.f32"
  [ -s "$T/full.f32" ]
  cmp "$T/hmm-side.f32" "$T/full.f32"
}

@test "no header of CGAL, Eigen, OpenMesh, espeak-ng or pybind11 was read; no npm ran; none of their libraries is linked" {
  ninja -C "$B" -t deps > "$T/deps"
  [ "$(grep -c '\.o: #deps' "$T/deps")" -gt 50 ] || fail "ninja recorded no dependencies"
  run grep -E '/(CGAL|eigen3|OpenMesh|espeak-ng|pybind11)/' "$T/deps"
  assert_failure
  run grep -c 'npm' "$B/build.ninja"
  assert_output 0
  run grep -E '^(CGAL_DIR|OpenMesh_DIR|Eigen3_DIR|pybind11_DIR|ESPEAK_FOUND|NPM):' "$B/CMakeCache.txt"
  assert_failure
  # (the libraries each links itself: libsndfile's own dependencies are not glossa's)
  for p in "$B"/mlpg "$B"/hmmrest "$B"/wav2feat "$B"/src/libglossa_*.so; do
    ! objdump -p "$p" | awk '$1 == "NEEDED"' | grep -E 'gmp|mpfr|OpenMesh|espeak|python' || fail "$p links a library of the parts turned off"
  done
}

@test "its package has the HMM side and says the mesh component is missing" {
  cmake --install "$B" --prefix "$T/p" > /dev/null
  [ -f "$T/p/lib/libglossa_gen.so" ]
  [ ! -e "$T/p/lib/libglossa_mesh.so" ]
  [ ! -d "$T/p/include/glossa/mesh" ]
  [ ! -e "$T/p/lib/pkgconfig/glossa-mesh.pc" ]
  mkdir -p "$T/d"
  printf 'cmake_minimum_required(VERSION 3.25)\nproject(d LANGUAGES CXX)\nfind_package(glossa 0.1 REQUIRED COMPONENTS gen mesh)\n' > "$T/d/CMakeLists.txt"
  run cmake -S "$T/d" -B "$T/d/b" -DCMAKE_PREFIX_PATH="$T/p"
  assert_failure
  # (CMake wraps the message)
  [[ "$(tr -s ' \n' '  ' <<< "$output")" == *"glossa was built without the component mesh (it has: util;io;feat;hmm;tree;gen;audio)"* ]] ||
    fail "$output"
  c++ -std=c++20 -O0 "$GLOSSA_SOURCE/tests/downstream/hmm_side.cc" $(PKG_CONFIG_PATH="$T/p/lib/pkgconfig" pkg-config --cflags --libs glossa) \
    -Wl,-rpath,"$T/p/lib" -o "$T/hmm_side"
  hmmsample --truth 3 --dim 4 --states 3 --seed 1 -M "$T/m" 2>/dev/null
  run "$T/hmm_side" "$T/m/truth.mmf"
  assert_output "3 models, 9 states, 4 dimensions"
}
# SPDX-License-Identifier: GPL-3.0-or-later
