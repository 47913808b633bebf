#!/usr/bin/env bats
# tdeform on finer meshes of the same tongue: the default tongue's contours remeshed at 2 mm and
# 1 mm, where --model smooth turns no face over under the Haskins motion and --handle-radius
# patches keep one area. (Apart from tests/tdeform.bats: these are the long ones.)

load test_helper

MESH="$GLOSSA_TONGUE/tongue.off"
KEYS="$GLOSSA_TONGUE/tongue.keys"

# remeshes DIR: the default tongue's contours remeshed at 2 mm and 1 mm edge length, the keys
# where the default tongue has them (DIR/m2.off, m2.keys, m1.off, m1.keys)
remeshes() {
  for e in 2 1; do
    mrcontour2mesh --remesh "$e" "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours" "$1/m$e.off" "$1/m$e.keys" 2>/dev/null
  done
}

@test "--model smooth: no face turns over under the Haskins motion on the default tongue and its 2 mm and 1 mm remeshes" {
  need_data
  remeshes "$T"
  echo "1 1.0" > "$T/w1"
  for tsv in "$EMA"/haskins/*.tsv; do ema2feat --corpus haskins -w "$T/w1" --raw "$tsv" "$T/$(basename "$tsv" .tsv).f32" 2>/dev/null; done
  for m in "$MESH:$KEYS" "$T/m2.off:$T/m2.keys" "$T/m1.off:$T/m1.keys"; do
    mesh=${m%:*} keys=${m#*:}
    for traj in "$T"/*_N.f32 "$T"/*_F.f32; do
      run --separate-stderr tdeform --model smooth -m "$mesh" -k "$keys" --save-registration "$T/reg" --raw "$T/v.f32" "$traj"
      assert_success
      # in double precision: keys exact, volume to 1e-9
      [[ "$stderr" =~ "max volume error "([0-9.e+-]+)", max key miss "([0-9.e+-]+)" mm" ]] || fail "$stderr"
      awk -v v="${BASH_REMATCH[1]}" -v k="${BASH_REMATCH[2]}" 'BEGIN { exit !(v <= 1e-9 && k <= 1e-6) }' || fail "$stderr"
      run meshseq --check "$mesh" "$keys" "$T/reg" "$traj" "$T/v.f32"
      smooth=$output
      [[ "$smooth" == *" 0 inverted faces in 0 frames, "* ]] || fail "smooth: $smooth"
      tdeform -m "$mesh" -k "$keys" --registration "$T/reg" --raw "$T/p.f32" "$traj" 2>/dev/null
      paper=$(meshseq "$mesh" "$keys" "$T/reg" "$traj" "$T/p.f32")
      echo "$(basename "$mesh") $(basename "$traj" .f32): smooth ${smooth#*mm, }; paper ${paper#*mm, }" >&3
    done
    # rest -> rest: the keys' own rest positions, registration the identity
    awk '!/^#/ { printf "%s %s ", $3, $4 } END { print "" }' "$keys" |
      perl -e 'my @v = split " ", <STDIN>; print pack("f*", (@v) x 2)' > "$T/rest.f32"
    printf '1 0 0 0\n' > "$T/identity.reg"
    tdeform --model smooth -m "$mesh" -k "$keys" --registration "$T/identity.reg" --raw "$T/r.f32" "$T/rest.f32" 2>/dev/null
    perl -e 'open M, $ARGV[0]; my @l = grep { /\S/ && !/^#/ } <M>; my ($n) = split " ", $l[1]; my @r = map { split " " } @l[2 .. $n + 1];
      open F, $ARGV[1]; binmode F; my @v = unpack "f*", do { local $/; <F> }; my $w = 0;
      for my $i (0 .. $#v) { my $d = abs($v[$i] - $r[$i % (3 * $n)]); $w = $d if $d > $w }
      printf "rest -> rest: %.1e mm\n", $w; exit($w <= 1e-5 ? 0 : 1)' "$mesh" "$T/r.f32" >&3
  done
}

@test "--handle-radius: the patch is a piece of surface, of one area (within 20 %) on the default tongue and its remeshes" {
  remeshes "$T"
  for m in "$MESH:$KEYS" "$T/m2.off:$T/m2.keys" "$T/m1.off:$T/m1.keys"; do
    awk '!/^#/ { printf "%s %s ", $3, $4 } END { print "" }' "${m#*:}" | perl -e 'my @v = split " ", <STDIN>; print pack("f*", @v)' > "$T/rest.f32"
    run --separate-stderr tdeform -m "${m%:*}" -k "${m#*:}" --handle-radius 4 --ref-frame 0 --raw /dev/null "$T/rest.f32"
    assert_success
    grep -o 'handle patches.*' <<< "$stderr" | tee -a "$T/patches" >&3
  done
  # every key's patch area within 20 % of the disk's (pi 4^2 = 50.3 mm^2) on every mesh
  perl -ne 'while (/T(\d) (\d+) vertices ([0-9.]+) mm\^2/g) { my $r = $3 / (3.14159265 * 16); print "T$1 $3 mm^2: $r\n"; exit 1 if $r < 0.8 || $r > 1.2 }' "$T/patches"
  [ "$(grep -c 'T3' "$T/patches")" -eq 3 ]
  # a mesh too coarse for the patch (a 6 mm remesh: 491 vertices) says so
  mrcontour2mesh --remesh 6 "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours" "$T/c.off" "$T/c.keys" 2>/dev/null
  awk '!/^#/ { printf "%s %s ", $3, $4 } END { print "" }' "$T/c.keys" | perl -e 'my @v = split " ", <STDIN>; print pack("f*", @v)' > "$T/rest.f32"
  run --separate-stderr tdeform --model smooth -m "$T/c.off" -k "$T/c.keys" --raw /dev/null "$T/rest.f32"
  assert_success
  [[ "$stderr" == *"warning: T2's patch covers 37.4 mm^2 of the 50.3 asked: the mesh is too coarse for --handle-radius 4"* ]] || fail "$stderr"
}
# SPDX-License-Identifier: GPL-3.0-or-later
