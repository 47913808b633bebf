#!/usr/bin/env bats
# tdeform: key vertices on target, exact volume, the rest trajectory gives the rest mesh, real
# Haskins motion on the default tongue.

load test_helper

MESH="$GLOSSA_TONGUE/tongue.off"
KEYS="$GLOSSA_TONGUE/tongue.keys"

# rest_trajectory N > file: the keys' own rest (x, y), N frames, and registration 1 0 0 0
rest_trajectory() {
  awk '!/^#/ { printf "%s %s ", $3, $4 } END { print "" }' "$KEYS" > "$T/rest6"
  perl -e 'my @v = split " ", <STDIN>; print pack("f*", (@v) x $ARGV[0])' "$1" < "$T/rest6"
  printf '1 0 0 0\n' > "$T/identity.reg"
}

# obj_volume OBJ -> the volume it encloses (eq. 14: a sixth of the faces' triple products)
obj_volume() {
  awk '$1 == "v" { n++; x[n] = $2; y[n] = $3; z[n] = $4 }
       $1 == "f" { for (i = 2; i <= 4; i++) { split($i, a, "/"); c[i] = a[1] }
                   a1 = x[c[2]]; a2 = y[c[2]]; a3 = z[c[2]]; b1 = x[c[3]]; b2 = y[c[3]]; b3 = z[c[3]]; d1 = x[c[4]]; d2 = y[c[4]]; d3 = z[c[4]]
                   v += a1 * (b2 * d3 - b3 * d2) - a2 * (b1 * d3 - b3 * d1) + a3 * (b1 * d2 - b2 * d1) }
       END { printf "%.6f\n", v / 6 }' "$1"
}

# mesh_vertices OBJ -> "x y z" lines
verts() { awk '$1 == "v" { print $2, $3, $4 }' "$1"; }

@test "the rest trajectory gives back the rest mesh, keys exactly where they were" {
  rest_trajectory 3 > "$T/rest.f32"
  tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" -o "$T/f" "$T/rest.f32"
  [ "$(ls "$T/f" | wc -l)" -eq 3 ]
  awk 'NR > 2 && $1 ~ /^[0-9-]/ { print $1, $2, $3 }' "$MESH" | head -n "$(awk 'NR == 2 { print $1 }' "$MESH")" > "$T/rest.xyz"
  paste -d' ' "$T/rest.xyz" <(verts "$T/f/frame_00002.obj") |
    awk '{ d = sqrt(($1-$4)^2 + ($2-$5)^2 + ($3-$6)^2); if (d > m) m = d } END { if (m > 1e-5) { print "max " m; exit 1 } }'
}

