#!/usr/bin/env bats
# emasynth: timed labels to synthetic tongue-sensor tracks (the virtual speaker's tongue).

load test_helper

CONF="$GLOSSA_SOURCE/recipes/mandarin/conf/articulation.conf"

# one phone per line: "phone duration_ms" -> HTK labels
make_labels() {
  awk 'BEGIN { s = 0 } { e = s + $2 * 10000; print s, e, $1; s = e }' > "$1"
}

# column N of a track TSV (2 = T1x), data rows only
col() { awk -v c="$2" '!/^#/ && NR > 1 && $1 != "time" { print $c }' "$1"; }

@test "a long phone reaches its target: within 0.05 mm at its centre without variation" {
  printf 'sil 300\na 1000\ni 1000\nsil 300\n' | make_labels "$T/u.lab"
  emasynth -C "$CONF" --variation-scale 0 "$T/u.lab" "$T/u.tsv"
  # the centre of a (0.8 s) and of i (1.8 s): rows 161 and 361 of data (frame = t * 200)
  read -r t x1 y1 x2 y2 x3 y3 < <(awk '$1 == "0.800000"' "$T/u.tsv")
  awk -v a="$x1 $y1 $x2 $y2 $x3 $y3" 'BEGIN { split(a, v); split("-13 -19 -31 -14 -44 -13", w)
    for (i = 1; i <= 6; i++) if ((v[i] - w[i])^2 > 0.05^2) { print "channel " i ": " v[i] " vs " w[i]; exit 1 } }'
  read -r t x1 y1 x2 y2 x3 y3 < <(awk '$1 == "1.800000"' "$T/u.tsv")
  awk -v a="$x1 $y1 $x2 $y2 $x3 $y3" 'BEGIN { split(a, v); split("-9 -7 -26 4 -40 0", w)
    for (i = 1; i <= 6; i++) if ((v[i] - w[i])^2 > 0.05^2) { print "channel " i ": " v[i] " vs " w[i]; exit 1 } }'
}

@test "the frame count is the label length at 200 Hz; channels, time column and synthetic marker" {
  printf 'sil 250\nb 60\na 180\nsp 123\nsil 212\n' | make_labels "$T/u.lab"
  emasynth -C "$CONF" "$T/u.lab" "$T/u.tsv"
  run head -1 "$T/u.tsv"
  assert_output --partial "SYNTHETIC"
  grep -qx $'time\tT1x\tT1y\tT2x\tT2y\tT3x\tT3y' "$T/u.tsv"
  [ "$(col "$T/u.tsv" 1 | wc -l)" -eq $(( (825 * 200 + 500) / 1000 )) ]
  ema2feat --corpus glossa "$T/u.tsv" "$T/u.htk"
  [ "$(htk_header "$T/u.htk" | cut -d' ' -f1)" -eq 165 ]
}

@test "tracks are continuous: no sensor moves faster than 400 mm/s, even with variation" {
  printf 'sil 200\nd 50\na 90\nj 40\ni 60\nk 50\nu 80\nsil 200\n' | make_labels "$T/u.lab"
  emasynth -C "$CONF" --seed 3 "$T/u.lab" "$T/u.tsv"
  awk '!/^#/ && $1 != "time" { if (n++) for (c = 2; c <= 7; c += 2) {
         v = sqrt(($c - p[c])^2 + ($(c+1) - p[c+1])^2) * 200; if (v > max) max = v }
       for (c = 2; c <= 7; c++) p[c] = $c }
       END { print "max speed", max; if (max > 400 || max < 20) exit 1 }' "$T/u.tsv"
}

