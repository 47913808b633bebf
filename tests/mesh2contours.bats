#!/usr/bin/env bats
# mesh2contours: MR-like contours from a closed mesh, parallel or in a fan.

load test_helper

@test "parallel slices of the default tongue rebuild it" {
  mesh2contours --slices 30 -n 24 "$GLOSSA_TONGUE/tongue.off" "$T/c"
  [ "$(grep -c '^contour' "$T/c")" -eq 30 ]
  # the tip runs out to a point, the root (two lobes) to a ridge: lobe, notch, lobe
  [ "$(grep -c '^apex' "$T/c")" -eq 4 ]
  mrcontour2mesh -n 24 "$T/c" "$T/m.off" "$T/k"
  run meshcmp --hausdorff 3 --mean 0.5 --volume 0.03 "$T/m.off" "$GLOSSA_TONGUE/tongue.off"
  echo "$output" >&3
  assert_success
}

@test "--fit: each contour's distance from its section; the closest-fitting points beat even spacing at their worst" {
  mesh2contours --fit --slices 30 -n 18 "$GLOSSA_TONGUE/tongue.off" "$T/c" > "$T/fit.tsv"
  mesh2contours --fit --slices 30 -n 18 --even "$GLOSSA_TONGUE/tongue.off" "$T/e" > "$T/even.tsv"
  [ "$(grep -vc '^#' "$T/fit.tsv")" -eq 30 ]
  worst() { awk '!/^#/ && $2 > w { w = $2 } END { print w }' "$1"; }
  echo "worst distance from the section: closest-fitting $(worst "$T/fit.tsv") mm, even $(worst "$T/even.tsv") mm" >&3
  awk -v a="$(worst "$T/fit.tsv")" -v b="$(worst "$T/even.tsv")" 'BEGIN { exit !(a > 0 && a < b) }'
  # 2,000 evenly spaced points (0.1 mm apart) follow the section to within half their spacing
  mesh2contours --fit --slices 30 -n 2000 --even "$GLOSSA_TONGUE/tongue.off" "$T/d" > "$T/dense.tsv"
  awk -v w="$(worst "$T/dense.tsv")" 'BEGIN { exit !(w > 0 && w < 0.06) }'
}

@test "a fan of planes about the lateral axis gives closed contours around it" {
  # planes through the line x = -75, y = 80 along z, turning from -60 to 60 degrees
  run mesh2contours --fan --axis 0,0,1 --centre=-90,85,0 --fan-from -30 --fan-to 30 --slices 7 -n 18 "$GLOSSA_TONGUE/tongue.off" "$T/f"
  assert_success
  [ "$(grep -c '^contour' "$T/f")" -eq 7 ]
  [ "$(grep -vc '^contour\|^#\|^apex' "$T/f")" -eq $((7 * 18)) ]
}

@test "errors: a plane that misses, a bad axis list, an unreadable mesh" {
  run --separate-stderr mesh2contours --fan --axis 0,0,1 --centre=500,500,0 --slices 3 "$GLOSSA_TONGUE/tongue.off" "$T/x"
  assert_failure 1
  [[ "$stderr" == *"misses the mesh"* ]]
  [ ! -e "$T/x" ]
  run mesh2contours --axes=x,x,y "$GLOSSA_TONGUE/tongue.off" "$T/x"
  assert_failure 2
  printf 'OFF\n3 1 0\n0 0 0\n' > "$T/bad.off"
  run --separate-stderr mesh2contours "$T/bad.off" "$T/x"
  assert_failure 1
  [[ "$stderr" == *"bad.off: the file ends before its 3 vertices and 1 faces"* ]]
}
# SPDX-License-Identifier: GPL-3.0-or-later