@test "real motion: Haskins TT/TB/TR on the default tongue; keys on target, volume exact, no face turns over" {
  need_data
  echo "1 1.0" > "$T/w1"
  # every recording, with the default keys and with keys fitted to this speaker's sensors
  for tsv in "$EMA"/haskins/*.tsv; do
    ema2feat --corpus haskins -w "$T/w1" --raw "$tsv" "$T/t.f32" 2>/dev/null
    for fit in "" --fit-keys; do
      run tdeform -m "$MESH" -k "$KEYS" $fit --save-keys "$T/k" --save-registration "$T/reg" --raw "$T/v.f32" "$T/t.f32"
      assert_success
      # the solver's work a frame (docs/tools/tdeform.md): Newton steps, those by the cubic
      echo "$(basename "$tsv") ${fit:-default keys}: $(echo "$output" | grep -o 'max volume error [^,]*, .*solves a frame')" >&3
      run meshseq --check "$MESH" "$T/k" "$T/reg" "$T/t.f32" "$T/v.f32"
      echo "$(basename "$tsv") ${fit:-default keys}: $output" >&3
      [[ "$output" == *" 0 inverted faces in 0 frames, "* && "$output" == *", all finite" ]]
      [[ "$output" =~ "max key miss "[0-9.]+e-0[6-9] ]] || [[ "$output" =~ "max key miss 0" ]]
      [[ "$output" =~ "max volume change 0.0000" ]]
    done
    # the same motion and (fitted) keys without the constraint: how far the volume drifts
    # (docs/tools/tdeform.md)
    tdeform -m "$MESH" -k "$T/k" --registration "$T/reg" --no-volume --raw "$T/nv.f32" "$T/t.f32" 2>/dev/null
    run meshseq "$MESH" "$T/k" "$T/reg" "$T/t.f32" "$T/nv.f32"
    echo "$(basename "$tsv") --no-volume: $output" >&3
    assert_output --regexp "max volume change [0-9.]+%"
  done
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/traj.f32" 2>/dev/null
  run tdeform -m "$MESH" -k "$KEYS" --save-registration "$T/reg" --raw "$T/v.f32" "$T/traj.f32"
  assert_success
  assert_output --partial "524 frames in, 524 out"
  echo "$output" >&3
  run tdeform -m "$MESH" -k "$KEYS" --registration "$T/reg" --no-volume --raw "$T/nv.f32" "$T/traj.f32"
  assert_success
  run meshseq "$MESH" "$KEYS" "$T/reg" "$T/traj.f32" "$T/nv.f32"
  echo "--no-volume: $output" >&3
  assert_output --regexp "max volume change [0-9.]+%"
}

@test "--dim 9: the keys follow the sensors' z, scaled as the midsagittal plane; a z that never moves changes nothing" {
  need_data
  echo "1 1.0" > "$T/w1"
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/t6.f32" 2>/dev/null
  tdeform -m "$MESH" -k "$KEYS" --save-registration "$T/reg" --raw "$T/v6.f32" "$T/t6.f32" 2>/dev/null
  # x y z per sensor: z fixed at 4 mm, then T2's z swinging 3 mm either way from frame 0's
  perl -e 'open F, $ARGV[0]; binmode F; local $/; my @v = unpack "f*", <F>; my $n = @v / 6;
    for my $sway (0, 1) { open O, ">", $ARGV[1 + $sway]; binmode O;
      for my $t (0 .. $n - 1) { my @f = @v[6 * $t .. 6 * $t + 5];
        print O pack "f*", $f[0], $f[1], 4, $f[2], $f[3], 4 + ($sway ? 3 * sin($t / 20) : 0), $f[4], $f[5], 4 } }' \
    "$T/t6.f32" "$T/t9.f32" "$T/sway.f32"
  tdeform --dim 9 -m "$MESH" -k "$KEYS" --raw "$T/v9.f32" "$T/t9.f32" 2>/dev/null
  cmp "$T/v6.f32" "$T/v9.f32"
  tdeform --dim 9 -m "$MESH" -k "$KEYS" --registration "$T/reg" --raw "$T/v9r.f32" "$T/t9.f32" 2>/dev/null  # z reference: frame 0
  cmp "$T/v6.f32" "$T/v9r.f32"
  run tdeform --dim 9 -m "$MESH" -k "$KEYS" --raw "$T/vs.f32" "$T/sway.f32"
  assert_success
  # T2's key vertex: its z is rest z + scale x (z - frame 0's z); T1's and T3's stay at rest z
  n=$(awk 'NR == 2 { print $1 }' "$MESH")
  perl -e 'my ($n, $scale) = @ARGV[2, 3]; my %k; open K, $ARGV[1]; while (<K>) { next if /^#/; my @a = split; $k{$a[0]} = [$a[1], $a[4]] }
    open F, $ARGV[0]; binmode F; my @v = unpack "f*", do { local $/; <F> };
    my $frames = @v / (3 * $n); my $worst = 0;
    for my $t (0 .. $frames - 1) { for my $s ("T1", "T2", "T3") { my ($i, $z0) = @{$k{$s}};
      my $want = $z0 + ($s eq "T2" ? $scale * 3 * sin($t / 20) : 0); my $d = abs($v[3 * ($n * $t + $i) + 2] - $want);
      $worst = $d if $d > $worst } }
    printf "%d frames, worst key z miss %.2e mm\n", $frames, $worst; exit($worst < 1e-4 ? 0 : 1)' \
    "$T/vs.f32" "$KEYS" "$n" "$(grep -v '^#' "$T/reg" | cut -d' ' -f1)" >&3
  run meshseq --check "$MESH" "$KEYS" "$T/reg" "$T/t6.f32" "$T/vs.f32"  # x, y on target, volume exact
  [[ "$output" =~ "max volume change 0.0000" ]] || fail "$output"
  run tdeform --dim 9 -m "$MESH" -k "$KEYS" --ref-positions "1 2 3 4 5 6" --raw "$T/x.f32" "$T/t9.f32"
  assert_failure 2
  [[ "$output" == *"expected 9 numbers"* ]]
}

@test "the default Newton tolerance gives the float32 output of a 1e-10 solve, to 2 ulps" {
  need_data
  echo "1 1.0" > "$T/w1"
  for tsv in "$EMA"/haskins/*.tsv; do ema2feat --corpus haskins -w "$T/w1" --raw "$tsv" - 2>/dev/null; done > "$T/all.f32"
  tdeform -m "$MESH" -k "$KEYS" --ref-frame 0 --raw "$T/a.f32" "$T/all.f32"
  tdeform -m "$MESH" -k "$KEYS" --ref-frame 0 --stationarity 1e-10 --raw "$T/b.f32" "$T/all.f32"
  run aeq -a 1.6e-5 "$T/a.f32" "$T/b.f32"   # float32's step at 64-128 mm is 7.6e-6
  echo "$output" >&3
  assert_success
}

@test "the fast path equals the plain path (exact solves, no reuse) on the Haskins motion" {
  need_data
  echo "1 1.0" > "$T/w1"
  for tsv in "$EMA"/haskins/*.tsv; do ema2feat --corpus haskins -w "$T/w1" --raw "$tsv" - 2>/dev/null; done > "$T/all.f32"
  tdeform -m "$MESH" -k "$KEYS" --ref-frame 0 --save-registration "$T/reg" --raw /dev/null "$T/all.f32" 2>/dev/null
  # the fast path stops at its stationarity tolerance: at 1e-10 both are the same optimum
  for mode in "" "--handle-radius 3" "--no-volume" "--bending-length 10"; do
    run deformpaths --stationarity 1e-10 $mode "$MESH" "$KEYS" "$T/reg" "$T/all.f32"
    echo "${mode:-default}: $output" >&3
    assert_success
    awk '{ for (i = 1; i <= NF; ++i) if ($i == "plain|") d = $(i + 1) } END { exit !(d + 0 <= 1e-9) }' <<< "$output"
  done
  # the default tolerance stays below float32's step at the tongue's coordinates
  run deformpaths "$MESH" "$KEYS" "$T/reg" "$T/all.f32"
  echo "default tolerance: $output" >&3
  awk '{ for (i = 1; i <= NF; ++i) if ($i == "plain|") d = $(i + 1) } END { exit !(d + 0 <= 7.6e-6) }' <<< "$output"
}

@test "--subdivide 1: closed, manifold frames that hold every deformed vertex exactly, volume within 1 %, normals" {
  need_data
  echo "1 1.0" > "$T/w1"
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/t.f32" 2>/dev/null
  tdeform -m "$MESH" -k "$KEYS" --fps 25 --save-registration "$T/reg" -o "$T/coarse" "$T/t.f32" 2>/dev/null
  run tdeform -m "$MESH" -k "$KEYS" --fps 25 --registration "$T/reg" --subdivide 1 -o "$T/fine" "$T/t.f32"
  assert_success
  read -r nv nf < <(awk 'NR == 2 { print $1, $2 }' "$MESH")
  printf '1 0 0 0\n' > "$T/identity.reg"
  rest_trajectory 1 > "$T/rest.f32"
  worst=0
  for f in "$T"/coarse/frame_*.obj; do
    g="$T/fine/$(basename "$f")"
    [ "$(grep -c '^v ' "$g")" -eq $((nv + nf * 3 / 2)) ]
    [ "$(grep -c '^vn ' "$g")" -eq $((nv + nf * 3 / 2)) ]
    [ "$(grep -c '^f ' "$g")" -eq $((4 * nf)) ]
    # the coarse vertices, the keys among them, first and to the last printed digit
    cmp <(grep '^v ' "$f") <(grep '^v ' "$g" | head -n "$nv") || fail "$(basename "$f"): a deformed vertex moved"
    worst=$(paste <(obj_volume "$f") <(obj_volume "$g") | awk -v w="$worst" '{ d = 100 * ($2 / $1 - 1); if (d < 0) d = -d; print (d > w ? d : w) }')
  done
  echo "largest volume change of a subdivided frame: $worst %" >&3
  [ "$(echo "$worst <= 1" | bc -l)" -eq 1 ]
  # closed, manifold, no self-intersection: CGAL's checks of a rest mesh (tdeform -m)
  for f in "$T"/fine/frame_00000.obj "$T"/fine/frame_00030.obj; do
    tdeform -m "$f" -k "$KEYS" --registration "$T/identity.reg" --raw /dev/null "$T/rest.f32" 2>/dev/null || fail "$f is not a closed manifold"
  done
}

@test "--tension: the subdivided rest mesh's volume against the deformed mesh's, as docs/tools/tdeform.md quotes it" {
  rest_trajectory 1 > "$T/rest.f32"
  change() {  # MESH KEYS LEVELS TENSION -> the subdivided rest mesh's volume change, %
    tdeform -m "$1" -k "$2" --registration "$T/identity.reg" --subdivide "$3" --tension "$4" --save-mesh "$T/s.obj" --raw /dev/null \
      "$T/rest.f32" 2>/dev/null
    paste <(obj_volume "$T/coarse.obj") <(obj_volume "$T/s.obj") |
      awk '{ printf "%.2f\n", 100 * ($2 / $1 - 1) }'
  }
  tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" --save-mesh "$T/coarse.obj" --raw /dev/null "$T/rest.f32" 2>/dev/null
  published=$(change "$MESH" "$KEYS" 1 1)
  l1=$(change "$MESH" "$KEYS" 1 0.3) l2=$(change "$MESH" "$KEYS" 2 0.3) l3=$(change "$MESH" "$KEYS" 3 0.3)
  mrcontour2mesh --remesh 1.6 "$GLOSSA_SOURCE/data/tongue/badin_tongue.contours" "$T/f.off" "$T/f.keys" 2>/dev/null
  awk '!/^#/ { printf "%s %s ", $3, $4 } END { print "" }' "$T/f.keys" |
    perl -e 'my @v = split " ", <STDIN>; print pack("f*", @v)' > "$T/frest.f32"
  tdeform -m "$T/f.off" -k "$T/f.keys" --registration "$T/identity.reg" --save-mesh "$T/coarse.obj" --raw /dev/null "$T/frest.f32" 2>/dev/null
  fine=$(tdeform -m "$T/f.off" -k "$T/f.keys" --registration "$T/identity.reg" --subdivide 1 --tension 1 --save-mesh "$T/s.obj" \
           --raw /dev/null "$T/frest.f32" 2>/dev/null; paste <(obj_volume "$T/coarse.obj") <(obj_volume "$T/s.obj") | awk '{ printf "%.2f", 100 * ($2 / $1 - 1) }')
  echo "default tongue: tension 1 $published %; tension 0.3, 1-3 levels: $l1 $l2 $l3 %; 4x finer remesh, tension 1: $fine %" >&3
  for v in $l1 $l2 $l3; do [ "$(echo "$v <= 1" | bc -l)" -eq 1 ]; done
  [ "$(echo "$published > 1" | bc -l)" -eq 1 ]  # why the tension is not 1 by default
}

@test "--fit-keys: keys move to this speaker's sensor spacing; the saved keys and registration repeat the run" {
  need_data
  echo "1 1.0" > "$T/w1"
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/traj.f32" 2>/dev/null
  tdeform -m "$MESH" -k "$KEYS" --fit-keys --save-keys "$T/fit.keys" --save-registration "$T/fit.reg" --raw "$T/a.f32" "$T/traj.f32"
  # on the upper midline, T1 before T2 before T3, and not all where the defaults were
  awk '!/^#/ { if ($5 != 0) bad = 1; x[NR] = $3 } END { exit bad || !(x[2] > x[3] && x[3] > x[4]) }' "$T/fit.keys"
  ! diff <(grep -v '^#' "$KEYS") <(grep -v '^#' "$T/fit.keys")
  # a keys file and a registration are all a later run needs to do the same again
  # (to the registration file's 17 digits: the angle goes through degrees)
  tdeform -m "$MESH" -k "$T/fit.keys" --registration "$T/fit.reg" --raw "$T/b.f32" "$T/traj.f32"
  aeq -a 1e-5 "$T/a.f32" "$T/b.f32"
  # fitting chooses the registration: giving one as well is a usage error
  run tdeform -m "$MESH" -k "$KEYS" --fit-keys --registration "$T/fit.reg" --raw "$T/c.f32" "$T/traj.f32"
  assert_failure 2
}

@test "streams from a pipe and writes as it goes; --fps resamples; HTK input" {
  need_data
  echo "1 1.0" > "$T/w1"
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" - 2>/dev/null |
    tdeform -m "$MESH" -k "$KEYS" --fps 100 -o "$T/f" 2> "$T/log"
  [ "$(ls "$T/f" | wc -l)" -eq 262 ]
  ema2feat --corpus haskins "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/t.htk" 2>/dev/null
  run tdeform -m "$MESH" -k "$KEYS" --htk --raw "$T/h.f32" "$T/t.htk"
  assert_success
  [ "$(stat -c %s "$T/h.f32")" -eq $((524 * $(awk 'NR == 2 { print $1 }' "$MESH") * 12)) ]
}

@test "a live pipe: mlpg --lookahead into tdeform --raw, each frame out as soon as the look-ahead after it is in" {
  rest_trajectory 1 > /dev/null
  # 200 frames of pdfs: the keys' rest moving 2 mm on a sine, deltas and accelerations 0
  perl -e 'my @r = split " ", <STDIN>; for my $t (0 .. 199) {
      print pack("f*", (map { $_ + 2 * sin($t / 10) } @r), (0) x 12, (1) x 18) }' < "$T/rest6" > "$T/pdfs.f32"
  V=$(awk 'NR == 2 { print $1 }' "$MESH")
  mkfifo "$T/in"
  mlpg -l 6 -d -0.5 0 0.5 -d 1 -2 1 --lookahead 10 < "$T/in" |
    tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" --raw - 2> /dev/null | cat > "$T/live.f32" &
  exec 5> "$T/in"
  head -c $((100 * 144)) "$T/pdfs.f32" >&5
  for _ in $(seq 100); do [ "$(stat -c %s "$T/live.f32")" -ge $((90 * V * 12)) ] && break; sleep 0.1; done
  sleep 0.5
  half=$(stat -c %s "$T/live.f32")
  tail -c +$((100 * 144 + 1)) "$T/pdfs.f32" >&5
  exec 5>&-
  wait
  [ "$half" -eq $((90 * V * 12)) ] || fail "with 100 frames in, $((half / (V * 12))) out (expected 90)"
  # and the whole is what the batch pipe writes
  mlpg -l 6 -d -0.5 0 0.5 -d 1 -2 1 --lookahead 10 "$T/pdfs.f32" | tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" --raw - 2> /dev/null |
    cmp - "$T/live.f32"
}

@test "--format ply: binary frames holding the --raw frames' float32 vertices, unit normals, closed meshes" {
  need_data
  echo "1 1.0" > "$T/w1"
  ema2feat --corpus haskins -w "$T/w1" --raw "$EMA/haskins/F01_B01_S01_R01_N.tsv" "$T/t.f32" 2>/dev/null
  tdeform -m "$MESH" -k "$KEYS" --fps 10 --raw "$T/r.f32" "$T/t.f32" 2>/dev/null
  run tdeform -m "$MESH" -k "$KEYS" --fps 10 --format ply -o "$T/p" "$T/t.f32"
  assert_success
  nv=$(awk 'NR == 2 { print $1 }' "$MESH")
  [ "$(ls "$T/p" | wc -l)" -eq $(($(stat -c %s "$T/r.f32") / (12 * nv))) ]
  f=$(ls "$T/p" | sed -n 10p)
  k=$((10#$(tr -dc 0-9 <<< "$f")))
  head -c 200 "$T/p/$f" | grep -a -q "^format binary_little_endian 1.0"
  # the PLY's x y z of every vertex are the raw frame's bytes; its normals have length 1
  perl -e 'local $/; my $b = <STDIN>; $b =~ s/\A.*?end_header\n//s; my ($n, $k) = @ARGV;
           for my $i (0 .. $n - 1) { my @v = unpack("f6", substr($b, 24 * $i, 24)); print pack("f3", @v[0..2]);
             my $l = sqrt($v[3]**2 + $v[4]**2 + $v[5]**2); die "normal $i has length $l\n" if abs($l - 1) > 1e-6 }' "$nv" < "$T/p/$f" > "$T/ply.xyz"
  cmp "$T/ply.xyz" <(tail -c +$((k * 12 * nv + 1)) "$T/r.f32" | head -c $((12 * nv)))
  printf '1 0 0 0\n' > "$T/identity.reg"
  rest_trajectory 1 > "$T/rest.f32"
  tdeform -m "$T/p/$f" -k "$KEYS" --registration "$T/identity.reg" --raw /dev/null "$T/rest.f32" 2>/dev/null || fail "$f is not a closed manifold"
}

@test "--handle-radius: the keys carry their surroundings; handles that would overlap are refused" {
  rest_trajectory 1 > "$T/rest.f32"
  # the rest frame with T1 lifted 2 mm
  perl -e 'my @v = split " ", <STDIN>; $v[1] += 2; print pack("f*", @v)' < "$T/rest6" > "$T/up.f32"
  run tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" --handle-radius 4 --raw "$T/h.f32" "$T/up.f32"
  assert_success
  # every vertex within 4 mm of T1 at rest (and reached along such edges) moved by exactly 2 mm in y
  read -r k1 x1 y1 z1 < <(awk '$1 == "T1" { print $2, $3, $4, $5 }' "$KEYS")
  carried=$(paste -d' ' <(awk 'NR > 2 && NF == 3' "$MESH") <(perl -e 'local $/; my @f = unpack("f*", <STDIN>); for (my $i = 0; $i < @f; $i += 3) { print "$f[$i] $f[$i+1] $f[$i+2]\n" }' < "$T/h.f32") |
    awk -v x="$x1" -v y="$y1" -v z="$z1" 'sqrt(($1-x)^2 + ($2-y)^2 + ($3-z)^2) < 1.5 { n++; if (($5 - $2 - 2)^2 > 1e-8 || ($4 - $1)^2 > 1e-8) bad++ } END { print n + 0, bad + 0 }')
  echo "vertices within 1.5 mm of T1, and of them not carried: $carried" >&3
  [ "${carried% *}" -ge 1 ] && [ "${carried#* }" -eq 0 ]
  run --separate-stderr tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" --handle-radius 30 --raw "$T/o.f32" "$T/up.f32"
  assert_failure 1
  [[ "$stderr" == *"overlap (handle radius 30"* ]]
  [ ! -e "$T/o.f32" ]
}

@test "bad input: keys out of range, open mesh, degenerate triangle, NaN, short read" {
  rest_trajectory 2 > "$T/rest.f32"
  printf 'T1 0 0 0 0\nT2 1 0 0 0\nT3 99999 0 0 0\n' > "$T/bad.keys"
  run --separate-stderr tdeform -m "$MESH" -k "$T/bad.keys" -o "$T/o" "$T/rest.f32"
  assert_failure 1
  [[ "$stderr" == *"bad.keys: line 3: vertex 99999 is out of range"* ]]
  printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n' > "$T/open.off"
  run --separate-stderr tdeform -m "$T/open.off" -k "$KEYS" -o "$T/o" "$T/rest.f32"
  assert_failure 1
  [[ "$stderr" == *"open.off: the mesh is open"* ]]
  # a tetrahedron with one vertex on an edge's line: a face of no area
  printf 'OFF\n4 4 0\n0 0 0\n2 0 0\n1 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n' > "$T/flat.off"
  run --separate-stderr tdeform -m "$T/flat.off" -k "$KEYS" -o "$T/o" "$T/rest.f32"
  assert_failure 1
  [[ "$stderr" == *"flat.off"* ]]
  cp "$T/rest.f32" "$T/nan.f32"
  perl -e 'open F, "+<", $ARGV[0]; binmode F; seek F, 24 + 8, 0; print F pack("f", "nan")' "$T/nan.f32"
  run --separate-stderr tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" -o "$T/n" "$T/nan.f32"
  assert_failure 1
  [[ "$stderr" == *"nan.f32: byte 32: value is not a finite number (frame 1)"* ]]
  [ "$(ls "$T/n")" = frame_00000.obj ]    # the frame before the bad one, complete
  head -c 30 "$T/rest.f32" > "$T/short.f32"
  run --separate-stderr tdeform -m "$MESH" -k "$KEYS" --registration "$T/identity.reg" -o "$T/s" "$T/short.f32"
  assert_failure 1
  [[ "$stderr" == *"short.f32: byte 24: stream ends inside frame 1"* ]]
  grep -q '^f ' "$T/s/frame_00000.obj"
}

@test "usage errors exit 2" {
  run tdeform
  assert_failure 2
  run tdeform --bending-length 5 -m "$MESH" -k "$KEYS" --raw "$T/x.f32" /dev/null
  assert_failure 2
  [[ "$output" == *"a bending length needs the smooth model"* ]]
  run tdeform -m "$MESH" -k "$KEYS" x
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