@test "the seed changes the variation only: same seed same bytes, no variation no seed effect" {
  printf 'sil 200\nzh 70\nong 200\nsp 150\ng 60\nuo 200\nsil 200\n' | make_labels "$T/u.lab"
  emasynth -C "$CONF" --seed 5 --raw "$T/u.lab" "$T/a.f32"
  emasynth -C "$CONF" --seed 5 --raw "$T/u.lab" "$T/b.f32"
  cmp "$T/a.f32" "$T/b.f32"
  emasynth -C "$CONF" --seed 6 --raw "$T/u.lab" "$T/c.f32"
  ! cmp -s "$T/a.f32" "$T/c.f32"
  # different seeds stay within a few variation sizes of each other
  aeq -a 6 "$T/a.f32" "$T/c.f32"
  emasynth -C "$CONF" --seed 5 --variation-scale 0 --raw "$T/u.lab" "$T/d.f32"
  emasynth -C "$CONF" --seed 6 --variation-scale 0 --raw "$T/u.lab" "$T/e.f32"
  cmp "$T/d.f32" "$T/e.f32"
}

@test "sensor noise comes from its own stream: adding noise leaves the rest of the track alone" {
  printf 'sil 200\nl 70\nai 200\nsil 200\n' | make_labels "$T/u.lab"
  sed 's/^variation .*/variation target 0.5 timing 0.006 drift 0.3 noise 0/' "$CONF" > "$T/quiet.conf"
  sed 's/^variation .*/variation target 0.5 timing 0.006 drift 0.3 noise 0.05/' "$CONF" > "$T/noisy.conf"
  emasynth -C "$T/quiet.conf" --raw "$T/u.lab" "$T/q.f32"
  emasynth -C "$T/noisy.conf" --raw "$T/u.lab" "$T/n.f32"
  ! cmp -s "$T/q.f32" "$T/n.f32"
  aeq -a 0.3 "$T/q.f32" "$T/n.f32"   # 6 sd of the noise: only the noise differs
}

@test "any phone set: a two-sensor configuration of its own" {
  cat > "$T/two.conf" <<'C'
rate 100
sensor tip 0.01
sensor back 0.03
target rest 0 0 1  0 0 1
target t    5 5 2  0 0 0.1
phone sil rest
C
  printf 'sil 100\nt 500\nsil 100\n' | make_labels "$T/u.lab"
  emasynth -C "$T/two.conf" "$T/u.lab" "$T/u.tsv"
  grep -qx $'time\ttipx\ttipy\tbackx\tbacky' "$T/u.tsv"
  [ "$(col "$T/u.tsv" 1 | wc -l)" -eq 70 ]
  run awk '$1 == "0.350000" { print ($2 > 4.9 && $2 < 5.1) }' "$T/u.tsv"
  assert_output 1
}

@test "bad input: unknown phone, untimed or overlapping labels, bad configuration lines" {
  printf 'sil 100\nxx 100\n' | make_labels "$T/u.lab"
  run --separate-stderr emasynth -C "$CONF" "$T/u.lab" "$T/o.tsv"
  assert_bad_input "$T/o.tsv" "u.lab: phone 'xx': has no target in the articulation configuration"
  printf 'sil\na\n' > "$T/untimed.lab"
  run --separate-stderr emasynth -C "$CONF" "$T/untimed.lab" "$T/o.tsv"
  assert_bad_input "$T/o.tsv" "label has no times"
  printf '0 200000 sil\n100000 300000 a\n' > "$T/overlap.lab"
  run --separate-stderr emasynth -C "$CONF" "$T/overlap.lab" "$T/o.tsv"
  assert_bad_input "$T/o.tsv" "label 2: label 'a' overlaps the one before"
  printf 'sensor T1 0.01\ntarget a 1 2\n' > "$T/bad.conf"
  printf 'sil 100\n' | make_labels "$T/s.lab"
  run --separate-stderr emasynth -C "$T/bad.conf" "$T/s.lab" "$T/o.tsv"
  assert_bad_input "$T/o.tsv" "bad.conf: line 2: expected 'target NAME' and x y weight for each of the 1 sensors"
  printf 'sensor T1 0.01\ntarget a 1 2 3\nphone ai a@0.5 i@0.9\n' > "$T/bad.conf"
  run --separate-stderr emasynth -C "$T/bad.conf" "$T/s.lab" "$T/o.tsv"
  assert_bad_input "$T/o.tsv" "bad.conf: line 3: phone 'ai' aims at unknown target 'i'"
  run emasynth "$T/s.lab" "$T/o.tsv"
  assert_failure 2
}
# SPDX-License-Identifier: GPL-3.0-or-later
