#!/usr/bin/env bats
# glossa as an installed C++ package: make install into a temporary prefix, then a project of
# its own (tests/downstream) finds it with find_package(glossa ... COMPONENTS ...), links
# glossa::gen and glossa::mesh and runs MLPG and the deformable tongue; the HMM side also
# builds through pkg-config; the shared libraries carry their version in the soname.

load test_helper

setup_file() {
  export P="$BATS_FILE_TMPDIR/prefix"
  cmake --install "$GLOSSA_BUILD" --prefix "$P" > /dev/null
  # A sanitized build's libraries need their runtime in the program that loads them.
  export SAN_FLAGS=""
  if grep -q '^GLOSSA_SANITIZE:BOOL=ON' "$GLOSSA_BUILD/CMakeCache.txt"; then SAN_FLAGS="-fsanitize=address,undefined"; fi
}

@test "the install: static and shared libraries with a versioned soname, headers, CMake and pkg-config files" {
  want=$(sed -n 's/^project(glossa VERSION \([0-9]*\)\.\([0-9]*\)\..*/\1.\2/p' "$GLOSSA_SOURCE/CMakeLists.txt")
  for l in util io feat hmm tree gen audio synth mesh; do
    [ -f "$P/lib/libglossa_$l.a" ] || fail "no libglossa_$l.a"
    soname=$(objdump -p "$P/lib/libglossa_$l.so" | awk '$1 == "SONAME" { print $2 }')
    [ "$soname" = "libglossa_$l.so.$want" ] || fail "libglossa_$l.so: soname '$soname'"
    [ -e "$P/lib/$soname" ]
  done
  [ -f "$P/include/glossa/gen/mlpg.h" ]
  [ -f "$P/lib/cmake/glossa/glossaConfig.cmake" ]
  [ -f "$P/lib/pkgconfig/glossa.pc" ]
  # the programs' plumbing and the mesh's internals stay private
  [ ! -e "$P/include/glossa/util/cli.h" ]
  [ ! -e "$P/include/glossa/mesh/ldlt_sweep.h" ]
  ! grep -rq "CLI/CLI.hpp" "$P/include/glossa"
}

@test "a CMake project: find_package(glossa COMPONENTS io hmm gen mesh), MLPG then the tongue" {
  cmake -S "$GLOSSA_SOURCE/tests/downstream" -B "$T/b" -G Ninja -DCMAKE_PREFIX_PATH="$P" -DCMAKE_CXX_FLAGS="$SAN_FLAGS" \
    -DCMAKE_EXE_LINKER_FLAGS="$SAN_FLAGS" > "$T/configure.log" 2>&1 ||
    fail "configure: $(tail -20 "$T/configure.log")"
  cmake --build "$T/b" > "$T/build.log" 2>&1 || fail "build: $(tail -20 "$T/build.log")"
  run "$T/b/downstream" "$GLOSSA_TONGUE/tongue.off" "$GLOSSA_TONGUE/tongue.keys"
  echo "$output" >&3
  assert_success
  [[ "$output" =~ "50 frames, largest key miss "[0-9.]+e-(0[6-9]|1[0-9])" mm, volume error "[0-9.]+e-(09|1[0-9]) ]] || [[ "$output" == *"key miss 0.00e+00"* ]]
  # linked to the shared libraries of the prefix
  ldd "$T/b/downstream" | grep -q "$P/lib/libglossa_mesh.so"
}

@test "a C++17 project naming no component: raised to C++20, every glossa_<c>_FOUND, glossa::glossa, no CGAL notice" {
  cmake -S "$GLOSSA_SOURCE/tests/downstream/cxx17" -B "$T/b17" -G Ninja -DCMAKE_PREFIX_PATH="$P" -DCMAKE_CXX_FLAGS="$SAN_FLAGS" \
    -DCMAKE_EXE_LINKER_FLAGS="$SAN_FLAGS" > "$T/configure.log" 2>&1 ||
    fail "configure: $(tail -20 "$T/configure.log")"
  ! grep -qi "CGAL performance notice" "$T/configure.log" || fail "$(cat "$T/configure.log")"
  cmake --build "$T/b17" > "$T/build.log" 2>&1 || fail "build: $(tail -20 "$T/build.log")"
  grep -q -- '-std=c++20\|-std=gnu++20' "$T/b17/compile_commands.json" 2>/dev/null || grep -rq -- '-std=c++20\|-std=gnu++20' "$T/b17/build.ninja"
  make_wav "$T/s.wav"
  hmmsample --truth 2 --dim 3 --states 3 --seed 1 -M "$T/m" 2>/dev/null
  run "$T/b17/cxx17" "$T/s.wav" "$T/m/truth.mmf" "$GLOSSA_TONGUE/tongue.off" "$GLOSSA_TONGUE/tongue.keys"
  assert_success
  [[ "$output" =~ ^1600\ samples,\ 2\ models,\ 3\ windows,\ [0-9]+\ mm\^3$ ]] || fail "$output"
}

