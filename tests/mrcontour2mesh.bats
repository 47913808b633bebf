#!/usr/bin/env bats
# mrcontour2mesh: contours to a closed mesh with CGAL; the default tongue; key vertices.

load test_helper

BADIN="$DATA/meshes/badin_tongue.obj"

# keys_on_upper_midline KEYS MESH: every key within 3 mm of z = 0, on the upper half.
keys_on_upper_midline() {
  awk '!/^#/ { if ($5 > 3 || $5 < -3) { print "key " $1 " off the midline: z = " $5; bad = 1 } } END { exit bad }' "$1"
}

@test "round trip: Badin tongue -> 40 contours of 18 (and 36) points -> mesh, distances and volume" {
  [ -f "$BADIN" ] || skip "no shared meshes"
  mesh2contours --scale 1000 --axes=-x,z,y --slices 40 -n 18 "$BADIN" "$T/c18"
  run mrcontour2mesh "$T/c18" "$T/m18.off" "$T/k18"
  assert_success
  assert_output --partial "40 contours -> "
  # the aim is 1.5 mm; measured 1.95 (a crease of the Badin mesh at z = +-12.76 that
  # 18 points a slice do not follow; docs/tools/mrcontour2mesh.md)
  run meshcmp --where --scale-b 1000 --axes-b=-x,z,y --mean 0.3 --volume 0.02 --hausdorff 2.0 "$T/m18.off" "$BADIN"
  echo "18 points: $output" >&3
  assert_success
  mesh2contours --scale 1000 --axes=-x,z,y --slices 40 -n 36 --even "$BADIN" "$T/c36"
  mrcontour2mesh -n 36 "$T/c36" "$T/m36.off" "$T/k36"
  run meshcmp --scale-b 1000 --axes-b=-x,z,y --mean 0.3 --volume 0.02 --hausdorff 2.0 "$T/m36.off" "$BADIN"
  echo "36 points: $output" >&3
  assert_success
  # Another slice count: 46 slices gave 4.0 mm while a band between contours 5 and 6 started
  # twisted (their best index-for-index shift was not the start of their shortest band).
  mesh2contours --scale 1000 --axes=-x,z,y --slices 46 -n 18 "$BADIN" "$T/c46"
  mrcontour2mesh "$T/c46" "$T/m46.off" "$T/k46"
  run meshcmp --scale-b 1000 --axes-b=-x,z,y --mean 0.3 --volume 0.02 --hausdorff 2.2 "$T/m46.off" "$BADIN"
  echo "46 slices, 18 points: $output" >&3
  assert_success
}

@test "every slice count gives contours that loft; the committed default contours are mesh2contours' own" {
  [ -f "$BADIN" ] || skip "no shared meshes"
  # 70 and 90 slices once gave 18-point polygons that crossed themselves in a narrow notch
  for n in 30 40 50 60 70 80 90 100 120; do
    mesh2contours --scale 1000 --axes=-x,z,y --slices $n -n 18 "$BADIN" "$T/c$n"
    run mrcontour2mesh "$T/c$n" "$T/m$n.off" "$T/k$n"
    [ "$status" -eq 0 ] || fail "$n slices: $output"
  done
  cmp "$T/c40" "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours"
}

@test "the default tongue is built, closed and outward, with its keys on the upper midline" {
  [ -f "$GLOSSA_TONGUE/tongue.off" ] || fail "the build did not make the default tongue"
  run mrcontour2mesh "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours" "$T/t.off" "$T/t.keys"
  assert_success
  cmp "$T/t.off" "$GLOSSA_TONGUE/tongue.off"
  keys_on_upper_midline "$GLOSSA_TONGUE/tongue.keys"
  # every contour starts on the upper midline, so the mesh has a vertex there at every slice
  awk '/^contour/ { first = 1; next } first && !/^#/ { if ($3 != 0) bad = 1; first = 0 } END { exit bad }' "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours"
  # T1 < T2 < T3 going back, 10/30/50 mm along the contour: x decreases
  awk '!/^#/ { x[NR] = $3 } END { exit !(x[2] > x[3] && x[3] > x[4]) }' "$GLOSSA_TONGUE/tongue.keys"
}