@test "the installed headers: only the documented ones show CGAL, and they come with glossa-mesh-cgal's flags" {
  # the headers that include CGAL's, as docs/api.md lists them
  cgal=$(sed -n 's/^<!-- cgal-headers: \(.*\) -->$/\1/p' "$GLOSSA_SOURCE/docs/api.md")
  [ -n "$cgal" ]
  cd "$P/include"
  for h in glossa/*/*.h; do
    deps=$(c++ -std=c++20 -I. -M "$h")
    if [[ " $cgal " == *" ${h#glossa/} "* ]]; then
      [[ "$deps" == *CGAL/* ]] || fail "$h is listed as needing CGAL but does not include it"
    else
      [[ "$deps" != *CGAL/* && "$deps" != *Eigen/* && "$deps" != *OpenMesh/* ]] || fail "$h includes CGAL, Eigen or OpenMesh"
    fi
  done
  # a CGAL header alone, with the flags the package gives it
  printf '#include "glossa/mesh/surface_mesh.h"\nint main() { glossa::mesh::Mesh m; return static_cast<int>(m.number_of_vertices()); }\n' > "$T/c.cc"
  c++ -std=c++20 $SAN_FLAGS "$T/c.cc" $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs glossa-mesh-cgal) -o "$T/c"
  PKG_CONFIG_PATH="$P/lib/pkgconfig" run pkg-config --cflags glossa-mesh-cgal
  [[ "$output" == *-frounding-math* ]]
}

@test "pkg-config: one file per component, as the CMake components; glossa has them all" {
  for c in util io feat hmm tree gen audio mesh synth; do
    PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --exists "glossa-$c" || fail "no glossa-$c.pc"
  done
  PKG_CONFIG_PATH="$P/lib/pkgconfig" run pkg-config --libs glossa-gen
  [[ "$output" == *-lglossa_gen* && "$output" == *-lglossa_io* && "$output" != *-lglossa_mesh* ]] || fail "$output"
  # no requirement on a package no installed header needs
  PKG_CONFIG_PATH="$P/lib/pkgconfig" run pkg-config --print-requires glossa-mesh
  [[ "$output" != *eigen3* ]] || fail "$output"
  # the audio side links through the umbrella
  printf '#include "glossa/audio/sound_file.h"\nint main(int, char** v) { return glossa::audio::read_sound(v[1]).rate == 16000 ? 0 : 1; }\n' > "$T/a.cc"
  c++ -std=c++20 $SAN_FLAGS "$T/a.cc" $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs glossa) -Wl,-rpath,"$P/lib" -o "$T/a"
  make_wav "$T/s.wav"
  "$T/a" "$T/s.wav"
}

@test "pkg-config: the HMM side builds and reads an MMF" {
  PKG_CONFIG_PATH="$P/lib/pkgconfig" run pkg-config --modversion glossa
  assert_success
  c++ -std=c++20 $SAN_FLAGS "$GLOSSA_SOURCE/tests/downstream/hmm_side.cc" $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs glossa-hmm) \
    -Wl,-rpath,"$P/lib" -o "$T/hmm_side"
  hmmsample --truth 3 --dim 4 --states 3 --seed 1 -M "$T/m" 2>/dev/null
  run "$T/hmm_side" "$T/m/truth.mmf"
  assert_success
  assert_output "3 models, 9 states, 4 dimensions"
  PKG_CONFIG_PATH="$P/lib/pkgconfig" run pkg-config --exists glossa-mesh
  assert_success
}
# make_wav FILE: 1,600 samples of silence, 16 kHz, 16-bit mono
make_wav() {
  /usr/bin/python3 -c 'import sys, wave
w = wave.open(sys.argv[1], "wb"); w.setnchannels(1); w.setsampwidth(2); w.setframerate(16000); w.writeframes(bytes(3200)); w.close()' "$1"
}

# doc_block FILE MARKER LANG: the fenced LANG block that follows <!-- MARKER --> in FILE
doc_block() {
  awk -v m="<!-- $2 -->" -v l='```'"$3" '$0 == m { want = 1; next } want && $0 == l { inside = 1; next }
       inside && $0 == "```" { exit } inside { print }' "$1"
}

@test "docs/api.md's C++ example builds against the install and animates what mlpg | tdeform animates" {
  mkdir -p "$T/ex"
  doc_block "$GLOSSA_SOURCE/docs/api.md" api-example-cpp cpp > "$T/ex/animate.cc"
  [ -s "$T/ex/animate.cc" ]
  { printf 'cmake_minimum_required(VERSION 3.25)\nproject(example LANGUAGES CXX)\nset(CMAKE_CXX_STANDARD 20)\n'
    awk '/^```cmake$/ { inside = 1; next } inside && /^```$/ { exit } inside' "$GLOSSA_SOURCE/docs/api.md"; } > "$T/ex/CMakeLists.txt"
  grep -q 'find_package(glossa' "$T/ex/CMakeLists.txt"
  cmake -S "$T/ex" -B "$T/ex/b" -G Ninja -DCMAKE_PREFIX_PATH="$P" -DCMAKE_CXX_FLAGS="$SAN_FLAGS" -DCMAKE_EXE_LINKER_FLAGS="$SAN_FLAGS" \
    > "$T/configure.log" 2>&1 || fail "configure: $(tail -20 "$T/configure.log")"
  cmake --build "$T/ex/b" > "$T/build.log" 2>&1 || fail "build: $(tail -20 "$T/build.log")"
  # a trained model of six statics (and their dynamics) and a timed label
  hmmsample --truth 4 --dim 18 --states 5 --seed 7 -M "$T/m" 2>/dev/null
  printf '0 1500000 sil\n1500000 3000000 p2\n3000000 4000000 p3\n4000000 5500000 sil\n' > "$T/u.lab"
  run "$T/ex/b/animate" "$T/m/truth.mmf" "$T/u.lab" "$GLOSSA_TONGUE/tongue.off" "$GLOSSA_TONGUE/tongue.keys" "$T/frames"
  assert_success
  [[ "$output" =~ ^110\ frames,\ volume\ within\ [0-9.]+e-(09|1[0-9])\ of ]] || fail "$output"
  # the programs' pipeline on the same input: the same frames (to float32's rounding of the trajectory)
  mlpg -H "$T/m/truth.mmf" "$T/u.lab" | tdeform -m "$GLOSSA_TONGUE/tongue.off" -k "$GLOSSA_TONGUE/tongue.keys" --subdivide 1 -o "$T/prog" 2>/dev/null
  [ "$(ls "$T/prog" | wc -l)" -eq 110 ]
  worst=$(for f in frame_00000.obj frame_00055.obj frame_00109.obj; do
    paste -d' ' <(grep '^v ' "$T/frames/$f") <(grep '^v ' "$T/prog/$f") | awk '{ for (i = 2; i <= 4; i++) { d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d } } END { print m + 0 }'
  done | sort -g | tail -1)
  echo "largest difference from mlpg | tdeform: $worst mm" >&3
  awk -v w="$worst" 'BEGIN { exit !(w <= 0.001) }'
}
# SPDX-License-Identifier: GPL-3.0-or-later

@test "outside a git checkout (an sdist) the revision is the REVISION file make sdist writes, else unknown" {
  mkdir -p "$T/src"
  cmake -DSOURCE_DIR="$T/src" -DOUT="$T/r.cc" -P "$GLOSSA_SOURCE/cmake/revision.cmake"
  grep -q 'return "unknown";' "$T/r.cc"
  echo 0123456789ab > "$T/src/REVISION"
  cmake -DSOURCE_DIR="$T/src" -DOUT="$T/r.cc" -P "$GLOSSA_SOURCE/cmake/revision.cmake"
  grep -q 'return "0123456789ab";' "$T/r.cc"
  # the sdist carries that file
  grep -q '"REVISION"' "$GLOSSA_SOURCE/pyproject.toml"
}