@test "landmark keys and remeshing keep the keys where they were" {
  c="$GLOSSA_SOURCE/data/tongue/badin_tongue.contours"
  run mrcontour2mesh --landmarks "-63 104 0; -81 111 0; -104 111 0" "$c" "$T/l.obj" "$T/l.keys"
  assert_success
  keys_on_upper_midline "$T/l.keys"
  run mrcontour2mesh --remesh 2 "$c" "$T/r.ply" "$T/r.keys"
  assert_success
  diff <(cut -d' ' -f3-5 "$GLOSSA_TONGUE/tongue.keys") <(cut -d' ' -f3-5 "$T/r.keys")
  [ "$(head -c 3 "$T/r.ply")" = ply ]
  # and the remeshed mesh's key vertices are there (the remesher's relaxation may not move them)
  mrcontour2mesh --remesh 2 "$c" "$T/r.off" "$T/r2.keys" 2>/dev/null
  awk 'NR == FNR { if (!/^#/) { k[$2] = $3 " " $4 " " $5 } next }
       FNR == 2 { n = $1 } FNR > 2 && NF == 3 && i < n { if (i in k) { split(k[i], p, " "); d = sqrt(($1-p[1])^2 + ($2-p[2])^2 + ($3-p[3])^2)
         print "key vertex " i " from its key position: " d " mm"; if (d > 1e-5) bad = 1 } i++ }
       END { exit bad }' "$T/r2.keys" "$T/r.off" >&3
}

@test "bad contours: self-intersecting, fewer than 3 points, NaN, opposite orientation, empty" {
  mkdir "$T/o"
  sq() { printf 'contour\n0 0 %s\n0 10 %s\n0 10 %s\n0 0 %s\n' "$1" "$1" "$2" "$2"; }   # a square in the x = 0 plane
  printf 'contour\n0 0 0\n0 10 10\n0 10 0\n0 0 5\n' > "$T/bow.c"; sq 10 20 >> "$T/bow.c"
  run --separate-stderr mrcontour2mesh "$T/bow.c" "$T/o/m.off" "$T/o/k"
  assert_failure 1
  [[ "$stderr" == *"bow.c: contour 1: intersects itself"* ]]
  printf 'contour\n0 0 0\n0 1 0\n' > "$T/two.c"
  run --separate-stderr mrcontour2mesh "$T/two.c" "$T/o/m.off" "$T/o/k"
  assert_failure 1
  [[ "$stderr" == *"two.c: line 1: contour 1 has 2 points, fewer than 3"* ]]
  printf 'contour\n0 0 nan\n0 1 0\n1 1 0\n' > "$T/nan.c"
  run --separate-stderr mrcontour2mesh "$T/nan.c" "$T/o/m.off" "$T/o/k"
  assert_failure 1
  [[ "$stderr" == *"nan.c: line 2, column 3: expected a finite number"* ]]
  { printf 'contour\n0 0 0\n0 10 0\n0 10 10\n0 0 10\n'; printf 'contour\n5 0 10\n5 10 10\n5 10 0\n5 0 0\n'; } > "$T/flip.c"
  run --separate-stderr mrcontour2mesh "$T/flip.c" "$T/o/m.off" "$T/o/k"
  assert_failure 1
  [[ "$stderr" == *"flip.c: contour 2: runs the other way round from contour 1"* ]]
  printf '# nothing\n' > "$T/empty.c"
  run --separate-stderr mrcontour2mesh "$T/empty.c" "$T/o/m.off" "$T/o/k"
  assert_failure 1
  [[ "$stderr" == *"empty.c: line 1: empty contour stack"* ]]
  [ -z "$(ls -A "$T/o")" ]
}

@test "usage errors exit 2" {
  run mrcontour2mesh
  assert_failure 2
  run mrcontour2mesh -n 2 a b c
  assert_failure 2
  run mrcontour2mesh --key-distances 1,2 "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours" "$T/x.off" "$T/x.keys"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
